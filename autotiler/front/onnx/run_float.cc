#include "front/onnx/run_float.h"

#include "front/onnx/import.h"
#include "front/onnx/tensor.h"
#include "ops/op.h"

namespace at::onnx_in {

bool run_float_graph(const Graph& g, const FloatParams& p, const std::vector<float>& x,
                     std::vector<std::vector<float>>* outputs, std::string* err) {
  const Tensor* in_t = g.tensor(g.input.tensor);
  if (!in_t || int64_t(x.size()) != in_t->shape.elems() || p.weights.size() != g.nodes.size() ||
      p.bias.size() != g.nodes.size()) {
    *err = g.file + ": error: the input or the parameters do not match the graph\n";
    return false;
  }
  outputs->assign(g.nodes.size(), {});
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    auto in = [&](size_t k) -> std::vector<float> {
      const int q = g.producer(n.inputs.at(k));
      return q < 0 ? x : (*outputs)[size_t(q)];
    };
    Shape s = g.tensor(n.inputs.at(0))->shape;
    std::vector<float> cur = in(0);
    const FloatCtx fc{
        n,
        p.weights[i],
        p.bias[i],
        g.tensor(n.output)->shape.c,
        in,
        [&](size_t k) { return k < n.inputs.size() ? g.tensor(n.inputs[k]) : nullptr; },
        g.tensor(n.output)};
    for (const Op& op : n.ops) op_def(op.kind).reference_float(op, fc, &cur, &s);
    if (s != g.tensor(n.output)->shape || int64_t(cur.size()) != s.elems()) {
      *err = g.file + ": node '" + n.name + "': error: the float reference computed " +
             to_string(s) + " where the graph has " + to_string(g.tensor(n.output)->shape) + "\n";
      return false;
    }
    (*outputs)[i] = std::move(cur);
  }
  return true;
}

const std::vector<float>& tensor_values(const Graph& g, const std::vector<float>& x,
                                        const std::vector<std::vector<float>>& outputs,
                                        const std::string& t) {
  const int q = g.producer(t);
  return q < 0 ? x : outputs[size_t(q)];
}

bool import_and_run_float(const void* data, size_t size, const std::string& file, const Dense& x,
                          std::vector<std::string>* names, std::vector<std::vector<float>>* values,
                          std::string* err) {
  Graph g;
  FloatParams p;
  if (!import_onnx_bytes(data, size, file, ImportOptions{}, &g, &p, err)) return false;
  if (!x.is_float || x.count() != g.tensor(g.input.tensor)->shape.elems()) {
    *err = file + ": error: the test input does not match the model's input\n";
    return false;
  }
  std::vector<std::vector<float>> outs;
  if (!run_float_graph(g, p, x.f, &outs, err)) return false;
  names->clear();
  values->clear();
  for (const std::string& o : g.outputs) {
    names->push_back(o);
    values->push_back(tensor_values(g, x.f, outs, o));
  }
  return true;
}

}  // namespace at::onnx_in
