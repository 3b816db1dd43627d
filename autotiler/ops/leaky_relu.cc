// leaky_relu: x < 0 ? alpha * x : x (ONNX LeakyRelu, alpha default 0.01), element-wise, a
// node's body. Fixed16: ref::leaky_relu with alpha in Q15 (docs/arithmetic.md). No GAP8
// kernel yet.
#include <cmath>

#include "ops/common.h"
#include "ops/op.h"
#include "ops/real_text.h"
#include "ref/int8_ctx.h"
#include "ref/ops.h"

namespace at {
namespace {

class LeakyReluOp final : public OpDef {
 public:
  LeakyReluOp() : OpDef(OpKind::kLeakyRelu) {
    attrs = {attr_float("alpha", &Op::alpha, false)};
    attrs_hint = "alpha";
  }

  std::string word(const Op& op) const override { return "lrelu" + real_text(op.alpha); }
  std::string note(const Op& op) const override { return " alpha " + real_text(op.alpha); }

  void reference(const Op& op, const RefCtx&, std::vector<int16_t>* cur, Shape*) const override {
    *cur = ref::leaky_relu(*cur, ref::alpha_q15(op.alpha));
  }

  void reference_float(const Op& op, const FloatCtx&, std::vector<float>* cur,
                       Shape*) const override {
    for (float& v : *cur) v = v < 0 ? v * op.alpha : v;
  }

  bool reference_int8(const Op& op, const Int8Ctx& c, std::vector<int32_t>* cur, Shape*,
                      std::string*) const override {
    const double r = ref::int8::in_scale(op, c) / ref::int8::out_scale(c);
    *cur = ref::int8::leaky_relu(*cur, quant::multiplier_shift(r),
                                 quant::multiplier_shift(std::fabs(double(op.alpha)) * r),
                                 op.alpha < 0, ref::int8::out_clamp(c));
    return true;
  }
};

}  // namespace

AT_OP_ROW(LeakyRelu, LeakyReluOp)

}  // namespace at
