// C code generation: a tiled, planned graph -> readable C99 for GAP8 and the host.
//
// Files written (prefix = the graph's name as a C identifier, e.g. dronet):
//   <net>.h    the network's interface: L2/L3 sizes, per-layer statistics, <net>_run()
//   <net>.c    one function per node kernel with its tile loops (double-buffered DMA,
//              one fork of the basic kernel per tile) and the network function, which
//              follows the memory plan and marks a region per layer
//   main.c     the program for the target: input from L3, the network, per-layer checksums
//              and statistics, the outputs
//   plan.txt   the tiling per node, L1 bytes, the L2 plan and the L3 image
// Output is a pure function of its inputs: no timestamps, no host paths, no unordered
// iteration; the same graph gives byte-identical files.
#pragma once

#include <string>
#include <vector>

#include "ir/graph.h"
#include "memory/memory_plan.h"
#include "tiling/tiling.h"

namespace at {

struct GeneratedFile {
  std::string name;  // relative to the output folder
  std::string text;
};

struct EmitOptions {
  // The graph file as named in the banner (e.g. "graphs/dronet.yaml"): never a host path.
  std::string source_name;
};

bool emit_network(const Graph& g, const TilingPlan& tp, const mem::MemoryPlan& mp,
                  const EmitOptions& opt, std::vector<GeneratedFile>* files, std::string* err);

// plan.txt alone.
std::string plan_report(const Graph& g, const TilingPlan& tp, const mem::MemoryPlan& mp,
                        const EmitOptions& opt);

// Writes files into dir (created if missing); only rewrites files whose bytes differ.
bool write_files(const std::string& dir, const std::vector<GeneratedFile>& files, std::string* err);

// The per-layer line main.c prints, and its parser: one definition for both sides.
//   layer <i> <name> cycles <c> l3 <c> dma_stall <c> compute <c> checksum <u> hash <08x>
// Hash: FNV-1a (32-bit) over the output's bytes, little-endian int16.
uint32_t output_hash(const std::vector<int16_t>& t);

}  // namespace at
