#include "front/stats.h"

#include <climits>

#include "ops/op.h"

namespace at {

NodeStats node_stats(const Graph& g, const Node& n) {
  NodeStats s;
  if (!n.inputs.empty())
    if (const Tensor* t = g.tensor(n.inputs[0])) s.in = t->shape;
  if (const Tensor* t = g.tensor(n.output)) {
    s.out = t->shape;
    s.out_bytes = t->bytes();
  }
  for (const std::optional<Param>* p : {&n.weights, &n.bias})
    if (*p) {
      s.params += (*p)->count;
      s.weight_bytes += (*p)->count * dtype_bytes((*p)->dtype);
    }
  if (const Op* body = body_op(n)) s.macs = op_def(body->kind).macs(*body, s.in, s.out);
  return s;
}

namespace {
// A verified node's counts are below 2^62, but a graph of many huge nodes could overflow.
void add_sat(int64_t* a, int64_t b) {
  *a = b > INT64_MAX - *a ? INT64_MAX : *a + b;
}
}  // namespace

GraphStats graph_stats(const Graph& g) {
  GraphStats t;
  for (const Node& n : g.nodes) {
    const NodeStats s = node_stats(g, n);
    add_sat(&t.macs, s.macs);
    if (const OpDef* d = body_def(n); d && d->convolution) add_sat(&t.conv_macs, s.macs);
    add_sat(&t.params, s.params);
    add_sat(&t.weight_bytes, s.weight_bytes);
    add_sat(&t.out_bytes, s.out_bytes);
  }
  return t;
}

std::string describe(const Node& n) {
  std::string s;
  for (const Op& op : n.ops) {
    if (!s.empty()) s += "+";
    s += op_def(op.kind).word(op);
  }
  return s;
}

}  // namespace at
