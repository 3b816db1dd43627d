// sigmoid: 1 / (1 + e^-x), element-wise, a node's body; its output may take any frac (the
// values are in [0, 1]). Fixed16: ref::sigmoid (docs/arithmetic.md). No GAP8 kernel yet.
#include <cmath>

#include "ops/common.h"
#include "ops/op.h"
#include "quant/tables.h"
#include "ref/int8_ctx.h"
#include "ref/ops.h"

namespace at {
namespace {

class SigmoidOp final : public OpDef {
 public:
  SigmoidOp() : OpDef(OpKind::kSigmoid) {
    free_frac = true;
    quant_scale = QuantScale::kUnit;
    quant_input_cap = 8;
  }

  void reference(const Op&, const RefCtx& c, std::vector<int16_t>* cur, Shape*) const override {
    *cur = ref::sigmoid(*cur, c.tensor(0)->frac, c.out->frac);
  }

  void reference_float(const Op&, const FloatCtx&, std::vector<float>* cur, Shape*) const override {
    for (float& v : *cur) v = 1.0f / (1.0f + std::exp(-v));
  }

  bool nonnegative(const Op&, bool) const override { return true; }

  bool reference_int8(const Op& op, const Int8Ctx& c, std::vector<int32_t>* cur, Shape*,
                      std::string* why) const override {
    if (!ref::int8::is_unsigned(*c.out) || c.out->scale != 1.0f / 256) {
      *why = "an int8 sigmoid's output is uint8 with scale 1/256";
      return false;
    }
    const bool u = ref::int8::is_unsigned(*c.tensor(0));
    *cur = ref::int8::sigmoid(*cur, quant::sigmoid_table(ref::int8::in_scale(op, c), u), u);
    return true;
  }
};

}  // namespace

AT_OP_ROW(Sigmoid, SigmoidOp)

}  // namespace at
