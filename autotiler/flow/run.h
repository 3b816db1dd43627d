// The way from a graph to checked outputs, as one list of passes (run.cc): load the
// weights and the input, tile, plan and emit (flow/compile.h), put the network's program
// together with its L3 image, build and run it on the host or on gap8-emu (flow/runner.h),
// read what it printed, and check every layer against the reference executor.
//
//   at::RunOptions o;
//   o.target = at::Target::kEmu;
//   o.weights_dir = ".../pulp-dronet-v1/weights";
//   o.input_path = ".../frame_22.pgm";
//   at::RunResult r;
//   if (!at::run_graph(g, o, &r, &err)) ...;   // r.layers[i].cycles, r.bit_exact, ...
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "flow/compile.h"
#include "flow/runner.h"
#include "ir/graph.h"

namespace at {

struct RunOptions {
  Target target = Target::kHost;
  CompileOptions compile;
  const TilingPlan* tiling = nullptr;       // given: these tilings, not compile.tiling's search
  std::string weights_dir;                  // empty: every parameter must be synthetic
  const ref::WeightSet* weights = nullptr;  // given: these parameters (weights_dir is not read)
  std::string input_path;                   // PGM frame or raw int16 tensor; empty: synthetic input
  const std::vector<int16_t>* input = nullptr;  // given: this input (input_path is not read)
  uint32_t input_seed = 1;                      // for the synthetic input
  bool check_reference = true;  // run the reference executor and compare every layer
  std::string work_dir;         // empty: a fresh temporary folder, removed afterwards
  bool keep_work_dir = false;
  // Emulator: FC and cluster at the same clock (the paper's cycle break-down); HyperBus
  // bandwidth as the paper's board.
  double emu_mhz = 50.0;
  double emu_hyper_mbps = 333.0;
  uint64_t emu_max_cycles = 2000000000ull;
  bool emu_in_process = false;  // the emulator library in this process (flow/runner.h)
};

struct LayerResult {
  std::string name;
  std::string kind;    // conv, max_pool, relu, add, linear
  std::string tiling;  // Tiling::label()
  int64_t macs = 0;
  uint64_t cycles = 0;                      // the whole layer (FC clock), L3 transfer included
  uint64_t l3_cycles = 0;                   // uDMA L3 -> L2 of its weights
  uint64_t dma_stall = 0;                   // cluster core 0 waiting for L2 <-> L1 DMA
  uint64_t compute = 0;                     // in forks of basic kernels
  double predicted = 0;                     // cost model's cycles for the node kernel (L3 excluded)
  uint32_t checksum = 0, hash = 0;          // from the program
  uint32_t ref_checksum = 0, ref_hash = 0;  // from the reference executor
  bool match = true;
  double mac_per_cycle() const { return cycles ? double(macs) / double(cycles) : 0.0; }
};

struct OutputValues {
  std::string name;
  std::vector<int16_t> values;
  std::vector<int16_t> ref;
};

struct RunResult {
  Target target = Target::kHost;
  std::vector<LayerResult> layers;  // in node order
  std::vector<OutputValues> outputs;
  bool reference_checked = false;
  bool bit_exact = false;  // every layer hash and every output equals the reference
  int mismatches = 0;      // layers + outputs that differ
  // Totals (FC cycles), as the paper's break-down.
  uint64_t total_cycles = 0;
  uint64_t l3_cycles = 0;         // uDMA L3/L2
  uint64_t dma_stall_cycles = 0;  // DMA L2/L1 not overlapped
  uint64_t compute_cycles = 0;    // total - L3 - DMA stalls
  int64_t l2_peak = 0, l1_peak = 0;
  double compile_ms = 0, build_ms = 0, run_ms = 0;
  std::string console;  // what the program printed
  Compiled compiled;
};

bool run_graph(const Graph& g, const RunOptions& opt, RunResult* out, std::string* err);

// Parses the program's console (see codegen/emit.h for the line formats) into layers and
// outputs; false with a message when a line is missing or malformed.
bool parse_console(const Graph& g, const std::string& console, RunResult* r, std::string* err);

// The per-layer table in the form of the paper's, with the break-down, as text.
std::string layer_table(const RunResult& r);

}  // namespace at
