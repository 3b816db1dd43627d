// Where a frame's inference runs: the reference executor in process, or (through the
// tiler's build/run flow) the generated code on the host or on the emulator. The commands
// (eval, stream) see one interface, so every target is checked against the same metrics.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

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
};
bool map_outputs(const Graph& g, OutputMap* m, std::string* err);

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

// The engine of a target. g, w must outlive it; weights_dir is where the generated code's
// build reads the weight files. host and emu build the generated code once, here.
bool make_engine(Target t, const Graph& g, const ref::WeightSet& w, const std::string& weights_dir,
                 const OutputMap& m, std::unique_ptr<Engine>* e, std::string* err);

}  // namespace at::app
