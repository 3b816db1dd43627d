// avg_pool: average pooling (ONNX AveragePool), window kh x kw, strides, padding per side,
// ceil_mode, count_include_pad; a node's body. The divisor of a window is the number of its
// taps inside the input, or with count_include_pad inside the padded input (a ceil_mode
// window reaching beyond the padding counts only what it covers). Fixed16: the rounded mean
// of ref::avg_pool. No GAP8 kernel yet.
#include <cmath>

#include "ops/common.h"
#include "ops/op.h"
#include "ops/window.h"
#include "ref/int8_ctx.h"
#include "ref/ops.h"

namespace at {
namespace {

constexpr int64_t kMaxTaps = 65536;  // the exact int32 sum of int16 values

class AvgPoolOp final : public OpDef {
 public:
  AvgPoolOp() : OpDef(OpKind::kAvgPool) {
    attrs = {attr_pair("k", &Op::kh, &Op::kw, true, 1),
             attr_pair("stride", &Op::sh, &Op::sw, false, 1, true, true), attr_pads(),
             attr_bool("ceil_mode", &Op::ceil_mode),
             attr_bool("count_include_pad", &Op::count_include_pad)};
    attrs_hint = "k, ...";
  }

  std::string check_attrs(const Op& op, const char** key) const override {
    if (int64_t(op.kh) * op.kw > kMaxTaps) {
      *key = "k";
      return "avg_pool window " + kernel_text(op) + " has more than " + num(kMaxTaps) + " taps";
    }
    return check_window_pads(op, key);
  }

  bool infer(const Op& op, ShapeCtx& c, Shape* s) const override {
    int oh = 0, ow = 0;
    if (!window_out(op, c, *s, "pool window", &oh, &ow)) return false;
    *s = Shape{s->c, oh, ow};
    return true;
  }

  int64_t macs(const Op& op, const Shape&, const Shape& out) const override {
    return out.elems() * op.kh * op.kw;
  }

  std::string word(const Op& op) const override {
    std::string s = "avg" + kernel_text(op);
    if (op.sh != op.kh || op.sw != op.kw) s += "/" + stride_text(op);
    if (padded(op)) s += "p" + pad_text(op);
    if (op.ceil_mode) s += "c";
    return s;
  }

  std::string note(const Op& op) const override {
    return window_note(op) + (op.ceil_mode ? " ceil" : "") +
           (op.count_include_pad ? " count_include_pad" : "");
  }

  void reference(const Op& op, const RefCtx&, std::vector<int16_t>* cur, Shape* s) const override {
    *cur = ref::avg_pool(*cur, *s, ref::window_of(op), op.count_include_pad != 0, s);
  }

  void reference_float(const Op& op, const FloatCtx&, std::vector<float>* cur,
                       Shape* sp) const override {
    const Shape is = *sp;
    const std::vector<float>& in = *cur;
    const Shape os{is.c, op.out_h(is.h), op.out_w(is.w)};
    std::vector<float> out(size_t(os.elems()));
    for (int c = 0; c < os.c; ++c)
      for (int oy = 0; oy < os.h; ++oy)
        for (int ox = 0; ox < os.w; ++ox) {
          const int y0 = oy * op.sh - op.pad_top, x0 = ox * op.sw - op.pad_left;
          double sum = 0;
          int64_t n = 0;
          for (int iy = y0; iy < y0 + op.kh; ++iy)
            for (int ix = x0; ix < x0 + op.kw; ++ix) {
              const bool inside = iy >= 0 && iy < is.h && ix >= 0 && ix < is.w;
              const bool in_padded = iy >= -op.pad_top && iy < is.h + op.pad_bottom &&
                                     ix >= -op.pad_left && ix < is.w + op.pad_right;
              if (inside) sum += in[size_t((int64_t(c) * is.h + iy) * is.w + ix)];
              if (inside || (op.count_include_pad && in_padded)) ++n;
            }
          out[size_t((int64_t(c) * os.h + oy) * os.w + ox)] = n ? float(sum / double(n)) : 0.f;
        }
    *sp = os;
    *cur = std::move(out);
  }

  bool nonnegative(const Op&, bool in) const override { return in; }

  bool reference_int8(const Op& op, const Int8Ctx& c, std::vector<int32_t>* cur, Shape* s,
                      std::string*) const override {
    *cur = ref::int8::avg_pool(*cur, *s, ref::window_of(op), op.count_include_pad != 0,
                               ref::int8::in_scale(op, c) / ref::int8::out_scale(c),
                               ref::int8::out_clamp(c), s);
    return true;
  }
};

}  // namespace

AT_OP_ROW(AvgPool, AvgPoolOp)

}  // namespace at
