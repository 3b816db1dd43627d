// max_pool: max pooling, window kh x kw, strides, padding per side (padding taps are left
// out: ONNX pads with -inf), ceil_mode; a node's body or a conv's epilogue (fused in
// bk_conv_q16), with relu as its own epilogue; bk_maxpool_q16 (square, unpadded windows) in
// the rows x channel tiling the int8 pools share (ops/pool_rows.h).
#include <algorithm>
#include <cmath>

#include "bk/bk.h"
#include "codegen/bk_call.h"
#include "codegen/node_emit.h"
#include "ops/common.h"
#include "ops/op.h"
#include "ops/pool_rows.h"
#include "ops/window.h"
#include "ref/int8_ctx.h"
#include "ref/ops.h"
#include "tiling/build.h"

namespace at {
namespace {

class MaxPoolOp final : public OpDef {
 public:
  MaxPoolOp() : OpDef(OpKind::kMaxPool) {
    quant_scale = QuantScale::kInput;
    attrs = {attr_pair("k", &Op::kh, &Op::kw, true, 1),
             attr_pair("stride", &Op::sh, &Op::sw, false, 1, true, true), attr_pads(),
             attr_bool("ceil_mode", &Op::ceil_mode)};
    attrs_hint = "k, ...";
    stages = kInBody | kInEpilogue;
    epilogues = {OpKind::kRelu};
    codegen = true;
  }

  std::string check_attrs(const Op& op, const char** key) const override {
    return check_window_pads(op, key);
  }

  bool infer(const Op& op, ShapeCtx& c, Shape* s) const override {
    int oh = 0, ow = 0;
    if (!window_out(op, c, *s, "pool window", &oh, &ow)) return false;
    *s = Shape{s->c, oh, ow};
    return true;
  }

  std::string word(const Op& op) const override {
    std::string s = "pool" + kernel_text(op);
    if (op.sh != op.kh || op.sw != op.kw) s += "/" + stride_text(op);
    if (padded(op)) s += "p" + pad_text(op);
    if (op.ceil_mode) s += "c";
    return s;
  }

  std::string note(const Op& op) const override {
    if (op.square() && !padded(op) && !op.ceil_mode) return strf(" %dx%d/%d", op.kh, op.kh, op.sh);
    return window_note(op) + (op.ceil_mode ? " ceil" : "");
  }

  void reference(const Op& op, const RefCtx&, std::vector<int16_t>* cur, Shape* s) const override {
    *cur = ref::max_pool(*cur, *s, ref::window_of(op), s);
  }

  void reference_float(const Op& op, const FloatCtx&, std::vector<float>* cur,
                       Shape* sp) const override {
    const Shape is = *sp;
    *cur = ref::window_max<float>(*cur, is, ref::window_of(op), -INFINITY);
    *sp = Shape{is.c, op.out_h(is.h), op.out_w(is.w)};
  }

  void fuse(const Op& op, NodeKernel* nk) const override {
    nk->pool_k = op.kh;
    nk->pool_stride = op.sh;
  }

  bool check_kernel(const Graph&, const Node& nd, NodeKernel* nk, std::string* why) const override {
    for (const Op& op : nd.ops)
      if (op.kind == OpKind::kMaxPool && !plain_pool(op)) return fail(why, unsupported_pool(op));
    if (nk->pool_k <= 0 || nk->pool_stride <= 0) return fail(why, "bad max_pool");
    return true;
  }

  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    return row_channel_tilings(nk, false);
  }

  static double compute(const NodeKernel& nk, const CostTable& tab, const StepWork& s,
                        ComputeFeatures* f) {
    const int64_t per_core = pool_outputs_per_core(nk, s);
    *f = ComputeFeatures{};
    f->v[0] = 1;
    f->v[1] = double(per_core);
    return tab.pool_fixed + tab.pool_per_out * double(per_core);
  }

  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    return complete_pool_rows(nk, tab, compute, t);
  }

  std::string label(const Tiling& t) const override { return pool_rows_label(t); }

  std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) const override {
    return {&tab->pool_fixed, &tab->pool_per_out};
  }

  // bk_maxpool_q16's arguments in a step (c0, cn, r in scope).
  static std::vector<BkArg> args(const NodeKernel& nk, const Tiling& t, const std::string& P) {
    const bool feature = t.scheme == Scheme::kFeature;
    return {
        {"in", l1(t, "in", "s & 1"), 0, true},
        {"out", "y", 0, true},
        {"c", "(uint16_t)cn", t.kout_tile},
        {"in_h", "r->in_rows", 0},
        {"in_w", P + "_W", nk.in.w},
        {"out_h", "r->out_rows", t.h_tile},
        {"out_w", P + "_WO", nk.out.w},
        {"k", std::to_string(nk.pool_k), nk.pool_k},
        {"stride", std::to_string(nk.pool_stride), nk.pool_stride},
        {"relu", nk.relu ? "1" : "0", nk.relu},
        {"scheme", feature ? "BK_SCHEME_FEATURE" : "BK_SCHEME_SPATIAL",
         feature ? BK_SCHEME_FEATURE : BK_SCHEME_SPATIAL},
    };
  }

  void emit(CWriter& w, const NodeEmit& e) const override {
    emit_pool_head(w, e);
    PoolStep step;
    step.args_type = "bk_maxpool_args_t";
    step.kernel = "bk_maxpool_q16";
    step.args = args(e.nk, e.t, e.P);
    emit_pool_rows(w, e, step);
  }

  bool nonnegative(const Op&, bool in) const override { return in; }

  // On the 8-bit values at one scale (the quantiser keeps the input's).
  bool reference_int8(const Op& op, const Int8Ctx& c, std::vector<int32_t>* cur, Shape* s,
                      std::string* why) const override {
    if (op.stage != Stage::kEpilogue && ref::int8::in_scale(op, c) != ref::int8::out_scale(c)) {
      *why = "an int8 max_pool keeps its input's scale";
      return false;
    }
    *cur = ref::int8::max_pool(*cur, *s, ref::window_of(op), ref::int8::out_clamp(c), s);
    return true;
  }
};

}  // namespace

AT_OP_ROW(MaxPool, MaxPoolOp)

}  // namespace at
