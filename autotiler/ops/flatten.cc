// flatten: C x H x W -> (C * H * W) x 1 x 1, the 2-D [1, N] tensor of ONNX Flatten (axis 1)
// and Reshape to [1, N]; channel-major, the values stay where they are. A node's body.
#include "ops/common.h"
#include "ops/op.h"
#include "ref/int8_ctx.h"

namespace at {
namespace {

class FlattenOp final : public OpDef {
 public:
  FlattenOp() : OpDef(OpKind::kFlatten) { quant_scale = QuantScale::kInput; }

  bool infer(const Op& op, ShapeCtx& c, Shape* s) const override {
    const int64_t n = s->elems();
    if (n > INT32_MAX)
      return c.d->error(op.loc, "flatten of " + to_string(*s) + ": " + num(n) +
                                    " features, more than 32-bit sizes allow");
    *s = Shape{int(n), 1, 1};
    return true;
  }

  void reference(const Op&, const RefCtx&, std::vector<int16_t>*, Shape* s) const override {
    *s = Shape{int(s->elems()), 1, 1};
  }

  void reference_float(const Op&, const FloatCtx&, std::vector<float>*, Shape* s) const override {
    *s = Shape{int(s->elems()), 1, 1};
  }

  bool nonnegative(const Op&, bool in) const override { return in; }

  bool reference_int8(const Op&, const Int8Ctx&, std::vector<int32_t>*, Shape* s,
                      std::string*) const override {
    *s = Shape{int(s->elems()), 1, 1};
    return true;
  }
};

}  // namespace

AT_OP_ROW(Flatten, FlattenOp)

}  // namespace at
