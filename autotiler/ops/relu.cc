// relu: max(x, 0), element-wise; a node's body or the epilogue of a conv, a max_pool or an
// add (fused in their kernels); bk_relu_q16, in place in the input tile.
#include <algorithm>

#include "codegen/bk_call.h"
#include "codegen/node_emit.h"
#include "ops/common.h"
#include "ops/eltwise.h"
#include "ops/op.h"
#include "ref/ops.h"
#include "tiling/build.h"

namespace at {
namespace {

class ReluOp final : public EltwiseOpDef {
 public:
  ReluOp() : EltwiseOpDef(OpKind::kRelu, 1, &CostTable::relu_fixed, &CostTable::relu_per_elem) {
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
};

}  // namespace

AT_OP_ROW(Relu, ReluOp)

}  // namespace at
