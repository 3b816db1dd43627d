// Add (same shape, or a per-channel constant), Sub, Mul and Div by a per-channel constant,
// Gemm and MatMul (to linear), Concat.
#include "front/onnx/onnx_ops.h"

namespace at::onnx_in {
namespace {

// The per-channel values of constant k broadcast over x (numpy rules), or false when it
// varies along another axis or would enlarge x.
bool per_channel(const Dims& x, const Dense& k, std::vector<float>* v) {
  if (!k.is_float || k.dims.size() > x.size()) return false;
  const int ch = channel_axis(x);
  const size_t off = x.size() - k.dims.size();
  bool along_channels = false;
  for (size_t a = 0; a < k.dims.size(); ++a) {
    if (k.dims[a] == 1) continue;
    if (int(a + off) != ch || k.dims[a] != x[size_t(ch)]) return false;
    along_channels = true;
  }
  const int64_t c = x.empty() ? 1 : x[size_t(ch)];
  v->assign(size_t(c), k.f.empty() ? 0.f : k.f[0]);
  if (along_channels) *v = k.f;
  return true;
}

}  // namespace

namespace {

enum class Arith { kAdd, kSub, kMul, kDiv };

// Add, Sub, Mul, Div with a per-channel constant: the affine map y = x * s + b per channel
// (a batch_norm layer: folded into a conv or linear before it, else a depthwise 1x1 conv).
// Add also takes two computed tensors of the same shape; constants fold.
bool arith(OpCtx& c, Arith op) {
  const Val *a, *b;
  if (!c.need(0, "A", &a) || !c.need(1, "B", &b) || !c.at_most_outputs(1)) return false;
  auto apply = [op](float x, float y) {
    switch (op) {
      case Arith::kAdd:
        return x + y;
      case Arith::kSub:
        return x - y;
      case Arith::kMul:
        return x * y;
      default:
        return x / y;
    }
  };
  if (a->constant && b->constant) {
    const Dense &x = *a->constant, &y = *b->constant;
    if (!x.is_float || !y.is_float || (x.dims != y.dims && y.count() != 1))
      return c.error("constant operands " + dims_str(x.dims) + " and " + dims_str(y.dims) +
                     " are not supported (FLOAT, same shape or a scalar B)");
    Dense r = x;
    for (size_t k = 0; k < r.f.size(); ++k) r.f[k] = apply(r.f[k], y.f[y.f.size() == 1 ? 0 : k]);
    c.set_constant(0, std::move(r));
    return true;
  }
  if (!a->constant && !b->constant) {
    if (op != Arith::kAdd)
      return c.error(c.node.op_type() +
                     " of two computed tensors is not supported (one operand must be a "
                     "per-channel constant)");
    if (a->dims != b->dims)
      return c.error("operands " + dims_str(a->dims) + " and " + dims_str(b->dims) +
                     " differ; Add needs the same shape (or a per-channel constant)");
    Layer& l = c.emit(LayerKind::kAdd);
    l.inputs.push_back(c.input(1));
    c.set_output(0, a->dims);
    return true;
  }
  const int kx = a->constant ? 1 : 0;
  const Dims& x = (kx ? b : a)->dims;
  const Dense& k = *(kx ? a : b)->constant;
  std::vector<float> v;
  if (!per_channel(x, k, &v))
    return c.error("the constant " + dims_str(k.dims) + " is not per channel of " + dims_str(x) +
                   " (FLOAT, one value or one per channel, broadcast along the channel axis)");
  if ((op == Arith::kSub || op == Arith::kDiv) && kx == 1)
    return c.error(c.node.op_type() +
                   " of a constant by a computed tensor is not supported (only tensor " +
                   (op == Arith::kSub ? "- constant" : "/ constant") + ")");
  std::vector<float> scale(v.size(), 1.f), shift(v.size(), 0.f);
  for (size_t i = 0; i < v.size(); ++i) {
    if (op == Arith::kAdd) shift[i] = v[i];
    if (op == Arith::kSub) shift[i] = -v[i];
    if (op == Arith::kMul) scale[i] = v[i];
    if (op == Arith::kDiv) {
      if (v[i] == 0) return c.error("division by a zero constant");
      scale[i] = 1.f / v[i];
    }
  }
  Layer& l = c.emit(LayerKind::kBatchNorm);
  l.inputs = {c.input(kx)};
  l.weights = scale;
  l.bias = shift;
  l.out = int(v.size());
  c.set_output(0, x);
  return true;
}

}  // namespace

bool convert_add(OpCtx& c) {
  return arith(c, Arith::kAdd);
}
bool convert_sub(OpCtx& c) {
  return arith(c, Arith::kSub);
}
bool convert_mul(OpCtx& c) {
  return arith(c, Arith::kMul);
}
bool convert_div(OpCtx& c) {
  return arith(c, Arith::kDiv);
}

namespace {

// A linear layer from a [1,K] (or [K,1] read transposed, or [K]) input: weights [N][K].
bool linear_input(OpCtx& c, bool trans_a, int64_t* k_out) {
  const Dims* x;
  if (!c.need_tensor(0, &x)) return false;
  const Dims& d = *x;
  int64_t m = -1, k = -1;
  if (d.size() == 2) {
    m = trans_a ? d[1] : d[0];
    k = trans_a ? d[0] : d[1];
  } else if (d.size() == 1 && !trans_a) {
    m = 1;
    k = d[0];
  }
  if (m != 1) return c.error("input A " + dims_str(d) + " must be one row [1,K] (batch 1, 2-D)");
  *k_out = k;
  return true;
}

}  // namespace

bool convert_gemm(OpCtx& c) {
  int64_t trans_a = 0, trans_b = 0;
  float alpha = 1, beta = 1;
  if (!c.get_int("transA", &trans_a) || !c.get_int("transB", &trans_b) ||
      !c.get_float("alpha", &alpha) || !c.get_float("beta", &beta) || !c.at_most_outputs(1))
    return false;
  int64_t kin;
  const Dense *b, *cc = nullptr;
  if (!linear_input(c, trans_a != 0, &kin) || !c.need_const(1, "B", &b)) return false;
  if (c.has_input(2) && !c.need_const(2, "C", &cc)) return false;
  if (!b->is_float || b->dims.size() != 2 || b->dims[trans_b ? 1 : 0] != kin)
    return c.error(
        "B " + dims_str(b->dims) + " must be FLOAT " +
        (trans_b ? "[N," + std::to_string(kin) + "]" : "[" + std::to_string(kin) + ",N]"));
  const int64_t n = b->dims[trans_b ? 0 : 1];
  Layer& l = c.emit(LayerKind::kLinear);
  l.out = int(n);
  l.weights.resize(size_t(n * kin));
  for (int64_t o = 0; o < n; ++o)
    for (int64_t i = 0; i < kin; ++i)
      l.weights[size_t(o * kin + i)] = alpha * b->f[size_t(trans_b ? o * kin + i : i * n + o)];
  if (cc) {
    const bool scalar = cc->count() == 1;
    if (!cc->is_float || !(scalar || (cc->count() == n && cc->dims.back() == n)))
      return c.error("C " + dims_str(cc->dims) +
                     " must be FLOAT [N], [1,N] or a scalar (N = " + std::to_string(n) + ")");
    l.bias.resize(size_t(n));
    for (int64_t o = 0; o < n; ++o) l.bias[size_t(o)] = beta * cc->f[scalar ? 0 : size_t(o)];
  }
  c.set_output(0, {1, n});
  return true;
}

bool convert_matmul(OpCtx& c) {
  int64_t kin;
  const Dense* b;
  if (!c.at_most_outputs(1) || !linear_input(c, false, &kin) || !c.need_const(1, "B", &b))
    return false;
  if (!b->is_float || b->dims.size() != 2 || b->dims[0] != kin)
    return c.error("B " + dims_str(b->dims) + " must be FLOAT [" + std::to_string(kin) + ",N]");
  const int64_t n = b->dims[1];
  Layer& l = c.emit(LayerKind::kLinear);
  l.out = int(n);
  l.weights.resize(size_t(n * kin));
  for (int64_t o = 0; o < n; ++o)
    for (int64_t i = 0; i < kin; ++i) l.weights[size_t(o * kin + i)] = b->f[size_t(i * n + o)];
  const Dims* x;
  c.need_tensor(0, &x);
  c.set_output(0, x->size() == 1 ? Dims{n} : Dims{1, n});
  return true;
}

bool convert_concat(OpCtx& c) {
  if (!c.at_most_outputs(1)) return false;
  int64_t axis = 0;
  if (!c.attrs.has("axis")) return c.error("attribute 'axis' is required");
  if (!c.get_int("axis", &axis)) return false;
  if (c.node.input_size() < 1) return c.error("Concat needs at least one input");
  std::vector<const Dims*> ins;
  for (int k = 0; k < c.node.input_size(); ++k) {
    const Dims* d;
    if (!c.need_tensor(k, &d)) return false;
    ins.push_back(d);
  }
  const Dims& d0 = *ins[0];
  const int rank = int(d0.size());
  if (axis < -rank || axis >= rank)
    return c.error("axis " + std::to_string(axis) + " is outside rank " + std::to_string(rank));
  if (axis < 0) axis += rank;
  if (axis != channel_axis(d0))
    return c.error("axis " + std::to_string(axis) + " of " + dims_str(d0) +
                   " is not supported: Concat joins channels (axis " +
                   std::to_string(channel_axis(d0)) + ")");
  Dims out = d0;
  for (size_t k = 1; k < ins.size(); ++k) {
    const Dims& d = *ins[k];
    bool same = d.size() == d0.size();
    for (size_t a = 0; same && a < d.size(); ++a)
      if (int64_t(a) != axis && d[a] != d0[a]) same = false;
    if (!same)
      return c.error("inputs " + dims_str(d0) + " and " + dims_str(d) +
                     " differ outside the concatenation axis");
    out[size_t(axis)] += d[size_t(axis)];
  }
  if (channel_axis(out) != axis)
    return c.error("the result " + dims_str(out) + " does not keep the channel axis");
  Layer& l = c.emit(LayerKind::kConcat);
  for (int k = 1; k < c.node.input_size(); ++k) l.inputs.push_back(c.input(k));
  c.set_output(0, out);
  return true;
}

}  // namespace at::onnx_in
