// clip: min(max(x, min), max) (ONNX Clip; min > max gives max everywhere), element-wise, a
// node's body; ReLU6 is clip {min: 0, max: 6}. A missing bound is unbounded. Fixed16: the
// bounds rounded to the input's Q format (ref::clip_bound). No GAP8 kernel yet.
#include <algorithm>

#include "ops/common.h"
#include "ops/op.h"
#include "ops/real_text.h"
#include "ref/int8_ctx.h"
#include "ref/ops.h"

namespace at {
namespace {

class ClipOp final : public OpDef {
 public:
  ClipOp() : OpDef(OpKind::kClip) {
    quant_scale = QuantScale::kInput;
    quant_clamps = true;
    attrs = {attr_float("min", &Op::lo, false), attr_float("max", &Op::hi, false)};
    attrs_hint = "min, max";
  }

  std::string word(const Op& op) const override {
    return "clip" + real_text(op.lo) + ".." + real_text(op.hi);
  }
  std::string note(const Op& op) const override {
    return " " + real_text(op.lo) + ".." + real_text(op.hi);
  }

  void reference(const Op& op, const RefCtx& c, std::vector<int16_t>* cur, Shape*) const override {
    const int frac = c.tensor(0)->frac;
    *cur = ref::clip(*cur, ref::clip_bound(op.lo, frac), ref::clip_bound(op.hi, frac));
  }

  void reference_float(const Op& op, const FloatCtx&, std::vector<float>* cur,
                       Shape*) const override {
    for (float& v : *cur) v = std::min(std::max(v, op.lo), op.hi);
  }

  bool nonnegative(const Op& op, bool in) const override { return in || op.lo >= 0; }

  bool reference_int8(const Op& op, const Int8Ctx& c, std::vector<int32_t>* cur, Shape*,
                      std::string*) const override {
    const double so = ref::int8::out_scale(c);
    *cur = ref::int8::requantize(*cur, quant::multiplier_shift(ref::int8::in_scale(op, c) / so),
                                 ref::int8::with_clip(ref::int8::out_clamp(c), op.lo, op.hi, so));
    return true;
  }
};

}  // namespace

AT_OP_ROW(Clip, ClipOp)

}  // namespace at
