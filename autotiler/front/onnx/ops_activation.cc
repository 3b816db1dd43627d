// Element-wise activations (Relu, Clip, LeakyRelu, Sigmoid) and Softmax.
#include <cmath>
#include <limits>

#include "front/onnx/onnx_ops.h"

namespace at::onnx_in {
namespace {

bool unary(OpCtx& c, LayerKind kind, Layer** l) {
  const Dims* x;
  if (!c.need_tensor(0, &x) || !c.at_most_outputs(1)) return false;
  *l = &c.emit(kind);
  c.set_output(0, *x);
  return true;
}

// An optional scalar constant input of Clip (opset 11 on).
bool clip_bound(OpCtx& c, int k, const char* what, float* v) {
  if (!c.has_input(k)) return true;
  const Dense* d;
  if (!c.need_const(k, what, &d)) return false;
  if (!d->is_float || d->count() != 1)
    return c.error(std::string("the ") + what + " must be a FLOAT scalar, got " +
                   dims_str(d->dims));
  *v = d->f[0];
  return true;
}

}  // namespace

bool convert_relu(OpCtx& c) {
  Layer* l;
  return unary(c, LayerKind::kRelu, &l);
}

bool convert_sigmoid(OpCtx& c) {
  Layer* l;
  return unary(c, LayerKind::kSigmoid, &l);
}

bool convert_leaky_relu(OpCtx& c) {
  float alpha = 0.01f;
  if (!c.get_float("alpha", &alpha)) return false;
  if (!std::isfinite(alpha)) return c.error("alpha must be finite");
  Layer* l;
  if (!unary(c, LayerKind::kLeakyRelu, &l)) return false;
  l->alpha = alpha;
  return true;
}

bool convert_clip(OpCtx& c) {
  float lo = -std::numeric_limits<float>::infinity(), hi = -lo;
  if (c.opset < 11) {
    if (!c.get_float("min", &lo) || !c.get_float("max", &hi)) return false;
  } else if (!clip_bound(c, 1, "min", &lo) || !clip_bound(c, 2, "max", &hi)) {
    return false;
  }
  if (std::isnan(lo) || std::isnan(hi)) return c.error("min and max must not be NaN");
  Layer* l;
  if (!unary(c, LayerKind::kClip, &l)) return false;
  l->lo = lo;
  l->hi = hi;
  return true;
}

// The project's softmax runs over the channels of each pixel of its C x H x W tensor (see
// to_chw): ONNX's axis must name those channels. Before opset 13 the input is coerced to 2-D
// at axis, which is the same when every dimension from axis on, except the channels', is 1.
bool convert_softmax(OpCtx& c) {
  const Dims* x;
  if (!c.need_tensor(0, &x) || !c.at_most_outputs(1)) return false;
  const int rank = int(x->size());
  int64_t axis = c.opset < 13 ? 1 : -1;
  if (!c.get_int("axis", &axis)) return false;
  if (axis < -rank || axis >= std::max(rank, 1))
    return c.error("axis " + std::to_string(axis) + " is outside the input's rank " +
                   std::to_string(rank));
  if (axis < 0) axis += rank;
  const int ch = channel_axis(*x);
  bool ok;
  if (c.opset < 13) {
    // Rows: the dims before axis; the softmax runs over everything from axis on.
    ok = true;
    for (int a = int(axis); a < rank; ++a)
      if (a != ch && (*x)[size_t(a)] != 1) ok = false;
    if (ch < axis && (*x)[size_t(ch)] != 1) ok = false;
  } else {
    ok = axis == ch || (*x)[size_t(axis)] == 1;
    if (axis != ch && (*x)[size_t(axis)] == 1) {
      // A softmax over one value is 1 everywhere; the channel softmax differs, so refuse.
      ok = (*x)[size_t(ch)] == 1;
    }
  }
  if (!ok)
    return c.error("axis " + std::to_string(axis) + " of input " + dims_str(*x) +
                   " is not supported: the softmax must run over the channels (axis " +
                   std::to_string(ch) + ")");
  c.emit(LayerKind::kSoftmax);
  c.set_output(0, *x);
  return true;
}

}  // namespace at::onnx_in
