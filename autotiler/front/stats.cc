#include "front/stats.h"

#include <climits>

namespace at {

NodeStats node_stats(const Graph& g, const Node& n) {
  NodeStats s;
  if (!n.inputs.empty())
    if (const Tensor* t = g.tensor(n.inputs[0])) s.in = t->shape;
  if (const Tensor* t = g.tensor(n.output)) s.out = t->shape;
  s.out_bytes = s.out.bytes();
  if (n.weights) s.params += n.weights->count;
  if (n.bias) s.params += n.bias->count;
  s.weight_bytes = s.params * 2;
  if (const Op* conv = n.find(OpKind::kConv)) {
    // Per element of the conv's own output, before a pooling epilogue.
    const int64_t oh = (int64_t(s.in.h) + 2 * conv->pad - conv->k) / conv->stride + 1;
    const int64_t ow = (int64_t(s.in.w) + 2 * conv->pad - conv->k) / conv->stride + 1;
    s.macs = int64_t(s.out.c) * oh * ow * s.in.c * conv->k * conv->k;
  } else if (n.has(OpKind::kLinear)) {
    s.macs = s.in.elems() * s.out.c;
  }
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
    if (n.has(OpKind::kConv)) add_sat(&t.conv_macs, s.macs);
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
    const std::string k = std::to_string(op.k);
    switch (op.kind) {
      case OpKind::kSetBias:
        s += "bias";
        break;
      case OpKind::kConv:
        s += "conv" + k + "x" + k;
        if (op.stride != 1) s += "/" + std::to_string(op.stride);
        if (op.pad) s += "p" + std::to_string(op.pad);
        break;
      case OpKind::kMaxPool:
        s += "pool" + k + "x" + k;
        if (op.stride != op.k) s += "/" + std::to_string(op.stride);
        break;
      default:
        s += to_string(op.kind);
    }
  }
  return s;
}

}  // namespace at
