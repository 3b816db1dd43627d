#include "ref/float_ref.h"

#include "ops/op.h"

#include <algorithm>
#include <cmath>

namespace at::ref {
namespace {

float scale(int frac) {
  return std::ldexp(1.0f, -frac);
}

std::vector<float> to_real(const std::vector<int16_t>& v, int frac) {
  std::vector<float> out(v.size());
  const float s = scale(frac);
  for (size_t i = 0; i < v.size(); ++i) out[i] = float(v[i]) * s;
  return out;
}

}  // namespace

namespace {

// One node in float; in(k) is the real value of the node's k-th input.
template <typename In>
std::vector<float> float_node(const Graph& g, const WeightSet& w, size_t i, In in) {
  const Node& n = g.nodes[i];
  Shape s = g.tensor(n.inputs.at(0))->shape;
  std::vector<float> cur = in(0);
  const int cout = g.tensor(n.output)->shape.c;
  std::vector<float> bias, weights;
  auto real = [](const Param& p, const std::vector<int16_t>& fx, const std::vector<float>& f) {
    return p.dtype == DType::kFloat32 ? f : to_real(fx, p.frac);
  };
  if (n.bias) bias = real(*n.bias, w.nodes[i].bias, w.nodes[i].bias_f);
  if (n.weights) weights = real(*n.weights, w.nodes[i].weights, w.nodes[i].weights_f);
  const FloatCtx fc{n,
                    weights,
                    bias,
                    cout,
                    in,
                    [&](size_t k) { return k < n.inputs.size() ? g.tensor(n.inputs[k]) : nullptr; },
                    g.tensor(n.output)};
  for (const Op& op : n.ops) op_def(op.kind).reference_float(op, fc, &cur, &s);
  return cur;
}

// Float32 and fixed16 graphs run in float; an 8-bit graph's float is its quantiser's.
template <typename T>
bool check(const Graph& g, const WeightSet& w, const std::vector<T>& input, std::string* err) {
  const Tensor* in_t = g.tensor(g.input.tensor);
  if (!in_t || int64_t(input.size()) != in_t->shape.elems() || w.nodes.size() != g.nodes.size()) {
    *err = g.file + ": error: the input or the weights do not match the graph\n";
    return false;
  }
  for (const Tensor& t : g.tensors)
    if (t.dtype != DType::kFixed16 && t.dtype != DType::kFloat32) {
      *err = g.file + ": error: tensor '" + t.name + "' is " + to_string(t.dtype) +
             ": the float reference runs float32 and fixed16 graphs\n";
      return false;
    }
  return true;
}

}  // namespace

bool run_float(const Graph& g, const WeightSet& w, const std::vector<int16_t>& input,
               std::vector<std::vector<float>>* outputs, std::string* err) {
  if (!check(g, w, input, err)) return false;
  return run_float_real(g, w, to_real(input, g.tensor(g.input.tensor)->frac), outputs, err);
}

bool run_float_real(const Graph& g, const WeightSet& w, const std::vector<float>& x,
                    std::vector<std::vector<float>>* outputs, std::string* err) {
  if (!check(g, w, x, err)) return false;
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    for (const std::optional<Param>* p : {&n.weights, &n.bias}) {
      if (!*p) continue;
      const NodeParams& np = w.nodes[i];
      const bool is_w = p == &n.weights;
      const size_t have = (*p)->dtype == DType::kFloat32 ? (is_w ? np.weights_f : np.bias_f).size()
                                                         : (is_w ? np.weights : np.bias).size();
      if (int64_t(have) != (*p)->count) {
        *err = g.file + ": error: node '" + n.name + "' has " + std::to_string(have) + " " +
               (is_w ? "weights" : "biases") + ", the graph needs " + std::to_string((*p)->count) +
               "\n";
        return false;
      }
    }
  }
  outputs->assign(g.nodes.size(), {});
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    (*outputs)[i] = float_node(g, w, i, [&](size_t k) {
      const int p = g.producer(n.inputs.at(k));
      return p < 0 ? x : (*outputs)[size_t(p)];
    });
  }
  return true;
}

bool run_float_layerwise(const Graph& g, const WeightSet& w, const std::vector<int16_t>& input,
                         const RefResult& fx, std::vector<std::vector<float>>* outputs,
                         std::string* err) {
  if (!check(g, w, input, err)) return false;
  if (fx.outputs.size() != g.nodes.size()) {
    *err = g.file + ": error: the fixed-point result does not belong to this graph\n";
    return false;
  }
  outputs->assign(g.nodes.size(), {});
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    (*outputs)[i] = float_node(g, w, i, [&](size_t k) {
      const Tensor& t = *g.tensor(n.inputs.at(k));
      const int p = g.producer(t.name);
      return to_real(p < 0 ? input : fx.outputs[size_t(p)], t.frac);
    });
  }
  return true;
}

std::vector<LayerError> quantisation_error(const Graph& g, const RefResult& fx,
                                           const std::vector<std::vector<float>>& fl) {
  std::vector<LayerError> out(g.nodes.size());
  for (size_t i = 0; i < g.nodes.size() && i < fx.outputs.size() && i < fl.size(); ++i) {
    const int frac = g.tensor(g.nodes[i].output)->frac;
    const double lsb = std::ldexp(1.0, -frac);
    double max_abs = 0, sq = 0;
    const size_t n = std::min(fx.outputs[i].size(), fl[i].size());
    for (size_t j = 0; j < n; ++j) {
      const double e = std::fabs(double(fx.outputs[i][j]) * lsb - double(fl[i][j]));
      max_abs = std::max(max_abs, e);
      sq += e * e;
    }
    LayerError& le = out[i];
    le.max_abs = max_abs;
    le.rms = n ? std::sqrt(sq / double(n)) : 0.0;
    le.max_abs_lsb = max_abs / lsb;
    le.rms_lsb = le.rms / lsb;
  }
  return out;
}

}  // namespace at::ref
