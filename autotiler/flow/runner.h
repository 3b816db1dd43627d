// One generated program built and run: its files written into a work folder (the sources
// in src/, the L3 image as l3.bin), compiled for the target (toolchain.h), then started
// natively with the runtime's RT_* environment or on gap8-emu with its flags. Programs run
// as a process, so a guest fault or an emulator bug cannot take the caller down; on request
// the emulator runs in this process instead (its library, the same configuration, the same
// output and cycles, without the process start). This is the one place that knows the
// emulator's command line and configuration; `run_graph` (run.h) and the camera application
// (app/camera_app.h) are lists of passes over these functions.
//
//   Program p{Target::kEmu, files, image};
//   Built b;
//   if (!build(p, dir, &b, &err)) ...;
//   Ran r;
//   if (!run(b, EmuOptions{}, "the program", {}, &r, &err)) ...;   // r.process.out
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "codegen/app_main_emit.h"
#include "codegen/emit.h"
#include "flow/compile.h"
#include "flow/process.h"
#include "ref/weights.h"

namespace at {

enum class Target { kHost, kEmu };
const char* to_string(Target t);

// The emulator's clocks, time limit and application devices for one run.
struct EmuOptions {
  // FC and cluster at the same clock (the paper's cycle break-down); HyperBus bandwidth as
  // the paper's board.
  double mhz = 50.0;
  double hyper_mbps = 333.0;
  uint64_t max_cycles = 2000000000ull;
  // The HiMax camera and the SPI link, for a program with a camera (ProgramIo::frames_dir).
  double camera_fps = 60, spi_mhz = 10;
  bool in_process = false;  // the emulator library in this process, not the gap8-emu command
};

// A program before anything of it is on disk: its sources (main.c among them, chosen when
// they were emitted) and its L3 image.
struct Program {
  Target target = Target::kHost;
  bool pmsis = false;  // written against PMSIS (codegen/api.h): linked with runtime/pmsis
  std::vector<GeneratedFile> files;
  std::vector<uint8_t> l3_image;
};

// The program of a compiled graph: its files with the chosen main.c, and the L3 image of
// its parameters and input (empty for a program that gets its input from the camera).
// The L3 image of a compiled graph: its parameters (int8 nodes: packed as their kernels read
// them) and the input; false when a node's parameters do not fit its kernel.
bool program_l3_image(const Graph& g, const Compiled& c, const ref::WeightSet& w,
                      const std::vector<int16_t>& input, std::vector<uint8_t>* image,
                      std::string* err);
bool make_program(const Graph& g, Target target, const Compiled& c, const ProgramMain& main,
                  const ref::WeightSet& w, const std::vector<int16_t>& input, Program* out,
                  std::string* err);

// The files a program reads and writes while it runs; empty: none.
struct ProgramIo {
  std::string l3_image;    // HyperRAM content
  std::string frames_dir;  // camera frames, frame_<k>.pgm in capture order
  std::string spi_out;     // every byte the program sends over SPI
  std::string device_log;  // emulator: one line per capture and SPI send, FC cycle stamps
};

// How a built program is started: argv, and NAME=value entries added to the environment.
struct Command {
  std::vector<std::string> argv;
  std::vector<std::string> env;
};
Command program_command(Target target, const std::string& program, const ProgramIo& io,
                        const EmuOptions& emu);

// False with the reason when this build cannot run programs for the target (toolchain.h).
bool check_target(Target target, std::string* err);

// A program written into its work folder and built.
struct Built {
  Target target = Target::kHost;
  std::string dir;      // the work folder
  std::string program;  // the executable or the ELF
  ProgramIo io;         // l3_image set; the caller adds the devices' files
  double build_ms = 0;
};

// Writes p into dir (created when missing) and compiles it.
bool build(const Program& p, const std::string& dir, Built* out, std::string* err);

struct Ran {
  ProcessResult process;
  double run_ms = 0;
};

// Runs b (on gap8-emu after check_target). what names the program in messages:
// "<what> failed on the host (exit N)" or "on gap8-emu", with what it printed. on_wait,
// when set, is called about every 100 ms while the program runs.
bool run(const Built& b, const EmuOptions& emu, const std::string& what,
         const std::function<void()>& on_wait, Ran* out, std::string* err);

}  // namespace at
