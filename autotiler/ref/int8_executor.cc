#include "ref/int8_executor.h"

#include "ops/op.h"
#include "ref/int8_ctx.h"
#include "ref/int8_ops.h"

namespace at::ref {
namespace {

std::string where(const Graph& g, const Loc& l) {
  const std::string f = l.file.empty() ? g.file : l.file;
  return l.line ? f + ":" + std::to_string(l.line) + ":" + std::to_string(l.col) : f;
}

}  // namespace

bool is_int8_graph(const Graph& g) {
  for (const Tensor& t : g.tensors)
    if (t.dtype != DType::kInt8 && t.dtype != DType::kUint8) return false;
  return !g.tensors.empty();
}

std::vector<float> dequantize(const std::vector<int32_t>& q, const Tensor& t) {
  std::vector<float> v(q.size());
  for (size_t i = 0; i < q.size(); ++i) v[i] = float(double(t.scale) * q[i]);
  return v;
}

std::vector<int32_t> quantize_input(const std::vector<float>& x, const Tensor& t) {
  const int8::Clamp c = int8::type_clamp(t.dtype == DType::kUint8);
  std::vector<int32_t> q(x.size());
  for (size_t i = 0; i < x.size(); ++i) q[i] = int8::quantize(x[i], double(t.scale), c);
  return q;
}

bool run_int8(const Graph& g, const WeightSet& w, const std::vector<int32_t>& input, Int8Result* r,
              std::string* err) {
  const Tensor* in_t = g.tensor(g.input.tensor);
  if (!in_t || int64_t(input.size()) != in_t->shape.elems()) {
    *err = g.file + ": error: the input has " + std::to_string(input.size()) +
           " values, the graph's input " + (in_t ? to_string(in_t->shape) : "?") + " needs " +
           std::to_string(in_t ? in_t->shape.elems() : 0) + "\n";
    return false;
  }
  if (!is_int8_graph(g)) {
    *err = g.file + ": error: not an int8 graph (every tensor must be int8 or uint8)\n";
    return false;
  }
  if (w.nodes.size() != g.nodes.size()) {
    *err = g.file + ": error: the weight set does not belong to this graph\n";
    return false;
  }
  const int8::Clamp in_c = int8::type_clamp(in_t->dtype == DType::kUint8);
  for (int32_t q : input)
    if (q < in_c.lo || q > in_c.hi) {
      *err = g.file + ": error: input value " + std::to_string(q) + " is outside " +
             to_string(in_t->dtype) + "\n";
      return false;
    }
  r->outputs.assign(g.nodes.size(), {});
  auto value = [&](const std::string& name) -> const std::vector<int32_t>* {
    const int p = g.producer(name);
    return p < 0 ? &input : &r->outputs[size_t(p)];
  };
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    const NodeParams& np = w.nodes[i];
    const Tensor* t0 = g.tensor(n.inputs.at(0));
    const Tensor* out = g.tensor(n.output);
    if (!t0 || !out) {
      *err = where(g, n.loc) + ": error: node '" + n.name + "' reads an unknown tensor\n";
      return false;
    }
    const int64_t wneed = n.weights ? n.weights->count : 0;
    const int64_t bneed = n.bias ? n.bias->count : 0;
    if (int64_t(np.weights_i8.size()) != wneed || int64_t(np.bias_i32.size()) != bneed) {
      *err = where(g, n.loc) + ": error: node '" + n.name + "' has " +
             std::to_string(np.weights_i8.size()) + " weights and " +
             std::to_string(np.bias_i32.size()) + " biases, the graph needs " +
             std::to_string(wneed) + " and " + std::to_string(bneed) + "\n";
      return false;
    }
    const Int8Ctx c{
        n,
        np.weights_i8,
        np.bias_i32,
        out->shape.c,
        out,
        [&](size_t k) { return value(n.inputs.at(k)); },
        [&](size_t k) { return k < n.inputs.size() ? g.tensor(n.inputs[k]) : nullptr; }};
    std::vector<int32_t> cur = *value(n.inputs[0]);
    Shape s = t0->shape;
    for (const Op& op : n.ops) {
      std::string why;
      if (!op_def(op.kind).reference_int8(op, c, &cur, &s, &why)) {
        *err = where(g, op.loc.line ? op.loc : n.loc) + ": error: node '" + n.name + "': " + why +
               "\n";
        return false;
      }
    }
    r->outputs[i] = std::move(cur);
  }
  return true;
}

}  // namespace at::ref
