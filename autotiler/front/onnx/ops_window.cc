// Conv, MaxPool, AveragePool, GlobalAveragePool, and the two ops that fold into them: Pad
// (into the next window op) and BatchNormalization (into the conv before it).
#include <cmath>

#include "front/onnx/onnx_ops.h"

namespace at::onnx_in {
namespace {

// Kernel, strides, pads (auto_pad resolved), dilations (1 only) and ceil_mode of a window
// op on x [1,C,H,W]; fills l's window fields and *oh, *ow.
bool read_window(OpCtx& c, const Dims& x, int64_t kh, int64_t kw, bool pool, Layer* l, int64_t* oh,
                 int64_t* ow) {
  std::vector<int64_t> kernel, strides = {1, 1}, pads = {0, 0, 0, 0}, dil = {1, 1};
  std::string auto_pad = "NOTSET";
  int64_t ceil_mode = 0;
  if (!c.get_ints("kernel_shape", &kernel) || !c.get_ints("strides", &strides) ||
      !c.get_ints("pads", &pads) || !c.get_ints("dilations", &dil) ||
      !c.get_string("auto_pad", &auto_pad))
    return false;
  if (pool && !c.get_int("ceil_mode", &ceil_mode)) return false;
  if (pool) {
    if (kernel.empty()) return c.error("attribute 'kernel_shape' is required");
  } else if (kernel.empty()) {
    kernel = {kh, kw};
  }
  if (kernel.size() != 2)
    return c.error("kernel_shape " + dims_str(kernel) + ": only 2-D kernels are supported");
  if (!pool && (kernel[0] != kh || kernel[1] != kw))
    return c.error("kernel_shape " + dims_str(kernel) + " differs from the weights' " +
                   dims_str({kh, kw}));
  if (strides.size() != 2) return c.error("strides " + dims_str(strides) + " must have 2 values");
  if (pads.size() != 4) return c.error("pads " + dims_str(pads) + " must have 4 values");
  if (dil.size() != 2) return c.error("dilations " + dims_str(dil) + " must have 2 values");
  if (dil[0] != 1 || dil[1] != 1)
    return c.error("dilations " + dims_str(dil) + " are not supported (only 1)");
  for (int64_t k : kernel)
    if (k < 1 || k > x[2] + 64 + x[3])
      return c.error("kernel_shape " + dims_str(kernel) + " is out of range");
  for (int64_t s : strides)
    if (s < 1 || s > 1 << 16) return c.error("strides " + dims_str(strides) + " must be >= 1");
  for (int64_t p : pads)
    if (p < 0 || p >= 1 << 16) return c.error("pads " + dims_str(pads) + " must be >= 0");
  if (ceil_mode != 0 && ceil_mode != 1) return c.error("ceil_mode must be 0 or 1");
  if (auto_pad != "NOTSET") {
    if (c.attrs.has("pads") && (pads[0] || pads[1] || pads[2] || pads[3]))
      return c.error("pads cannot go with auto_pad " + quoted(auto_pad));
    if (auto_pad == "VALID") {
      pads = {0, 0, 0, 0};
    } else if (auto_pad == "SAME_UPPER" || auto_pad == "SAME_LOWER") {
      for (int a = 0; a < 2; ++a) {
        const int64_t n = x[size_t(2 + a)], o = (n + strides[size_t(a)] - 1) / strides[size_t(a)];
        const int64_t total =
            std::max<int64_t>((o - 1) * strides[size_t(a)] + kernel[size_t(a)] - n, 0);
        const int64_t small = total / 2, big = total - small;
        pads[size_t(a)] = auto_pad == "SAME_UPPER" ? small : big;
        pads[size_t(a + 2)] = auto_pad == "SAME_UPPER" ? big : small;
      }
    } else {
      return c.error("auto_pad " + quoted(auto_pad) +
                     " is not one of NOTSET, SAME_UPPER, SAME_LOWER, VALID");
    }
  }
  l->kh = int(kernel[0]);
  l->kw = int(kernel[1]);
  l->sh = int(strides[0]);
  l->sw = int(strides[1]);
  l->pad_top = int(pads[0]);
  l->pad_left = int(pads[1]);
  l->pad_bottom = int(pads[2]);
  l->pad_right = int(pads[3]);
  l->ceil_mode = ceil_mode != 0;
  auto out_dim = [&](int64_t n, int64_t k, int64_t s, int64_t p0, int64_t p1) -> int64_t {
    const int64_t span = n + p0 + p1 - k;
    if (span < 0) return 0;
    int64_t o = ceil_mode ? (span + s - 1) / s + 1 : span / s + 1;
    if (ceil_mode && (o - 1) * s >= n + p0) --o;  // a window starting in the end padding
    return o;
  };
  *oh = out_dim(x[2], kernel[0], strides[0], pads[0], pads[2]);
  *ow = out_dim(x[3], kernel[1], strides[1], pads[1], pads[3]);
  if (*oh < 1 || *ow < 1)
    return c.error("the window " + dims_str(kernel) + " does not fit the padded input " +
                   dims_str(x));
  if (pads[0] >= kernel[0] || pads[2] >= kernel[0] || pads[1] >= kernel[1] || pads[3] >= kernel[1])
    return c.error("pads " + dims_str(pads) + " must be smaller than the kernel " +
                   dims_str(kernel));
  return true;
}

}  // namespace

bool convert_conv(OpCtx& c) {
  const Dims* x;
  const Dense *w, *b = nullptr;
  if (!c.need_map(0, &x) || !c.need_const(1, "weights", &w)) return false;
  if (c.has_input(2) && !c.need_const(2, "bias", &b)) return false;
  if (!c.at_most_outputs(1)) return false;
  if (!w->is_float || w->dims.size() != 4)
    return c.error("weights " + quoted(c.node.input(1)) +
                   " must be FLOAT [M, C/group, kH, kW], not " + dims_str(w->dims));
  int64_t group = 1;
  if (!c.get_int("group", &group)) return false;
  const int64_t cin = (*x)[1], m = w->dims[0];
  if (group < 1 || cin % group != 0 || m % group != 0)
    return c.error("group " + std::to_string(group) + " must divide the input channels (" +
                   std::to_string(cin) + ") and the output channels (" + std::to_string(m) + ")");
  if (w->dims[1] != cin / group)
    return c.error("weights " + dims_str(w->dims) + " do not match " + std::to_string(cin) +
                   " input channels in " + std::to_string(group) + " group(s)");
  if (b && (!b->is_float || b->count() != m))
    return c.error("bias " + dims_str(b->dims) + " must be FLOAT with " + std::to_string(m) +
                   " values");
  // A failed conversion stops the import, so the layer may be filled in place.
  Layer& out = c.emit(LayerKind::kConv);
  int64_t oh, ow;
  if (!read_window(c, *x, w->dims[2], w->dims[3], false, &out, &oh, &ow)) return false;
  out.group = int(group);
  out.out = int(m);
  out.weights = w->f;
  if (b) out.bias = b->f;
  c.set_output(0, {1, m, oh, ow});
  return true;
}

namespace {

bool convert_pool(OpCtx& c, LayerKind kind) {
  const Dims* x;
  if (!c.need_map(0, &x) || !c.at_most_outputs(1)) return false;
  int64_t storage = 0, count_include_pad = 0;
  if (!c.get_int("storage_order", &storage)) return false;
  if (storage != 0)
    return c.error("storage_order " + std::to_string(storage) + " is not supported (only 0)");
  if (kind == LayerKind::kAvgPool && !c.get_int("count_include_pad", &count_include_pad))
    return false;
  if (count_include_pad != 0 && count_include_pad != 1)
    return c.error("count_include_pad must be 0 or 1");
  Layer& out = c.emit(kind);
  int64_t oh, ow;
  if (!read_window(c, *x, 0, 0, true, &out, &oh, &ow)) return false;
  out.count_include_pad = count_include_pad != 0;
  c.set_output(0, {1, (*x)[1], oh, ow});
  return true;
}

}  // namespace

bool convert_max_pool(OpCtx& c) {
  return convert_pool(c, LayerKind::kMaxPool);
}
bool convert_average_pool(OpCtx& c) {
  return convert_pool(c, LayerKind::kAvgPool);
}

bool convert_global_average_pool(OpCtx& c) {
  const Dims* x;
  if (!c.need_map(0, &x) || !c.at_most_outputs(1)) return false;
  c.emit(LayerKind::kGlobalAvgPool);
  c.set_output(0, {1, (*x)[1], 1, 1});
  return true;
}

bool convert_pad(OpCtx& c) {
  const Dims* x;
  if (!c.need_map(0, &x) || !c.at_most_outputs(1)) return false;
  std::string mode = "constant";
  std::vector<int64_t> pads;
  float value = 0;
  if (!c.get_string("mode", &mode)) return false;
  if (c.opset < 11) {
    if (!c.get_ints("pads", &pads) || !c.get_float("value", &value)) return false;
  } else {
    const Dense* p;
    if (!c.need_const(1, "pads", &p)) return false;
    if (p->is_float) return c.error("pads must be INT64");
    pads = p->i;
    if (c.has_input(2)) {
      const Dense* v;
      if (!c.need_const(2, "constant_value", &v)) return false;
      if (v->count() != 1) return c.error("constant_value must be a scalar");
      value = float(v->at(0));
    }
    if (c.has_input(3)) return c.error("the axes input is not supported");
  }
  if (mode != "constant")
    return c.error("mode " + quoted(mode) + " is not supported (only 'constant')");
  if (value != 0)
    return c.error("constant value " + std::to_string(value) + " is not supported (only 0)");
  if (pads.size() != 8)
    return c.error("pads " + dims_str(pads) + " must have 8 values (N, C, H, W begins, then ends)");
  if (pads[0] || pads[1] || pads[4] || pads[5])
    return c.error("pads " + dims_str(pads) + ": only H and W may be padded");
  for (int64_t p : pads)
    if (p < 0 || p >= 1 << 16) return c.error("pads " + dims_str(pads) + " must be in 0..65535");
  Layer& l = c.emit(LayerKind::kPad);
  l.pad_top = int(pads[2]);
  l.pad_left = int(pads[3]);
  l.pad_bottom = int(pads[6]);
  l.pad_right = int(pads[7]);
  c.set_output(0, {1, (*x)[1], (*x)[2] + pads[2] + pads[6], (*x)[3] + pads[3] + pads[7]});
  return true;
}

bool convert_batch_norm(OpCtx& c) {
  const Dims* x;
  const Dense *scale, *bias, *mean, *var;
  if (!c.need_map(0, &x) || !c.need_const(1, "scale", &scale) || !c.need_const(2, "B", &bias) ||
      !c.need_const(3, "mean", &mean) || !c.need_const(4, "var", &var) || !c.at_most_outputs(1))
    return false;
  float eps = 1e-5f, momentum = 0.9f;
  int64_t training = 0, spatial = 1;
  if (!c.get_float("epsilon", &eps) || !c.get_float("momentum", &momentum) ||
      !c.get_int("training_mode", &training) || !c.get_int("spatial", &spatial))
    return false;
  if (training != 0) return c.error("training_mode 1 is not supported (inference only)");
  if (spatial != 1) return c.error("spatial 0 is not supported");
  if (!(eps >= 0)) return c.error("epsilon must be >= 0");
  const int64_t ch = (*x)[1];
  for (const Dense* p : {scale, bias, mean, var})
    if (!p->is_float || p->count() != ch)
      return c.error("scale, B, mean and var must be FLOAT with " + std::to_string(ch) +
                     " values (one per channel), got " + dims_str(p->dims));
  Layer& l = c.emit(LayerKind::kBatchNorm);
  l.weights.resize(size_t(ch));
  l.bias.resize(size_t(ch));
  for (size_t k = 0; k < size_t(ch); ++k) {
    // In double, as ONNX's reference does, then rounded once.
    const double s = double(scale->f[k]) / std::sqrt(double(var->f[k]) + double(eps));
    l.weights[k] = float(s);
    l.bias[k] = float(double(bias->f[k]) - double(mean->f[k]) * s);
  }
  l.out = int(ch);
  c.set_output(0, *x);
  return true;
}

}  // namespace at::onnx_in
