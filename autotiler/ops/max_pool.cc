// max_pool: max pooling, window kh x kw, strides, padding per side (padding taps are left
// out: ONNX pads with -inf), ceil_mode; a node's body or a conv's epilogue (fused in
// bk_conv_q16), with relu as its own epilogue; bk_maxpool_q16 (square, unpadded windows).
#include <algorithm>
#include <cmath>

#include "bk/bk.h"
#include "codegen/bk_call.h"
#include "codegen/node_emit.h"
#include "ops/common.h"
#include "ops/op.h"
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
    const int64_t per_core = s.scheme == Scheme::kFeature
                                 ? int64_t(ceil_div(s.kout_n, s.cores)) * s.out_rows * nk.out.w
                                 : int64_t(s.kout_n) * ceil_div(s.out_rows, s.cores) * nk.out.w;
    *f = ComputeFeatures{};
    f->v[0] = 1;
    f->v[1] = double(per_core);
    return tab.pool_fixed + tab.pool_per_out * double(per_core);
  }

  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    const int c = nk.out.c;
    if (t->h_tile < 1 || t->h_tile > nk.out.h || t->kout_tile < 1 || t->kout_tile > c) return false;
    t->kin_tile = t->kout_tile;
    t->n_kin = 1;
    t->n_h = ceil_div(nk.out.h, t->h_tile);
    t->n_kout = ceil_div(c, t->kout_tile);
    if (t->scheme == Scheme::kFeature && t->n_h != 1) return false;
    t->in_resident = t->steps() == 1;
    t->wmode = WeightsMode::kNone;
    int in_rows, conv_rows;
    max_rows(nk, t->h_tile, t->n_h, &in_rows, &conv_rows);
    add_buffer(t, "in", "input tile [c][rows][w]", int64_t(t->kout_tile) * in_rows * nk.in.w * 2,
               t->in_resident ? 1 : 2);
    add_buffer(t, "out", "output tile [c][rows][w]",
               int64_t(t->kout_tile) * t->h_tile * nk.out.w * 2, t->steps() > 1 ? 2 : 1);
    cost_steps(nk, tab, true, compute, t);
    return true;
  }

  std::string label(const Tiling& t) const override {
    return tiles("h", t.h_tile, t.n_h) + tiles("c", t.kout_tile, t.n_kout);
  }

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
    const NodeKernel& nk = e.nk;
    const Tiling& t = e.t;
    const std::string& P = e.P;
    const std::string& p = e.p;
    emit_pool_head(w, e);
    emit_fetch_rows(w, e,
                    "Starts the DMA of step s's input tile (channel tile a, rows of row tile t).",
                    {strf("const int c0 = (s / %s_NH) * %s_C_T;", P.c_str(), P.c_str()),
                     strf("const int cn = net_min(%s_C_T, %s_C - c0);", P.c_str(), P.c_str()),
                     strf("const net_rows_t* r = &%s_rows[s %% %s_NH];", p.c_str(), P.c_str())});
    emit_node_fn_head(w, e);
    emit_out_and_l1(w, e);
    emit_step_state(w, e, {"in_dma"}, "bk_maxpool_args_t");
    if (t.in_resident)
      e.api.fetch_now(w, p + "_fetch_in", "in, l1_in, 0", "in_dma");
    else
      e.api.fetch_call(w, p + "_fetch_in", "in, l1_in[0], 0", "in_dma");
    w.open_scope(strf("for (int a = 0; a < %s_NC; a++)", P.c_str()));
    w.comment("Channel tiles: channels [c0, c0 + cn)");
    w.line(strf("const int c0 = a * %s_C_T;", P.c_str()));
    w.line(strf("const int cn = net_min(%s_C_T, %s_C - c0);", P.c_str(), P.c_str()));
    w.open_scope(strf("for (int t = 0; t < %s_NH; t++)", P.c_str()));
    w.comment("Row tiles");
    w.line(strf("const net_rows_t* r = &%s_rows[t];", p.c_str()));
    w.line(strf("const int s = a * %s_NH + t; /* step */", P.c_str()));
    w.line(strf("int16_t* const y = %s;", l1(t, "out", "s & 1").c_str()));
    if (!t.in_resident) {
      w.line(net_wait(e, "in_dma"));
      e.api.fetch_call(w, p + "_fetch_in", "in, l1_in[(s + 1) & 1], s + 1", "in_dma",
                       strf("if (s + 1 < %s_STEPS) ", P.c_str()));
    }
    w.line(net_wait(e, "out_dma[s & 1]", "if (out_busy[s & 1]) "));
    emit_bk_call(w, "bk_maxpool_q16", args(nk, t, P));
    emit_out_tile(w, e, "s", "c0", "cn");
    w.close_scope();
    w.close_scope();
    emit_drain_and_free(w, e, true);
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
