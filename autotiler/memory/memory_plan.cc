// plan_memory: execution order, lifetimes, weight buffers, L3 image, then the planner.
#include "memory/memory_plan.h"

#include <algorithm>
#include <map>

#include "memory/exec_order.h"
#include "memory/inplace.h"
#include "memory/stack_sim.h"
#include "memory/weight_streaming.h"

namespace at::mem {

namespace {

int64_t round_up(int64_t v, int64_t a) {
  return (v + a - 1) / a * a;
}

}  // namespace

int64_t param_bytes(const PlanOptions& opt, int n, const Node& nd, bool bias) {
  const std::vector<int64_t>& v = bias ? opt.bias_bytes : opt.weight_bytes;
  if (size_t(n) < v.size() && v[size_t(n)] >= 0) return v[size_t(n)];
  const auto& p = bias ? nd.bias : nd.weights;
  return p ? p->count * 2 : 0;
}

std::vector<int> step_of_node(const MemoryPlan& p) {
  std::vector<int> s(p.order.size(), -1);
  for (size_t i = 0; i < p.order.size(); ++i) s[p.order[i]] = int(i);
  return s;
}

std::vector<std::vector<int64_t>> occupancy(const MemoryPlan& p) {
  int steps = int(p.order.size());
  for (const Buffer& b : p.buffers) steps = std::max(steps, b.last + 1);
  std::vector<std::vector<int64_t>> occ(steps, std::vector<int64_t>(2, 0));
  for (size_t i = 0; i < p.buffers.size() && i < p.plan.place.size(); ++i) {
    const Buffer& b = p.buffers[i];
    const Placement& pl = p.plan.place[i];
    const int k = pl.stack ? 1 : 0;
    const int64_t base = k ? p.plan.stack_peak[0] : 0;
    for (int s = b.first; s <= b.last; ++s)
      occ[s][k] = std::max(occ[s][k], pl.offset + b.size - base);
  }
  return occ;
}

bool placed_entirely(const MemoryPlan& p, int n) {
  return size_t(n) < p.placement.size() && all_placed(p.placement[size_t(n)]);
}

int64_t tensor_address(const MemoryPlan& p, int t) {
  const int64_t own = size_t(t) < p.tensor_offset.size() ? p.tensor_offset[size_t(t)] : 0;
  return p.plan.place[size_t(p.tensor_buffer[size_t(t)])].offset + own;
}

namespace {

// Everything for one execution order: lifetimes, buffers, L3 image, streaming, the plan
// (without the capacity check, so orders can be compared first).
bool plan_for_order(const Graph& g, const PlanOptions& opt, const Planner& planner,
                    const std::vector<int>& order, MemoryPlan* out, std::string* err) {
  auto fail = [&](const std::string& m) {
    if (err) *err = m;
    return false;
  };
  const int n = int(g.nodes.size());
  MemoryPlan mp;
  mp.order = order;
  const std::vector<int> step = step_of_node(mp);
  std::map<std::string, int> tindex;
  for (size_t i = 0; i < g.tensors.size(); ++i) tindex[g.tensors[i].name] = int(i);
  // Lifetimes: producer step (input: 0) to the last consumer's step.
  const int nt = int(g.tensors.size());
  std::vector<int> first(nt, 0), last(nt, -1), prod(nt, -1);
  for (int i = 0; i < n; ++i) {
    const Node& nd = g.nodes[i];
    auto it = tindex.find(nd.output);
    if (it == tindex.end())
      return fail("node '" + nd.name + "' writes unknown tensor '" + nd.output + "'");
    prod[it->second] = i;
    first[it->second] = step[i];
  }
  for (int i = 0; i < n; ++i)
    for (const std::string& in : g.nodes[i].inputs) {
      auto it = tindex.find(in);
      if (it == tindex.end())
        return fail("node '" + g.nodes[i].name + "' reads unknown tensor '" + in + "'");
      if (prod[it->second] >= 0 && step[prod[it->second]] >= step[i])
        return fail("node '" + g.nodes[i].name + "' reads '" + in + "' before it is written");
      last[it->second] = std::max(last[it->second], step[i]);
    }
  for (const std::string& o : g.outputs) {
    auto it = tindex.find(o);
    if (it == tindex.end()) return fail("unknown network output '" + o + "'");
    last[it->second] = std::max(n - 1, first[it->second]);
  }
  for (int t = 0; t < nt; ++t) last[t] = std::max(last[t], first[t]);

  // Buffers in allocation order: tensors without a producer (the input) first, then per
  // step the node's output and its parameters.
  mp.tensor_buffer.assign(nt, -1);
  mp.weight_buffer.assign(n, -1);
  mp.bias_offset_in_buffer.assign(n, 0);
  mp.stream.assign(n, WeightStream{});
  // Concat by placement: a placed input is a slice of its concat's output; nested concats
  // make slices of slices, all in the buffer of the outermost output (the root).
  mp.placement = place_inputs(g);
  std::vector<int> parent(nt, -1);
  std::vector<int64_t> in_parent(nt, 0);
  for (int i = 0; i < n; ++i)
    for (size_t k = 0; k < mp.placement[i].size(); ++k)
      if (mp.placement[i][k].placed) {
        const int t = tindex[g.nodes[i].inputs[k]];
        parent[t] = tindex[g.nodes[i].output];
        in_parent[t] = mp.placement[i][k].offset;
      }
  std::vector<int> root(nt);
  mp.tensor_offset.assign(nt, 0);
  mp.slice_of.assign(nt, -1);
  for (int t = 0; t < nt; ++t) {
    int r = t;
    int64_t off = 0;
    for (; parent[r] >= 0; r = parent[r]) off += in_parent[r];
    root[t] = r;
    if (r != t) {
      mp.slice_of[t] = r;
      mp.tensor_offset[t] = off;
    }
  }
  // A root's buffer lives while any tensor in it does: from the first slice written to the
  // last read of a slice or of the whole.
  std::vector<int> bfirst = first, blast = last;
  for (int t = 0; t < nt; ++t) {
    bfirst[root[t]] = std::min(bfirst[root[t]], first[t]);
    blast[root[t]] = std::max(blast[root[t]], last[t]);
  }
  auto add_tensor = [&](int t) {
    const int r = root[t];
    if (mp.tensor_buffer[r] < 0) {
      Buffer b;
      b.name = g.tensors[r].name;
      b.kind = prod[r] < 0 ? BufferKind::kInput : BufferKind::kFeatureMap;
      b.size = round_up(g.tensors[r].bytes(), opt.align);
      b.first = bfirst[r];
      b.last = blast[r];
      mp.tensor_buffer[r] = int(mp.buffers.size());
      mp.buffers.push_back(b);
    }
    mp.tensor_buffer[t] = mp.tensor_buffer[r];
  };
  for (int t = 0; t < nt; ++t)
    if (prod[t] < 0) add_tensor(t);
  std::vector<bool> is_output(nt, false);
  for (const std::string& o : g.outputs) is_output[tindex[o]] = true;
  mp.inplace.assign(n, -1);
  for (int s = 0; s < n; ++s) {
    const int i = mp.order[s];
    const Node& nd = g.nodes[i];
    const int out_t = tindex[nd.output];
    // A slice is written where its concat wants it, never over its input; and an input
    // that is a slice shares its buffer with the rest of the concat.
    int k = -1;
    if (opt.inplace_eltwise && mp.slice_of[out_t] < 0)
      k = inplace_input(g, nd, [&](const std::string& name) {
        const int t = tindex[name];
        const int b = mp.tensor_buffer[t];
        return prod[t] >= 0 && !is_output[t] && last[t] == s && b >= 0 && mp.buffers[b].last == s &&
               mp.slice_of[t] < 0;
      });
    if (k >= 0) {
      const int b = mp.tensor_buffer[tindex[nd.inputs[k]]];
      mp.buffers[b].last = last[out_t];
      mp.buffers[b].name += "+" + nd.output;
      mp.tensor_buffer[out_t] = b;
      mp.inplace[i] = k;
    } else {
      add_tensor(out_t);
    }
    const int64_t wb = nd.weights ? round_up(param_bytes(opt, i, nd, false), opt.align) : 0;
    const int64_t bb = nd.bias ? round_up(param_bytes(opt, i, nd, true), opt.align) : 0;
    if (wb + bb == 0) continue;
    Buffer b;
    b.name = nd.name + ".params";
    b.kind = BufferKind::kWeights;
    b.size = wb + bb;
    b.first = b.last = s;
    mp.bias_offset_in_buffer[i] = nd.bias ? wb : 0;
    mp.weight_buffer[i] = int(mp.buffers.size());
    mp.buffers.push_back(b);
  }

  // The L3 image: per node (graph order) weights then bias, then the input tensor.
  mp.l3.assign(n, L3Params{});
  int64_t at = 0;
  for (int i = 0; i < n; ++i) {
    const Node& nd = g.nodes[i];
    L3Params& l = mp.l3[i];
    if (nd.weights) {
      l.weights_offset = at;
      l.weights_bytes = param_bytes(opt, i, nd, false);
      at += round_up(l.weights_bytes, opt.align);
    }
    if (nd.bias) {
      l.bias_offset = at;
      l.bias_bytes = param_bytes(opt, i, nd, true);
      at += round_up(l.bias_bytes, opt.align);
    }
  }
  mp.l3_input_offset = at;
  auto in = tindex.find(g.input.tensor);
  if (in != tindex.end()) at += round_up(g.tensors[in->second].bytes(), opt.align);
  mp.l3_size = at;

  if (opt.prefetch_weights || opt.weight_chunk_bytes > 0) {
    if (!stream_weights(g, opt, planner, &mp, err)) return false;
  } else if (!planner.plan(mp.buffers, 0, &mp.plan, err)) {
    return false;
  }
  *out = std::move(mp);
  return true;
}

}  // namespace

bool plan_memory(const Graph& g, const PlanOptions& opt, MemoryPlan* out, std::string* err) {
  auto fail = [&](const std::string& m) {
    if (err) *err = m;
    return false;
  };
  if (opt.align <= 0) return fail("alignment must be positive, got " + std::to_string(opt.align));
  std::unique_ptr<Planner> planner = make_planner(opt.planner);
  if (!planner) {
    std::string known;
    for (const std::string& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
    return fail("unknown planner '" + opt.planner + "' (known: " + known + ")");
  }
  std::vector<int> order;
  for (int i = 0; i < int(g.nodes.size()); ++i) order.push_back(i);
  MemoryPlan mp;
  if (!plan_for_order(g, opt, *planner, order, &mp, err)) return false;
  if (opt.reorder) {
    // The order with the least live bytes is not always best for a planner's rules (LIFO
    // stacks): plan both and keep the graph order unless the other is strictly better.
    std::vector<int> alt;
    if (!choose_order(g, opt.align, &alt, err, opt.inplace_eltwise)) return false;
    std::string why;
    if (alt != order) {
      MemoryPlan other;
      if (!plan_for_order(g, opt, *planner, alt, &other, err)) return false;
      why = "reorder: least-live order peaks at " + std::to_string(other.plan.peak) +
            " B, graph order at " + std::to_string(mp.plan.peak) + " B: ";
      if (other.plan.peak < mp.plan.peak) {
        mp = std::move(other);
        why += "reordered";
      } else {
        why += "graph order kept";
      }
    } else {
      why = "reorder: graph order already has the least live bytes";
    }
    mp.plan.note += "; " + why;
  }
  if (!check_capacity(mp.plan, opt.l2_capacity, err)) return false;
  *out = std::move(mp);
  return true;
}

}  // namespace at::mem
