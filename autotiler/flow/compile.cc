#include "flow/compile.h"

#include <algorithm>

#include "memory/weight_streaming.h"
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

// With weight chunks on, a node whose weights are larger than the whole L2 capacity can only
// run with them streamed, in chunks of whole output tiles fetched per tile: when its best
// tiling does not allow that (weights resident in L1, or two chunks would hold them all), or
// only with output tiles over the chunk limit, it takes its best tiling that does, preferring
// output tiles within the chunk limit.
void stream_large_weights(const Graph& g, const mem::PlanOptions& po, TilingPlan* tp) {
  if (po.weight_chunk_bytes <= 0) return;
  const int64_t cap = po.l2_capacity > 0 ? po.l2_capacity : kDefaultL2Capacity;
  for (size_t i = 0; i < g.nodes.size() && i < tp->nodes.size(); ++i) {
    const Node& nd = g.nodes[i];
    NodeTiling& nt = tp->nodes[i];
    const OpDef& d = kernel_def(nt.nk.kind, nt.nk.int8);
    if (!nd.weights || !d.streams_weights) continue;
    // int8: the bytes as the kernel row packs them.
    const int64_t bytes = nt.nk.int8 ? d.param_bytes(nt.nk, false)
                                     : nd.weights->count * dtype_bytes(nd.weights->dtype);
    const int64_t rows = d.weight_rows(nt.nk.out);
    if (bytes <= cap || rows <= 0 || bytes % rows != 0) continue;
    const int64_t row_bytes = bytes / rows;
    auto streams = [&](const Tiling& t, bool within_limit) {
      if (t.wmode == WeightsMode::kResident) return false;
      if (within_limit && t.kout_tile * row_bytes > po.weight_chunk_bytes) return false;
      return 2 * mem::chunk_rows(row_bytes, t.kout_tile, po.weight_chunk_bytes) < rows;
    };
    // The best tiling if it streams, else the best that does: first with chunks within
    // the limit (two slots of a larger chunk may not fit L2 either), then with any.
    bool found = false;
    for (bool within_limit : {true, false}) {
      found = found || streams(nt.best, within_limit);
      for (const Tiling& t : nt.candidates)
        if (!found && streams(t, within_limit)) {
          nt.best = t;
          found = true;
        }
    }
  }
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
  stream_large_weights(g, opt.memory, &out->tiling);
  mem::PlanOptions po = opt.memory;
  if (po.out_channel_tile.empty())
    for (const NodeTiling& n : out->tiling.nodes)
      // Weight chunks follow K_out tiles; other kernels and L1-resident weights stay whole.
      po.out_channel_tile.push_back(kernel_def(n.nk.kind, n.nk.int8).streams_weights &&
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
