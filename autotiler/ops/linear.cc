// linear: a fully connected layer over the flattened (channel-major) input, with its own
// bias; bk_linear_q16. Both arithmetic modes are the same: one 32-bit accumulation.
#include <Eigen/Dense>
#include <algorithm>

#include "bk/bk.h"
#include "codegen/bk_call.h"
#include "codegen/node_emit.h"
#include "ops/common.h"
#include "ops/op.h"
#include "ref/int8_ctx.h"
#include "ref/ops.h"
#include "tiling/build.h"

namespace at {
namespace {

class LinearOp final : public OpDef {
 public:
  LinearOp() : OpDef(OpKind::kLinear) {
    attrs = {attr_int("out", &Op::out, true, 1)};
    attrs_hint = "out";
    has_weights = true;
    own_bias = true;
    streams_weights = true;
    codegen = true;
  }

  bool infer(const Op&, ShapeCtx& c, Shape* s) const override {
    const int cout = c.ns.cout;
    const int64_t wcount = sat_mul(cout, sat_elems(*s));
    if (!check_bytes(c.d, c.n.weights->src.loc, "the weights", wcount,
                     num(cout) + "x" + num(sat_elems(*s))))
      return false;
    c.n.weights->count = wcount;
    *s = Shape{cout, 1, 1};
    return true;
  }

  int64_t macs(const Op&, const Shape& in, const Shape& out) const override {
    return in.elems() * out.c;
  }

  void reference(const Op&, const RefCtx& c, std::vector<int16_t>* cur, Shape* s) const override {
    *cur = ref::linear(*cur, c.weights.data(), c.bias.empty() ? nullptr : c.bias.data(), c.cout,
                       c.n.shift);
    *s = Shape{c.cout, 1, 1};
  }

  void reference_float(const Op&, const FloatCtx& c, std::vector<float>* cur,
                       Shape* s) const override {
    using Mat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const int cout = c.cout;
    const Mat wm = Eigen::Map<const Mat>(c.weights.data(), cout, int64_t(c.weights.size()) / cout);
    const Eigen::Map<const Eigen::VectorXf> v(cur->data(), int64_t(cur->size()));
    Eigen::VectorXf o = wm * v;
    if (!c.bias.empty()) o += Eigen::Map<const Eigen::VectorXf>(c.bias.data(), cout);
    cur->assign(o.data(), o.data() + o.size());
    *s = Shape{cout, 1, 1};
  }

  void fuse(const Op&, NodeKernel* nk) const override {
    nk->has_bias = true;  // when the node has one
  }

  bool check_kernel(const Graph&, const Node& nd, NodeKernel* nk, std::string* why) const override {
    if (!nd.weights) return fail(why, "linear without weights");
    nk->macs = nk->out.elems() * nk->in.elems();
    return true;
  }

  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    std::vector<Tiling> v;
    for (Scheme s : {Scheme::kSpatial, Scheme::kFeature})
      for (int ko : tile_sizes(int(nk.out.elems())))
        for (int ki : tile_sizes(int(nk.nin()))) {
          Tiling t;
          t.scheme = s;
          t.kout_tile = ko;
          t.kin_tile = ki;
          v.push_back(t);
        }
    return v;
  }

  // bk_linear_q16's arguments in a step (a, j, cn, on, y in scope).
  static std::vector<BkArg> args(const NodeKernel& nk, const Tiling& t, const std::string& P) {
    const bool feature = t.scheme == Scheme::kFeature;
    return {
        {"in", l1(t, "in", "s & 1"), 0, true},
        {"w", l1(t, "w", "s & 1"), 0, true},
        {"bias", nk.has_bias ? "l1_bias + o0" : "NULL", 0, true},
        {"out", "y", 0, true},
        {"acc", t.buffer("acc") ? "l1_acc" : "NULL", 0, true},
        {"scratch", t.buffer("scratch") ? "l1_scratch" : "NULL", 0, true},
        {"nin", "(uint32_t)cn", t.kin_tile},
        {"w_stride", "(uint32_t)cn", t.kin_tile},
        {"nout", "(uint16_t)on", t.kout_tile},
        {"shift", std::to_string(nk.shift), nk.shift},
        {"scheme", feature ? "BK_LINEAR_OVER_OUTPUTS" : "BK_LINEAR_OVER_INPUTS",
         feature ? BK_LINEAR_OVER_OUTPUTS : BK_LINEAR_OVER_INPUTS},
        {"first", "(uint8_t)(j == 0)", 1},
        {"last", "(uint8_t)(j == " + P + "_NKIN - 1)", t.n_kin == 1},
        {"relu", nk.relu ? "1" : "0", nk.relu},
        {"nb_cores", "NET_CORES", t.cores},
    };
  }

  static uint32_t buffer_size(const std::vector<BkArg>& a) {
    using S = bk_linear_args_t;
    static const std::vector<BkField<S>> fields = {
        AT_BK_FIELD(S, nin),   AT_BK_FIELD(S, w_stride), AT_BK_FIELD(S, nout),
        AT_BK_FIELD(S, shift), AT_BK_FIELD(S, scheme),   AT_BK_FIELD(S, first),
        AT_BK_FIELD(S, last),  AT_BK_FIELD(S, relu),     AT_BK_FIELD(S, nb_cores),
    };
    return bk_buffer_size(a, fields, bk_linear_buffer_size);
  }

  static double linear_compute(const NodeKernel&, const CostTable& tab, const StepWork& st,
                               ComputeFeatures* f) {
    const Scheme s = st.scheme;
    const int cores = st.cores, kout_n = st.kout_n, kin_n = st.kin_n;
    *f = ComputeFeatures{};
    f->v[0] = 1;
    if (s == Scheme::kFeature) {
      const double o = ceil_div(kout_n, cores);
      f->v[1] = o * kin_n;
      f->v[2] = o;
    } else {
      f->v[1] = double(kout_n) * ceil_div(kin_n, cores);
      f->v[2] = double(kout_n) * cores;
    }
    const double coef[3] = {tab.linear_fixed, tab.linear_per_mac, tab.linear_per_out};
    return dot(coef, 3, *f);
  }

  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    const int nin = int(nk.nin()), nout = int(nk.out.elems());
    if (t->kin_tile < 1 || t->kin_tile > nin || t->kout_tile < 1 || t->kout_tile > nout)
      return false;
    t->h_tile = t->n_h = 1;
    t->n_kin = ceil_div(nin, t->kin_tile);
    t->n_kout = ceil_div(nout, t->kout_tile);
    t->in_resident = t->n_kin == 1;
    t->wmode = t->steps() == 1 ? WeightsMode::kResident : WeightsMode::kPerStep;
    add_buffer(t, "in", "input slice [in]", int64_t(t->kin_tile) * 2, t->in_resident ? 1 : 2);
    add_buffer(t, "w", "weights [out][in]", int64_t(t->kout_tile) * t->kin_tile * 2,
               t->steps() > 1 ? 2 : 1);
    if (nk.has_bias) add_buffer(t, "bias", "bias [out]", int64_t(nout) * 2, 1);
    add_buffer(t, "out", "outputs [out]", int64_t(t->kout_tile) * 2, t->n_kout > 1 ? 2 : 1);
    if (t->n_kin > 1)
      add_buffer(t, "acc", "int32 partial sums [out]", int64_t(t->kout_tile) * 4, 1);
    t->scratch = buffer_size(args(nk, *t, ""));
    add_buffer(t, "scratch", "kernel scratch (bk_linear_buffer_size)", t->scratch, 1);
    // The step loops see a 1x1 map of nin channels.
    NodeKernel v = nk;
    v.in = Shape{nin, 1, 1};
    v.out = v.conv_out = Shape{nout, 1, 1};
    cost_steps(v, tab, false, linear_compute, t);
    return true;
  }

  std::string label(const Tiling& t) const override {
    return tiles("in", t.kin_tile, t.n_kin) + tiles("out", t.kout_tile, t.n_kout);
  }

  std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) const override {
    return {&tab->linear_fixed, &tab->linear_per_mac, &tab->linear_per_out};
  }

  int64_t weight_rows(const Shape& out) const override { return out.elems(); }

  void emit(CWriter& w, const NodeEmit& e) const override {
    const NodeKernel& nk = e.nk;
    const Tiling& t = e.t;
    const std::string& P = e.P;
    const std::string& p = e.p;
    w.comment(
        e.title +
        strf("\nTiling: %s (%s), %lld bytes of L1.", e.label.c_str(),
             t.scheme == Scheme::kFeature ? "outputs over the cores" : "inputs over the cores",
             static_cast<long long>(t.l1_bytes)) +
        "\nSteps: output tile a, input tile j (innermost); s = a * NKIN + j.");
    define(w, P, "NIN", nk.nin(), "inputs (flattened channel-major)");
    define(w, P, "NOUT", nk.out.elems(), "outputs");
    define(w, P, "KIN_T", t.kin_tile, "inputs per tile");
    define(w, P, "NKIN", t.n_kin, "input tiles");
    define(w, P, "KOUT_T", t.kout_tile, "outputs per tile");
    define(w, P, "NKOUT", t.n_kout, "output tiles");
    define(w, P, "STEPS", t.steps(), "NKOUT * NKIN");
    define(w, P, "L1_BYTES", t.l1_bytes, "L1 block of this node");
    w.blank();
    w.comment(
        "Starts the DMA of step s's weights [kout][kin]: kout lines of kin weights, NIN apart.");
    w.open_scope(e.api.fetch_head(p + "_fetch_w", "const int16_t* w, int16_t* dst, int s"));
    w.line(strf("const int o0 = (s / %s_NKIN) * %s_KOUT_T;", P.c_str(), P.c_str()));
    w.line(strf("const int on = net_min(%s_KOUT_T, %s_NOUT - o0);", P.c_str(), P.c_str()));
    w.line(strf("const int c0 = (s %% %s_NKIN) * %s_KIN_T;", P.c_str(), P.c_str()));
    w.line(strf("const int cn = net_min(%s_KIN_T, %s_NIN - c0);", P.c_str(), P.c_str()));
    // Weight streaming (memory planner): the chunk slot in L2 that holds these outputs.
    const bool chunked = weights_chunked(e.mp, e.n);
    if (chunked) w.line("(void)w; /* streamed in chunks: see net_chunk */");
    const std::string rest = t.n_kin == 1 ? "" : " + c0";
    const std::string src = chunked ? chunk_weights_expr(e.mp, e.n, "o0", P + "_NIN", rest)
                                    : strf("w + (int32_t)o0 * %s_NIN", P.c_str()) + rest;
    if (t.n_kin == 1)
      e.api.fetch_return(w, {true, "dst", src, "(uint32_t)(on * cn * 2)"});
    else
      e.api.fetch_return(
          w, {true, "dst", src, "(uint32_t)(on * cn * 2)", strf("%s_NIN * 2", P.c_str()),
              "\n                          (uint32_t)(cn * 2)"});
    w.close_scope();
    w.blank();
    const std::string& w_m = e.weights_macro();
    emit_node_fn_head(w, e);
    w.line(strf("const int16_t* w = (const int16_t*)(ctx->l2 + %s); /* weights [%lld][%lld] */",
                w_m.c_str(), static_cast<long long>(nk.out.elems()),
                static_cast<long long>(nk.nin())));
    if (nk.has_bias)
      w.line(strf("const int16_t* bias = (const int16_t*)(ctx->l2 + %s + %lld); /* bias [%lld] */",
                  w_m.c_str(), static_cast<long long>(bias_in_buffer(e.mp, e.n)),
                  static_cast<long long>(nk.out.elems())));
    emit_out_and_l1(w, e);
    emit_step_state(w, e, {"in_dma", "w_dma"}, "bk_linear_args_t");
    if (nk.has_bias)
      e.api.dma_now(w, {true, "l1_bias", "bias", strf("%s_NOUT * 2", P.c_str())}, "in_dma");
    if (t.in_resident)
      e.api.dma_now(w, {true, "l1_in", "in", strf("%s_NIN * 2", P.c_str())}, "in_dma");
    else
      e.api.dma(w, {true, "l1_in[0]", "in", strf("%s_KIN_T * 2", P.c_str())}, "in_dma");
    e.api.fetch_call(w, p + "_fetch_w", "w, " + l1(t, "w", "0") + ", 0", "w_dma");
    w.open_scope(strf("for (int a = 0; a < %s_NKOUT; a++)", P.c_str()));
    w.comment("Output tiles: outputs [o0, o0 + on)");
    w.line(strf("const int o0 = a * %s_KOUT_T;", P.c_str()));
    w.line(strf("const int on = net_min(%s_KOUT_T, %s_NOUT - o0);", P.c_str(), P.c_str()));
    w.line(strf("int16_t* const y = %s;", l1(t, "out", "a & 1").c_str()));
    w.line(net_wait(e, "out_dma[a & 1]", "if (out_busy[a & 1]) "));
    w.open_scope(strf("for (int j = 0; j < %s_NKIN; j++)", P.c_str()));
    w.comment("Input tiles: inputs [c0, c0 + cn)");
    // The step index only matters when something changes between steps.
    if (!t.in_resident || t.steps() > 1)
      w.line(strf("const int s = a * %s_NKIN + j; /* step */", P.c_str()));
    w.line(strf("const int c0 = j * %s_KIN_T;", P.c_str()));
    w.line(strf("const int cn = net_min(%s_KIN_T, %s_NIN - c0);", P.c_str(), P.c_str()));
    if (!t.in_resident) {
      w.line(net_wait(e, "in_dma"));
      w.open_scope(strf("if (s + 1 < %s_STEPS)", P.c_str()));
      w.line(strf("const int c1 = ((s + 1) %% %s_NKIN) * %s_KIN_T;", P.c_str(), P.c_str()));
      e.api.dma(w,
                {true, "l1_in[(s + 1) & 1]", "in + c1",
                 strf("(uint32_t)(net_min(%s_KIN_T, %s_NIN - c1) * 2)", P.c_str(), P.c_str())},
                "in_dma");
      w.close_scope();
    }
    w.line(net_wait(e, "w_dma"));
    if (t.steps() > 1)
      e.api.fetch_call(w, p + "_fetch_w", "w, l1_w[(s + 1) & 1], s + 1", "w_dma",
                       strf("if (s + 1 < %s_STEPS) ", P.c_str()));
    emit_bk_call(w, "bk_linear_q16", args(nk, t, P));
    w.close_scope();
    e.api.dma(w, {false, "y", "out + o0", "(uint32_t)(on * 2)"}, "out_dma[a & 1]");
    w.line("out_busy[a & 1] = 1;");
    w.close_scope();
    emit_drain_and_free(w, e, true);
  }

  bool reference_int8(const Op& op, const Int8Ctx& c, std::vector<int32_t>* cur, Shape* s,
                      std::string* why) const override {
    if (!c.n.weights || c.n.weights->scale.empty()) {
      *why = "an int8 linear needs per-output weight scales";
      return false;
    }
    const std::vector<quant::Multiplier> m =
        ref::int8::channel_multipliers(c, ref::int8::in_scale(op, c));
    *cur = ref::int8::linear(*cur, c.weights.data(), c.bias.empty() ? nullptr : c.bias.data(),
                             c.cout, m, ref::int8::out_clamp(c));
    *s = Shape{c.cout, 1, 1};
    return true;
  }
};

}  // namespace

AT_OP_ROW(Linear, LinearOp)

}  // namespace at
