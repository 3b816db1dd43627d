// relu: max(x, 0), element-wise; a node's body or the epilogue of a conv, a max_pool or an
// add (fused in their kernels); bk_relu_q16, in place in the input tile.
#include <algorithm>

#include "codegen/bk_call.h"
#include "codegen/node_emit.h"
#include "ops/common.h"
#include "ops/op.h"
#include "ref/ops.h"
#include "tiling/build.h"

namespace at {
namespace {

bool infer(const Op&, ShapeCtx&, Shape*) {
  return true;
}

void reference(const Op&, const RefCtx&, std::vector<int16_t>* cur, Shape*) {
  *cur = ref::relu(*cur);
}

void reference_float(const Op&, const FloatCtx&, std::vector<float>* cur, Shape*) {
  for (float& v : *cur) v = std::max(v, 0.0f);
}

void fuse(const Op&, NodeKernel* nk) {
  nk->relu = true;
}

bool check_kernel(const Graph&, const Node&, NodeKernel* nk, std::string* why) {
  if (nk->out.elems() != nk->in.elems())
    return fail(why, "relu output must have the input's shape");
  return true;
}

bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) {
  return complete_eltwise(nk, tab, 1, tab.relu_fixed, tab.relu_per_elem, t);
}

std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) {
  return {&tab->relu_fixed, &tab->relu_per_elem};
}

void emit(CWriter& w, const NodeEmit& e) {
  emit_eltwise(w, e, 1, "bk_relu_q16",
               {{"in", "x", 0, true},
                {"in2", "NULL", 0, true},
                {"out", "x", 0, true},
                {"n", "(uint32_t)en", e.t.h_tile},
                {"relu", "0", 0}});
}

}  // namespace

extern const OpDef kReluOp;
const OpDef kReluOp = [] {
  OpDef d;
  d.kind = OpKind::kRelu;
  d.stages = kInBody | kInEpilogue;
  d.infer = infer;
  d.ref = reference;
  d.ref_float = reference_float;
  d.fuse = fuse;
  d.check_kernel = check_kernel;
  d.candidates = eltwise_tilings;
  d.complete = complete;
  d.label = eltwise_label;
  d.cost_row = cost_row;
  d.in_place = true;
  d.emit = emit;
  return d;
}();

}  // namespace at
