// The exploration's input from a run of the compile flow on the emulator (flow/run.h):
// per layer its emulated cycles, L3 and DMA figures, the chosen tiling and the best
// candidates, and the L2 plan.
#pragma once

#include <string>

#include "explore/explore_input.h"
#include "flow/run.h"
#include "ir/graph.h"

namespace at::explore {

// How many tiling candidates per node the report lists (best first).
constexpr size_t kReportedCandidates = 5;

// r: a run with target emu of g (for an int8 graph, the layers are those of g with its
// epilogues fused, as the run tiled it; tiling/fuse8.h); emu_mhz: the clock it ran FC and cluster
// at. The emulator runs both domains at one clock, so a layer's cluster cycles are its cycles minus
// its L3 cycles, and its L3 cycles are counted at emu_mhz with the emulator's fixed HyperBus
// bandwidth (l3_clock_mhz = emu_mhz: L3 time does not scale with the SoC clock).
bool explore_input_from_run(const Graph& g, const RunResult& r, double emu_mhz, ExploreInput* out,
                            std::string* err);

}  // namespace at::explore
