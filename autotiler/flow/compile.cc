#include "flow/compile.h"

#include <algorithm>

#include "ops/op.h"

namespace at {
namespace {

// A plan over the L2 capacity: which node's step holds the most bytes and what they are, and
// the option that helps (weights streamed from L3 in chunks), appended to *err.
void explain_l2_overflow(const Graph& g, mem::PlanOptions po, std::string* err) {
  if (po.l2_capacity <= 0) return;
  const bool streaming = po.prefetch_weights && po.weight_chunk_bytes > 0;
  po.l2_capacity = 0;
  mem::MemoryPlan mp;
  std::string e;
  if (!mem::plan_memory(g, po, &mp, &e)) return;  // not a matter of capacity
  int steps = 0;
  for (const mem::Buffer& b : mp.buffers) steps = std::max(steps, b.last + 1);
  std::vector<int64_t> live(size_t(steps), 0);
  for (const mem::Buffer& b : mp.buffers)
    for (int s = b.first; s <= b.last; ++s) live[size_t(s)] += b.size;
  const int worst = int(std::max_element(live.begin(), live.end()) - live.begin());
  if (worst >= int(mp.order.size())) return;
  std::vector<const mem::Buffer*> at;
  for (const mem::Buffer& b : mp.buffers)
    if (b.first <= worst && worst <= b.last) at.push_back(&b);
  std::stable_sort(at.begin(), at.end(),
                   [](const mem::Buffer* a, const mem::Buffer* b) { return a->size > b->size; });
  std::string what;
  int64_t weights = 0;
  for (size_t i = 0; i < at.size(); ++i) {
    if (at[i]->kind == mem::BufferKind::kWeights) weights += at[i]->size;
    if (i < 3) what += (i ? ", " : "") + at[i]->name + " " + std::to_string(at[i]->size) + " B";
  }
  *err += "; the most bytes live at once, " + std::to_string(live[size_t(worst)]) +
          ", are at node '" + g.nodes[size_t(mp.order[size_t(worst)])].name + "' (" + what + ")";
  if (weights * 4 >= live[size_t(worst)] && !streaming)
    *err += "; try --stream (weights streamed from L3 in chunks, not kept whole in L2)";
  else if (weights * 4 >= live[size_t(worst)])
    *err += "; a smaller --chunk-bytes may help";
  else
    *err += "; feature maps dominate: try --reorder, --inplace or --planner offset";
}

}  // namespace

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
      // Weight chunks follow K_out tiles; other kernels and L1-resident weights stay whole
      // (int8 weights: whole, their packed layout is not cut in chunks yet).
      po.out_channel_tile.push_back(op_def(n.nk.kind).streams_weights && !n.nk.int8 &&
                                            n.best.wmode != WeightsMode::kResident
                                        ? n.best.kout_tile
                                        : -1);
  // int8 nodes: their parameters' bytes as the kernel row lays them out.
  if (po.weight_bytes.empty())
    for (const NodeTiling& n : out->tiling.nodes) {
      const OpDef& d = kernel_def(n.nk.kind, n.nk.int8);
      po.weight_bytes.push_back(n.nk.int8 ? d.param_bytes(n.nk, false) : -1);
      po.bias_bytes.push_back(n.nk.int8 ? d.param_bytes(n.nk, true) : -1);
    }
  if (!mem::plan_memory(g, po, &out->memory, err)) {
    explain_l2_overflow(g, po, err);
    return false;
  }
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
