// relu: max(x, 0), element-wise; a node's body or the epilogue of a conv, a max_pool or an
// add (fused in their kernels); bk_relu_q16, in place in the input tile.
#include <algorithm>

#include "codegen/bk_call.h"
#include "codegen/node_emit.h"
#include "ops/common.h"
#include "ops/eltwise.h"
#include "ops/op.h"
#include "ref/int8_ctx.h"
#include "ref/ops.h"
#include "tiling/build.h"

namespace at {
namespace {

class ReluOp final : public EltwiseOpDef {
 public:
  ReluOp() : EltwiseOpDef(OpKind::kRelu, 1, &CostTable::relu_fixed, &CostTable::relu_per_elem) {
    quant_scale = QuantScale::kInput;
    quant_clamps = true;
    stages = kInBody | kInEpilogue;
  }

  void reference(const Op&, const RefCtx&, std::vector<int16_t>* cur, Shape*) const override {
    *cur = ref::relu(*cur);
  }

  void reference_float(const Op&, const FloatCtx&, std::vector<float>* cur, Shape*) const override {
    for (float& v : *cur) v = std::max(v, 0.0f);
  }

  void fuse(const Op&, NodeKernel* nk) const override { nk->relu = true; }

  bool check_kernel(const Graph&, const Node&, NodeKernel* nk, std::string* why) const override {
    if (nk->out.elems() != nk->in.elems())
      return fail(why, "relu output must have the input's shape");
    return true;
  }

  void emit(CWriter& w, const NodeEmit& e) const override {
    emit_eltwise(w, e, 1, "bk_relu_q16",
                 {{"in", "x", 0, true},
                  {"in2", "NULL", 0, true},
                  {"out", "x", 0, true},
                  {"n", "(uint32_t)en", e.t.h_tile},
                  {"relu", "0", 0}});
  }

  bool nonnegative(const Op&, bool) const override { return true; }

  // As an epilogue a clamp at the node's scale; as a body a requantisation (r = 1 when the
  // quantiser keeps the input's scale) with the ReLU clamp.
  bool reference_int8(const Op& op, const Int8Ctx& c, std::vector<int32_t>* cur, Shape*,
                      std::string*) const override {
    const double r = ref::int8::in_scale(op, c) / ref::int8::out_scale(c);
    *cur = ref::int8::requantize(*cur, quant::multiplier_shift(r),
                                 ref::int8::with_relu(ref::int8::out_clamp(c)));
    return true;
  }
};

}  // namespace

AT_OP_ROW(Relu, ReluOp)

}  // namespace at
