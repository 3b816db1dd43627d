// Where a frame's inference runs: the reference executor in process, or (through the
// tiler's build/run flow) the generated code on the host or on the emulator. The commands
// (eval, stream) see one interface, so every target is checked against the same metrics.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "flow/runner.h"
#include "ir/graph.h"
#include "ref/weights.h"

namespace at::app {

// The two DroNet outputs of one frame, raw fixed point.
struct NetOutputs {
  int16_t steering = 0, collision = 0;
};
// The outputs as seconds of compute per frame: wall clock for ref/host, emulated for emu.
struct Inference {
  NetOutputs out;
  double seconds = 0;
};

// Which of a graph's outputs are steering and collision: the output tensors named so, each
// of one element. Fills the fractional bits; an error (located at the graph file) if absent.
struct OutputMap {
  int steering = -1, collision = -1;  // indices into graph.outputs
  int steering_frac = 0, collision_frac = 0;
  // The real value of one raw unit: 2^-frac (fixed16) or the tensor's scale (int8, uint8).
  double steering_scale = 1, collision_scale = 1;
  double steering_value(int16_t raw) const { return double(raw) * steering_scale; }
  double collision_value(int16_t raw) const { return double(raw) * collision_scale; }
};
// The one-element graph outputs named steering and collision (DroNet v1's names unless
// given).
bool map_outputs(const Graph& g, OutputMap* m, std::string* err,
                 const std::string& steering = "steering",
                 const std::string& collision = "collision");

class Engine {
 public:
  virtual ~Engine() = default;
  // input: the graph's input tensor (as ref::load_input makes it).
  virtual bool infer(const std::vector<int16_t>& input, Inference* r, std::string* err) = 0;
};

// The reference executor (bit-exact oracle). g and w must outlive the engine.
std::unique_ptr<Engine> make_ref_engine(const Graph& g, const ref::WeightSet& w,
                                        const OutputMap& m);

// The targets of eval and stream, in --help order: ref (the reference executor), host
// (generated code built natively), emu (generated code on the GAP8 emulator).
enum class Target { kRef, kHost, kEmu };
bool parse_target(const std::string& s, Target* t);
const char* to_string(Target t);

// The engine of a target, frame by frame. Only ref: host and emu run the camera
// application over all frames at once (run_frames).
bool make_engine(Target t, const Graph& g, const ref::WeightSet& w, const std::string& weights_dir,
                 const OutputMap& m, std::unique_ptr<Engine>* e, std::string* err);

// What a target gives for a list of frames: per frame the outputs and seconds of compute
// (ref: wall clock; host: the program's timer; emu: emulated FC cycles / clock).
struct FramesRun {
  std::vector<Inference> frames;
  bool timed = false;     // emu: device stamps of every capture and SPI send
  int frame_buffers = 0;  // host, emu: the application's frame buffers (1 or 2)
  double fc_hz = 0;
  // emu, FC cycles per frame: capture queued, in L2, result sent over SPI.
  std::vector<uint64_t> capture_queued, capture_done, result;
  double build_ms = 0, run_ms = 0;
};
struct FramesOptions {
  std::string weights_dir;
  EmuOptions emu;                            // the emulator's clock and devices
  std::function<void(int64_t)> on_progress;  // frames done so far
};
// ref: the reference executor per frame (input as ref::load_input crops it); host, emu: the
// generated camera application (app/camera_app.h) over the frames in this order.
bool run_frames(Target t, const Graph& g, const ref::WeightSet& w, const OutputMap& m,
                const std::vector<std::string>& paths, const FramesOptions& opt, FramesRun* out,
                std::string* err);

}  // namespace at::app
