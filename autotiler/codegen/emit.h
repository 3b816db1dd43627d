// C code generation: a tiled, planned graph -> readable C99 for GAP8 and the host.
//
// The artefacts (prefix = the graph's name as a C identifier, e.g. dronet), each a pass of
// its own returning text:
//   <net>.h    network_h.h    the network's interface: L2/L3 sizes, per-layer statistics,
//                             <net>_run()
//   <net>.c    network_c.h    one function per node kernel (each op's own, ops/op.h) and the
//                             network function (network_fn.h); the L3 image's offsets
//                             (l3_layout.h)
//   main.c     main_c.h       the program for the target: input from L3, the network,
//                             per-layer checksums and statistics, the outputs
//   plan.txt   plan_report.h  the tiling per node, L1 bytes, the L2 plan and the L3 image
// Every runtime call in them is the text of the chosen API (api.h: the project's runtime or
// PMSIS); generate adds the deployment files (deploy.h). One writer puts them on disk
// (file_writer.h). Output is a pure function of its inputs: no
// timestamps, no host paths, no unordered iteration; the same graph gives byte-identical
// files.
#pragma once

#include <string>
#include <vector>

#include "codegen/file_writer.h"
#include "codegen/net_ctx.h"
#include "codegen/plan_report.h"
#include "ir/graph.h"
#include "memory/memory_plan.h"
#include "tiling/tiling.h"

namespace at {

bool emit_network(const Graph& g, const TilingPlan& tp, const mem::MemoryPlan& mp,
                  const EmitOptions& opt, std::vector<GeneratedFile>* files, std::string* err);

// The per-layer line main.c prints, and its parser: one definition for both sides.
//   layer <i> <name> cycles <c> l3 <c> dma_stall <c> compute <c> checksum <u> hash <08x>
// Hash: FNV-1a (32-bit) over the output's bytes, little-endian int16.
uint32_t output_hash(const std::vector<int16_t>& t);

}  // namespace at
