// What every artefact of the generated network is emitted from: the graph, its tiling and
// memory plan, the options and the names (node_emit.h). Each artefact is a pass of its own
// (network_h, network_c, main_c, l3_layout, plan_report) that returns text; emit.h lists them.
#pragma once

#include <string>

#include "codegen/api.h"
#include "codegen/c_writer.h"
#include "codegen/node_emit.h"
#include "ir/graph.h"
#include "memory/memory_plan.h"
#include "tiling/tiling.h"

namespace at {

struct EmitOptions {
  // The graph file as named in the banner (e.g. "graphs/dronet.yaml"): never a host path.
  std::string source_name;
  // The API the code is written against (codegen/api.h); nullptr: the project's runtime.
  const Api* api = nullptr;
};

struct NetCtx {
  const Graph& g;
  const TilingPlan& tp;
  const mem::MemoryPlan& mp;
  const EmitOptions& opt;
  Names names;
  const Api& api() const { return opt.api ? *opt.api : default_api(); }
  // An int8 network (every node int8): 8-bit tensors, bk8_* kernels.
  bool int8() const {
    for (const NodeTiling& n : tp.nodes)
      if (!n.nk.int8) return false;
    return !tp.nodes.empty();
  }
};

// The first comment of every generated file: where it comes from, "do not edit", and what.
std::string banner(const EmitOptions& opt, const char* what);
// A C file that starts with the banner.
CWriter start_file(const EmitOptions& opt, const char* what);

}  // namespace at
