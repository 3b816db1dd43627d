// The compiler's passes in a row, value in and value out: tile (per node, under the L1
// budget), plan L2/L3, emit C. Used by `autotiler tile|plan|generate|run`, the golden-file
// script and the tests.
#pragma once

#include <string>
#include <vector>

#include "codegen/emit.h"
#include "ir/graph.h"
#include "memory/memory_plan.h"
#include "tiling/tiling.h"

namespace at {

// L2 the plan may use by default: the runtime's L2 minus room for the program's code, data
// and the FC stack (an ELF of a generated network is well under this).
constexpr int64_t kDefaultL2Capacity = RT_L2_SIZE - 64 * 1024;

struct CompileOptions {
  TilingOptions tiling;
  mem::PlanOptions memory;
  std::string source_name;   // the graph file as named in the banner
  const Api* api = nullptr;  // the API of the generated code (codegen/api.h); nullptr: rt
  CompileOptions() { memory.l2_capacity = kDefaultL2Capacity; }
};

struct Compiled {
  const Api* api = nullptr;  // the API the files are written against; nullptr: rt
  TilingPlan tiling;
  mem::MemoryPlan memory;
  std::vector<GeneratedFile> files;
};

// tiling -> memory plan -> C; stops at the first failing pass with its message.
bool compile_graph(const Graph& g, const CompileOptions& opt, Compiled* out, std::string* err);

// memory plan -> C with a tiling decided elsewhere (forced candidates, --measure runs).
bool compile_tiled(const Graph& g, const TilingPlan& tiling, const CompileOptions& opt,
                   Compiled* out, std::string* err);

// The name a graph file gets in generated banners: the path as given when relative, the file
// name alone when absolute (never a host path).
std::string source_name_for(const std::string& path);

}  // namespace at
