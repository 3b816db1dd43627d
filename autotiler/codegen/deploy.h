// What `autotiler generate` writes beside the network's sources for a deployment:
//   <net>_l3.bin    the L3 image (weights and biases, then the input) the program reads
//   <net>_l3.json   its layout: every node's weights and bias, the input, the size
// and, for --api pmsis, a GAP SDK application project around the sources:
//   Makefile        the SDK's conventions (APP, APP_SRCS, APP_INC, APP_CFLAGS,
//                   READFS_FILES: the L3 image flashed as a file, pmsis_rules.mk)
//   README.md       the commands that build, flash and run it on an AI-deck
//   bk/             the basic kernels (sources, their generated GAP8 inner loops) and
//                   bk/include/rt/rt.h, the part of the runtime API they use, on PMSIS
// Deterministic, and no path of the generating machine in any file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codegen/api.h"
#include "codegen/file_writer.h"
#include "ir/graph.h"
#include "memory/memory_plan.h"

namespace at {

struct DeployInput {
  const Graph& g;
  const mem::MemoryPlan& mp;
  const Api& api;
  std::string source_name;         // the graph file as named in banners
  const std::vector<uint8_t>& l3;  // the L3 image (memory/l3_image.h); empty: none
};

std::vector<GeneratedFile> deployment_files(const DeployInput& in);

// The L3 image's layout as JSON (<net>_l3.json).
std::string l3_layout_json(const Graph& g, const mem::MemoryPlan& mp, const std::string& file,
                           const std::vector<uint8_t>& l3, const std::string& source_name);

}  // namespace at
