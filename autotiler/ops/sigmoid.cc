// sigmoid: 1 / (1 + e^-x), element-wise, a node's body; its output may take any frac (the
// values are in [0, 1]). Fixed16: ref::sigmoid (docs/arithmetic.md). No GAP8 kernel yet.
#include <cmath>

#include "ops/common.h"
#include "ops/op.h"
#include "ref/ops.h"

namespace at {
namespace {

class SigmoidOp final : public OpDef {
 public:
  SigmoidOp() : OpDef(OpKind::kSigmoid) { free_frac = true; }

  void reference(const Op&, const RefCtx& c, std::vector<int16_t>* cur, Shape*) const override {
    *cur = ref::sigmoid(*cur, c.tensor(0)->frac, c.out->frac);
  }

  void reference_float(const Op&, const FloatCtx&, std::vector<float>* cur, Shape*) const override {
    for (float& v : *cur) v = 1.0f / (1.0f + std::exp(-v));
  }
};

}  // namespace

AT_OP_ROW(Sigmoid, SigmoidOp)

}  // namespace at
