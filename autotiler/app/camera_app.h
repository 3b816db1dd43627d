// The camera application (codegen/app_main_emit.h) built and run through the runner
// (flow/runner.h), its main.c chosen before the program's files are put together:
// on the host (frames from the folder, SPI to a file) or on gap8-emu with its HiMax camera
// and SPI devices. Gives per frame the outputs the application sent over SPI and, on the
// emulator, the cycle stamps of the capture and of the SPI send (the device log), so
// frame rates are measured, not modelled.
//
//   app::CameraAppOptions o;
//   o.target = at::Target::kEmu;
//   o.frames = {...};                     // the PGM files, in camera order
//   app::CameraAppResult r;
//   if (!app::run_camera_app(g, o, &r, &err)) ...;   // r.frames[k].out, .result_cycle ...
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/engine.h"
#include "flow/compile.h"
#include "flow/runner.h"
#include "ir/graph.h"

namespace at::app {

struct CameraAppOptions {
  at::Target target = at::Target::kHost;
  CompileOptions compile;
  std::string weights_dir;          // empty: every parameter must be synthetic
  std::vector<std::string> frames;  // the frames, in the order the camera delivers them
  std::string steering = "steering", collision = "collision";  // the outputs it sends
  // The emulator's clocks and devices; max_cycles is raised to 2 s of simulated time per
  // frame when that is more.
  EmuOptions emu;
  std::string work_dir;  // empty: a temporary folder, removed afterwards
  // Called now and then while the program runs with the frames sent so far.
  std::function<void(int64_t)> on_progress;
};

struct CameraFrameResult {
  NetOutputs out;             // as sent over SPI
  uint64_t infer_cycles = 0;  // FC timer from "frame in L2" to the outputs (in the message)
  // Emulator only, FC cycles from the start (device log): the capture queued / begun /
  // in L2, and the SPI message fully sent.
  uint64_t capture_queued = 0, capture_start = 0, capture_done = 0, result_cycle = 0;
};

struct CameraAppResult {
  std::vector<CameraFrameResult> frames;
  bool timed = false;     // device stamps present (emulator)
  int frame_buffers = 0;  // 2, or 1 when L2 had room for one (the network input is the other)
  double fc_hz = 0;       // the clock of the stamps
  std::string console;
  double build_ms = 0, run_ms = 0;
};

bool run_camera_app(const Graph& g, const CameraAppOptions& opt, CameraAppResult* out,
                    std::string* err);

// Measured steady rate from the SPI stamps: (n-1) / (t_(n-1) - t_0), one frame 1 / t_0.
double measured_fps(const CameraAppResult& r);

}  // namespace at::app
