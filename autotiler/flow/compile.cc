#include "flow/compile.h"

#include "ops/op.h"

namespace at {

bool compile_graph(const Graph& g, const CompileOptions& opt, Compiled* out, std::string* err) {
  TilingPlan tp;
  if (!tile_graph(g, opt.tiling, &tp, err)) return false;
  return compile_tiled(g, tp, opt, out, err);
}

bool compile_tiled(const Graph& g, const TilingPlan& tiling, const CompileOptions& opt,
                   Compiled* out, std::string* err) {
  *out = Compiled{};
  out->api = opt.api;
  out->tiling = tiling;
  mem::PlanOptions po = opt.memory;
  if (po.out_channel_tile.empty())
    for (const NodeTiling& n : out->tiling.nodes)
      // Weight chunks follow K_out tiles; other kernels and L1-resident weights stay whole.
      po.out_channel_tile.push_back(op_def(n.nk.kind).streams_weights &&
                                            n.best.wmode != WeightsMode::kResident
                                        ? n.best.kout_tile
                                        : -1);
  if (!mem::plan_memory(g, po, &out->memory, err)) return false;
  EmitOptions eo;
  eo.source_name = opt.source_name.empty() ? source_name_for(g.file) : opt.source_name;
  eo.api = opt.api;
  return emit_network(g, out->tiling, out->memory, eo, &out->files, err);
}

std::string source_name_for(const std::string& path) {
  if (path.empty() || path[0] != '/') return path;
  return path.substr(path.rfind('/') + 1);
}

}  // namespace at
