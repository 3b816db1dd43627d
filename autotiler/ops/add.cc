// add: sat16(a + b) of two tensors of one shape and one frac, element-wise, with relu as its
// epilogue; bk_add_q16, in place in the first input's tile.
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

class AddOp final : public EltwiseOpDef {
 public:
  AddOp() : EltwiseOpDef(OpKind::kAdd, 2, &CostTable::add_fixed, &CostTable::add_per_elem) {
    fixed16_inputs_share = true;
    epilogues = {OpKind::kRelu};
  }

  static std::string q(const std::string& s) { return "'" + s + "'"; }

  bool infer(const Op&, ShapeCtx& c, Shape*) const override {
    const Tensor& a = *c.ins[0];
    const Tensor& b = *c.ins[1];
    const Loc& at = c.ns.input_locs[1];
    if (b.shape != a.shape)
      return c.d->error(at, "shape mismatch: add of " + q(a.name) + " (" + to_string(a.shape) +
                                ") and " + q(b.name) + " (" + to_string(b.shape) + ")");
    if (b.frac != a.frac)
      return c.d->error(at, "frac mismatch: add of " + q(a.name) + " (frac " + num(a.frac) +
                                ") and " + q(b.name) + " (frac " + num(b.frac) + ")");
    return true;
  }

  void reference(const Op&, const RefCtx& c, std::vector<int16_t>* cur, Shape*) const override {
    *cur = ref::add(*cur, *c.input(1));
  }

  void reference_float(const Op&, const FloatCtx& c, std::vector<float>* cur,
                       Shape*) const override {
    const std::vector<float> b = c.input(1);
    for (size_t j = 0; j < cur->size(); ++j) (*cur)[j] += b[j];
  }

  bool check_kernel(const Graph& g, const Node& nd, NodeKernel* nk,
                    std::string* why) const override {
    if (nd.inputs.size() != 2) return fail(why, "add needs two inputs");
    const Tensor* in2 = g.tensor(nd.inputs[1]);
    if (!in2 || in2->shape != nk->in || nk->out != nk->in)
      return fail(why, "add operands and output must have the same shape");
    return true;
  }

  void emit(CWriter& w, const NodeEmit& e) const override {
    emit_eltwise(w, e, 2, "bk_add_q16",
                 {{"in", "x", 0, true},
                  {"in2", l1(e.t, "in2", "t & 1"), 0, true},
                  {"out", "x", 0, true},
                  {"n", "(uint32_t)en", e.t.h_tile},
                  {"relu", e.nk.relu ? "1" : "0", e.nk.relu}});
  }

  bool nonnegative(const Op&, bool in) const override { return in; }

  bool reference_int8(const Op& op, const Int8Ctx& c, std::vector<int32_t>* cur, Shape* s,
                      std::string*) const override {
    const double so = ref::int8::out_scale(c);
    const quant::Multiplier2 m = quant::multiplier_shift2(ref::int8::in_scale(op, c, 0) / so,
                                                          ref::int8::in_scale(op, c, 1) / so);
    *cur = ref::int8::add(*cur, *c.input(1), *s, m, ref::int8::out_clamp(c));
    return true;
  }
};

}  // namespace

AT_OP_ROW(Add, AddOp)

}  // namespace at
