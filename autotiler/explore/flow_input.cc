#include "explore/flow_input.h"

#include <algorithm>
#include <cmath>

#include "ops/op.h"
#include "tiling/fuse8.h"

namespace at::explore {

namespace {

LayerKind KindOf(const Node& n) {
  const OpDef* d = body_def(n);
  if (d && d->convolution)
    return body_op(n)->kh * body_op(n)->kw == 1 ? LayerKind::kConv1x1 : LayerKind::kConv;
  if (d && d->has_weights) return LayerKind::kLinear;
  return LayerKind::kEltwise;  // relu, add, stand-alone pooling
}

}  // namespace

bool explore_input_from_run(const Graph& given, const RunResult& r, double emu_mhz,
                            ExploreInput* out, std::string* err) {
  if (r.target != Target::kEmu) {
    *err = "explore needs a run on the emulator (cycles)";
    return false;
  }
  // The run's layers are those of the graph it tiled: an int8 graph's with its epilogues
  // fused (flow/run.h).
  std::vector<int> origin;
  const Graph g = fuse_int8_epilogues(given, &origin);
  if (r.layers.size() != g.nodes.size()) {
    *err = "the run has " + std::to_string(r.layers.size()) + " layers, the graph " +
           std::to_string(g.nodes.size());
    return false;
  }
  ExploreInput in;
  in.graph_name = g.name;
  in.source =
      "emulated on gap8-emu (FC = cluster = " + std::to_string(int(std::lround(emu_mhz))) +
      " MHz), " +
      (r.reference_checked ? (r.bit_exact ? "bit-exact" : "NOT bit-exact") : "not checked") +
      " against the reference executor";
  const TilingPlan& tp = r.compiled.tiling;
  for (size_t i = 0; i < r.layers.size(); ++i) {
    const LayerResult& lr = r.layers[i];
    LayerFigures l;
    l.name = lr.name;
    l.kind = KindOf(g.nodes[i]);
    if (const Tensor* t = g.tensor(g.nodes[i].output)) l.dtype = to_string(t->dtype);
    l.macs = lr.macs;
    l.cluster_cycles =
        static_cast<int64_t>(lr.cycles >= lr.l3_cycles ? lr.cycles - lr.l3_cycles : 0);
    l.l3_cycles = static_cast<int64_t>(lr.l3_cycles);
    l.l3_clock_mhz = emu_mhz;
    l.dma_stall_cycles = static_cast<int64_t>(lr.dma_stall);
    l.predicted_cycles = lr.predicted > 0 ? std::llround(lr.predicted) : -1;
    l.tiling = lr.tiling;
    if (i < r.compiled.memory.l3.size()) {
      const mem::L3Params& p = r.compiled.memory.l3[i];
      l.l3_bytes = p.weights_bytes + p.bias_bytes;
    }
    if (i < tp.nodes.size()) {
      const NodeTiling& nt = tp.nodes[i];
      const std::string best = nt.best.label();
      bool chosen_listed = false;
      for (size_t c = 0; c < nt.candidates.size(); ++c) {
        const Tiling& t = nt.candidates[c];
        const bool chosen = t.label() == best;
        if (c >= kReportedCandidates && !(chosen && !chosen_listed)) continue;
        chosen_listed = chosen_listed || chosen;
        TilingCandidate tc;
        tc.scheme = to_string(t.scheme);
        tc.tiles = t.label();
        tc.l1_bytes = t.l1_bytes;
        tc.predicted_cycles = std::llround(t.cost.total());
        tc.chosen = chosen;
        l.candidates.push_back(tc);
      }
    }
    in.layers.push_back(l);
  }
  const mem::MemoryPlan& mp = r.compiled.memory;
  if (!mp.buffers.empty() && mp.plan.place.size() == mp.buffers.size()) {
    in.has_l2_plan = true;
    in.l2_plan.strategy = mp.plan.planner;
    const bool two = mp.plan.planner == "two-stack";
    if (two) {
      in.l2_plan.stacks = {{"A", mp.plan.stack_peak[0]}, {"B", mp.plan.stack_peak[1]}};
    } else {
      in.l2_plan.stacks = {{"L2", mp.plan.peak}};
    }
    for (size_t b = 0; b < mp.buffers.size(); ++b) {
      L2Buffer buf;
      buf.name = mp.buffers[b].name;
      buf.stack = two ? (mp.plan.place[b].stack ? "B" : "A") : "L2";
      buf.offset = mp.plan.place[b].offset;
      buf.bytes = mp.buffers[b].size;
      buf.first = mp.buffers[b].first;
      buf.last = mp.buffers[b].last;
      in.l2_plan.buffers.push_back(buf);
    }
  }
  *out = in;
  return true;
}

}  // namespace at::explore
