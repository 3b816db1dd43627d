// softmax: over the channels of each pixel, e^(x - max) / sum e^(x - max) (ONNX Softmax on
// the channel axis: a 2-D [1, N] tensor is N x 1 x 1, so its N features are the channels);
// a node's body; its output may take any frac. Fixed16: ref::softmax. No GAP8 kernel yet.
#include <algorithm>
#include <cmath>

#include "ops/common.h"
#include "ops/op.h"
#include "quant/tables.h"
#include "ref/int8_ctx.h"
#include "ref/ops.h"

namespace at {
namespace {

class SoftmaxOp final : public OpDef {
 public:
  SoftmaxOp() : OpDef(OpKind::kSoftmax) {
    free_frac = true;
    quant_scale = QuantScale::kUnit;
  }

  void reference(const Op&, const RefCtx& c, std::vector<int16_t>* cur, Shape* s) const override {
    *cur = ref::softmax(*cur, *s, c.tensor(0)->frac, c.out->frac);
  }

  void reference_float(const Op&, const FloatCtx&, std::vector<float>* cur,
                       Shape* s) const override {
    const int64_t hw = int64_t(s->h) * s->w;
    std::vector<float>& v = *cur;
    for (int64_t p = 0; p < hw; ++p) {
      float m = -INFINITY;
      for (int c = 0; c < s->c; ++c) m = std::max(m, v[size_t(c * hw + p)]);
      double sum = 0;
      for (int c = 0; c < s->c; ++c) {
        v[size_t(c * hw + p)] = std::exp(v[size_t(c * hw + p)] - m);
        sum += v[size_t(c * hw + p)];
      }
      for (int c = 0; c < s->c; ++c) v[size_t(c * hw + p)] = float(v[size_t(c * hw + p)] / sum);
    }
  }

  bool nonnegative(const Op&, bool) const override { return true; }

  bool reference_int8(const Op& op, const Int8Ctx& c, std::vector<int32_t>* cur, Shape* s,
                      std::string* why) const override {
    if (!ref::int8::is_unsigned(*c.out) || c.out->scale != 1.0f / 256) {
      *why = "an int8 softmax's output is uint8 with scale 1/256";
      return false;
    }
    *cur = ref::int8::softmax(*cur, *s, quant::softmax_exp_table(ref::int8::in_scale(op, c)));
    return true;
  }
};

}  // namespace

AT_OP_ROW(Softmax, SoftmaxOp)

}  // namespace at
