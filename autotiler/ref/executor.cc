#include "ref/executor.h"

#include "ops/op.h"
#include "ref/ops.h"

namespace at::ref {

bool run_reference(const Graph& g, const WeightSet& w, const std::vector<int16_t>& input,
                   RefResult* r, std::string* err) {
  const Tensor* in_t = g.tensor(g.input.tensor);
  if (!in_t || int64_t(input.size()) != in_t->shape.elems()) {
    *err = g.file + ": error: the input has " + std::to_string(input.size()) +
           " values, the graph's input " + (in_t ? to_string(in_t->shape) : "?") + " needs " +
           std::to_string(in_t ? in_t->shape.elems() : 0) + "\n";
    return false;
  }
  if (w.nodes.size() != g.nodes.size()) {
    *err = g.file + ": error: the weight set does not belong to this graph\n";
    return false;
  }
  for (const Tensor& t : g.tensors)
    if (t.dtype != DType::kFixed16) {
      *err = g.file + ": error: tensor '" + t.name + "' is " + to_string(t.dtype) +
             ": the fixed16 reference runs fixed16 graphs only\n";
      return false;
    }
  r->outputs.assign(g.nodes.size(), {});
  r->checksums.assign(g.nodes.size(), 0);
  // The value of a tensor: the input or an earlier node's output.
  auto value = [&](const std::string& name, Shape* s) -> const std::vector<int16_t>* {
    const Tensor* t = g.tensor(name);
    if (!t) return nullptr;
    *s = t->shape;
    const int p = g.producer(name);
    return p < 0 ? &input : &r->outputs[size_t(p)];
  };
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    const NodeParams& np = w.nodes[i];
    Shape s;
    const std::vector<int16_t>* in = value(n.inputs.at(0), &s);
    if (!in) {
      *err = g.file + ": error: node '" + n.name + "' reads an unknown tensor\n";
      return false;
    }
    const int64_t wneed = n.weights ? n.weights->count : 0;
    const int64_t bneed = n.bias ? n.bias->count : 0;
    if (int64_t(np.weights.size()) != wneed || int64_t(np.bias.size()) != bneed) {
      *err = g.file + ": error: node '" + n.name + "' has " + std::to_string(np.weights.size()) +
             " weights and " + std::to_string(np.bias.size()) + " biases, the graph needs " +
             std::to_string(wneed) + " and " + std::to_string(bneed) + "\n";
      return false;
    }
    const int cout = g.tensor(n.output)->shape.c;
    std::vector<int16_t> cur = *in;
    const RefCtx rc{n,
                    np.weights,
                    np.bias,
                    cout,
                    [&](size_t k) {
                      Shape sk;
                      return value(n.inputs.at(k), &sk);
                    },
                    [&](size_t k) { return k < n.inputs.size() ? g.tensor(n.inputs[k]) : nullptr; },
                    g.tensor(n.output)};
    for (const Op& op : n.ops) op_def(op.kind).reference(op, rc, &cur, &s);
    r->checksums[i] = checksum(cur);
    r->outputs[i] = std::move(cur);
  }
  return true;
}

}  // namespace at::ref
