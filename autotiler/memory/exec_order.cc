#include "memory/exec_order.h"

#include <algorithm>
#include <map>
#include <unordered_map>

#include "memory/inplace.h"

namespace at::mem {

namespace {

int64_t round_up(int64_t v, int64_t a) {
  return (v + a - 1) / a * a;
}

// The graph as index arrays: for each node its input tensors, output tensor, param bytes.
struct Dag {
  int n = 0;
  std::vector<std::vector<int>> in;  // tensor ids
  std::vector<int> out;
  std::vector<int64_t> params;
  std::vector<int64_t> tbytes;
  std::vector<int> producer;   // per tensor, -1 for the input
  std::vector<int> consumers;  // per tensor
  std::vector<bool> is_output;
  std::vector<uint64_t> pred;  // per node, mask of producer nodes (n <= 64)
  std::vector<bool> eltwise;   // per node: may write over a dying input (when inplace)
};

bool build(const Graph& g, int64_t align, bool inplace, Dag* d, std::string* err) {
  std::map<std::string, int> t;
  for (size_t i = 0; i < g.tensors.size(); ++i) t[g.tensors[i].name] = int(i);
  d->n = int(g.nodes.size());
  const size_t nt = g.tensors.size();
  d->tbytes.resize(nt);
  for (size_t i = 0; i < nt; ++i) d->tbytes[i] = round_up(g.tensors[i].bytes(), align);
  d->producer.assign(nt, -1);
  d->consumers.assign(nt, 0);
  d->is_output.assign(nt, false);
  d->in.resize(d->n);
  d->out.resize(d->n);
  d->params.resize(d->n);
  d->pred.assign(d->n, 0);
  d->eltwise.assign(d->n, false);
  for (int i = 0; i < d->n; ++i) {
    d->eltwise[i] = inplace && is_elementwise(g.nodes[i]);
    const Node& nd = g.nodes[i];
    auto it = t.find(nd.output);
    if (it == t.end()) {
      if (err) *err = "node '" + nd.name + "' writes unknown tensor '" + nd.output + "'";
      return false;
    }
    d->out[i] = it->second;
    d->producer[it->second] = i;
    d->params[i] = (nd.weights ? round_up(nd.weights->count * 2, align) : 0) +
                   (nd.bias ? round_up(nd.bias->count * 2, align) : 0);
  }
  for (int i = 0; i < d->n; ++i)
    for (const std::string& name : g.nodes[i].inputs) {
      auto it = t.find(name);
      if (it == t.end()) {
        if (err) *err = "node '" + g.nodes[i].name + "' reads unknown tensor '" + name + "'";
        return false;
      }
      d->in[i].push_back(it->second);
      ++d->consumers[it->second];
      const int p = d->producer[it->second];
      if (p >= 0 && p < 64) d->pred[i] |= uint64_t(1) << p;
    }
  for (const std::string& o : g.outputs) {
    auto it = t.find(o);
    if (it != t.end()) d->is_output[it->second] = true;
  }
  return true;
}

// Bytes live while node v runs after the set done, and the live set's bytes afterwards.
struct Walk {
  const Dag& d;
  std::vector<int> left;  // consumers not yet run, per tensor
  int64_t alive = 0;      // bytes of tensors produced (or input) still needed
  explicit Walk(const Dag& dag) : d(dag), left(dag.consumers) {
    for (size_t t = 0; t < d.tbytes.size(); ++t)
      if (d.producer[t] < 0 && (left[t] > 0 || d.is_output[t])) alive += d.tbytes[t];
  }
  int64_t run(int v) {
    // An in-place node's output takes the buffer of an input that dies here (inplace.h).
    bool shares = false;
    if (d.eltwise[v])
      for (int t : d.in[v])
        shares |= left[t] == 1 && !d.is_output[t] && d.producer[t] >= 0 &&
                  d.tbytes[t] == d.tbytes[d.out[v]];
    const int64_t during = alive + (shares ? 0 : d.tbytes[d.out[v]]) + d.params[v];
    for (int t : d.in[v])
      if (--left[t] == 0 && !d.is_output[t]) alive -= d.tbytes[t];
    if (left[d.out[v]] > 0 || d.is_output[d.out[v]]) alive += d.tbytes[d.out[v]];
    return during;
  }
  void undo(int v) {
    if (left[d.out[v]] > 0 || d.is_output[d.out[v]]) alive -= d.tbytes[d.out[v]];
    for (auto it = d.in[v].rbegin(); it != d.in[v].rend(); ++it)
      if (left[*it]++ == 0 && !d.is_output[*it]) alive += d.tbytes[*it];
  }
};

class Dp {
 public:
  explicit Dp(const Dag& d) : d_(d), w_(d) {}
  static constexpr size_t kMaxStates = 1 << 20;
  // Least achievable peak of the remaining nodes after the set done; -1 if too many states.
  int64_t solve(uint64_t done) {
    if (done == full()) return 0;
    auto it = memo_.find(done);
    if (it != memo_.end()) return it->second.first;
    if (memo_.size() >= kMaxStates) {
      overflow_ = true;
      return 0;
    }
    int64_t best = -1;
    int choice = -1;
    for (int v = 0; v < d_.n; ++v) {
      const uint64_t bit = uint64_t(1) << v;
      if ((done & bit) || (d_.pred[v] & ~done)) continue;
      const int64_t during = w_.run(v);
      const int64_t rest = solve(done | bit);
      w_.undo(v);
      const int64_t peak = std::max(during, rest);
      if (best < 0 || peak < best) {
        best = peak;
        choice = v;
      }
    }
    memo_[done] = {best, choice};
    return best;
  }
  bool overflow() const { return overflow_; }
  std::vector<int> order() const {
    std::vector<int> o;
    uint64_t done = 0;
    while (done != full()) {
      const int v = memo_.at(done).second;
      o.push_back(v);
      done |= uint64_t(1) << v;
    }
    return o;
  }

 private:
  uint64_t full() const { return d_.n == 64 ? ~uint64_t(0) : (uint64_t(1) << d_.n) - 1; }
  const Dag& d_;
  Walk w_;
  std::unordered_map<uint64_t, std::pair<int64_t, int>> memo_;  // lookups only
  bool overflow_ = false;
};

}  // namespace

int64_t order_live_peak(const Graph& g, const std::vector<int>& order, int64_t align,
                        bool inplace) {
  Dag d;
  if (!build(g, align, inplace, &d, nullptr)) return -1;
  Walk w(d);
  int64_t peak = w.alive;
  for (int v : order) peak = std::max(peak, w.run(v));
  return peak;
}

bool choose_order(const Graph& g, int64_t align, std::vector<int>* order, std::string* err,
                  bool inplace) {
  Dag d;
  if (!build(g, align, inplace, &d, err)) return false;
  order->clear();
  for (int i = 0; i < d.n; ++i) order->push_back(i);
  for (int i = 0; i < d.n; ++i)
    for (const std::string& name : g.nodes[i].inputs) {
      const int p = g.producer(name);
      if (p >= i) {
        if (err) *err = "node '" + g.nodes[i].name + "' reads '" + name + "' before it is written";
        return false;
      }
    }
  if (d.n == 0 || d.n > 64) return true;
  Dp dp(d);
  dp.solve(0);
  if (dp.overflow()) return true;
  const std::vector<int> best = dp.order();
  // Keep the graph order unless the new one is strictly better.
  if (order_live_peak(g, best, align, inplace) < order_live_peak(g, *order, align, inplace))
    *order = best;
  return true;
}

Graph reorder_graph(const Graph& g, const std::vector<int>& order) {
  Graph r = g;
  r.nodes.clear();
  for (int i : order) r.nodes.push_back(g.nodes[i]);
  r.tensors.clear();
  for (const Tensor& t : g.tensors)
    if (g.producer(t.name) < 0) r.tensors.push_back(t);
  for (const Node& nd : r.nodes)
    if (const Tensor* t = g.tensor(nd.output)) r.tensors.push_back(*t);
  return r;
}

}  // namespace at::mem
