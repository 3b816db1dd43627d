#include "ref/float_ref.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace at::ref {
namespace {

using Mat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

float scale(int frac) {
  return std::ldexp(1.0f, -frac);
}

std::vector<float> to_real(const std::vector<int16_t>& v, int frac) {
  std::vector<float> out(v.size());
  const float s = scale(frac);
  for (size_t i = 0; i < v.size(); ++i) out[i] = float(v[i]) * s;
  return out;
}

// Convolution as one matrix product: W [cout][cin*k*k] x im2col [cin*k*k][oh*ow].
std::vector<float> conv_f(const std::vector<float>& in, const Shape is, const Mat& w,
                          const std::vector<float>& bias, const Op& op, int cout, Shape* os) {
  const int k = op.k;
  const int oh = (is.h + 2 * op.pad - k) / op.stride + 1;
  const int ow = (is.w + 2 * op.pad - k) / op.stride + 1;
  Mat cols = Mat::Zero(int64_t(is.c) * k * k, int64_t(oh) * ow);
  for (int ci = 0; ci < is.c; ++ci)
    for (int ky = 0; ky < k; ++ky)
      for (int kx = 0; kx < k; ++kx) {
        const int64_t row = (int64_t(ci) * k + ky) * k + kx;
        for (int oy = 0; oy < oh; ++oy) {
          const int iy = oy * op.stride - op.pad + ky;
          if (iy < 0 || iy >= is.h) continue;
          for (int ox = 0; ox < ow; ++ox) {
            const int ix = ox * op.stride - op.pad + kx;
            if (ix < 0 || ix >= is.w) continue;
            cols(row, int64_t(oy) * ow + ox) = in[size_t((int64_t(ci) * is.h + iy) * is.w + ix)];
          }
        }
      }
  Mat out = w * cols;
  if (!bias.empty())
    for (int co = 0; co < cout; ++co) out.row(co).array() += bias[size_t(co)];
  *os = Shape{cout, oh, ow};
  return std::vector<float>(out.data(), out.data() + out.size());
}

std::vector<float> pool_f(const std::vector<float>& in, const Shape is, int k, int stride,
                          Shape* os_out) {
  // is by value: os_out may alias the caller's input shape.
  const Shape os{is.c, (is.h - k) / stride + 1, (is.w - k) / stride + 1};
  std::vector<float> out(size_t(os.elems()));
  for (int c = 0; c < os.c; ++c)
    for (int oy = 0; oy < os.h; ++oy)
      for (int ox = 0; ox < os.w; ++ox) {
        float m = -INFINITY;
        for (int ky = 0; ky < k; ++ky)
          for (int kx = 0; kx < k; ++kx)
            m = std::max(
                m, in[size_t((int64_t(c) * is.h + oy * stride + ky) * is.w + ox * stride + kx)]);
        out[size_t((int64_t(c) * os.h + oy) * os.w + ox)] = m;
      }
  *os_out = os;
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
  std::vector<float> bias;
  if (n.bias) bias = to_real(w.nodes[i].bias, n.bias->frac);
  for (const Op& op : n.ops) {
    if (op.kind == OpKind::kConv || op.kind == OpKind::kLinear) {
      const std::vector<float> wr = to_real(w.nodes[i].weights, n.weights->frac);
      const int64_t cols = int64_t(wr.size()) / cout;
      const Mat wm = Eigen::Map<const Mat>(wr.data(), cout, cols);
      if (op.kind == OpKind::kConv) {
        cur =
            conv_f(cur, s, wm, n.has(OpKind::kSetBias) ? bias : std::vector<float>{}, op, cout, &s);
      } else {
        const Eigen::Map<const Eigen::VectorXf> v(cur.data(), int64_t(cur.size()));
        Eigen::VectorXf o = wm * v;
        if (!bias.empty()) o += Eigen::Map<const Eigen::VectorXf>(bias.data(), cout);
        cur.assign(o.data(), o.data() + o.size());
        s = Shape{cout, 1, 1};
      }
    } else if (op.kind == OpKind::kMaxPool) {
      cur = pool_f(cur, s, op.k, op.stride, &s);
    } else if (op.kind == OpKind::kRelu) {
      for (float& v : cur) v = std::max(v, 0.0f);
    } else if (op.kind == OpKind::kAdd) {
      const std::vector<float> b = in(1);
      for (size_t j = 0; j < cur.size(); ++j) cur[j] += b[j];
    }
  }
  return cur;
}

bool check(const Graph& g, const WeightSet& w, const std::vector<int16_t>& input,
           std::string* err) {
  const Tensor* in_t = g.tensor(g.input.tensor);
  if (!in_t || int64_t(input.size()) != in_t->shape.elems() || w.nodes.size() != g.nodes.size()) {
    *err = g.file + ": error: the input or the weights do not match the graph\n";
    return false;
  }
  return true;
}

}  // namespace

bool run_float(const Graph& g, const WeightSet& w, const std::vector<int16_t>& input,
               std::vector<std::vector<float>>* outputs, std::string* err) {
  if (!check(g, w, input, err)) return false;
  const std::vector<float> x = to_real(input, g.tensor(g.input.tensor)->frac);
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
