// global_avg_pool: C x H x W -> C x 1 x 1, per channel the rounded mean of its H * W values
// (docs/arithmetic.md); bk_global_avgpool_q16. The whole op: its row in ir/ops.def is the
// only other line that names it.
//
// Tiling: channel tiles of whole maps (c_t x H x W in, c_t out), split over the cores by
// channel, double-buffered when there is more than one tile. Cost: fixed + per_value *
// values per core and step (features 1 and ceil(c_t / cores) * H * W), the row
// CostTable::rows["global_avg_pool"], ReLU's coefficients while it is not calibrated.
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

class GlobalAvgPoolOp final : public OpDef {
 public:
  GlobalAvgPoolOp() : OpDef(OpKind::kGlobalAvgPool) { codegen = true; }

  static constexpr const char* kName = "global_avg_pool";

  bool infer(const Op& op, ShapeCtx& c, Shape* s) const override {
    const int64_t n = int64_t(s->h) * s->w;
    if (n > int64_t(BK_GLOBAL_AVGPOOL_MAX_N))
      return c.d->error(op.loc, "global_avg_pool over " + to_string(*s) + ": " + num(n) +
                                    " values per channel, at most " + num(BK_GLOBAL_AVGPOOL_MAX_N) +
                                    " (the exact int32 sum)");
    *s = Shape{s->c, 1, 1};
    return true;
  }

  std::string word(const Op&) const override { return "gap"; }

  void reference(const Op&, const RefCtx&, std::vector<int16_t>* cur, Shape* s) const override {
    *cur = ref::global_avg_pool(*cur, *s);
    *s = Shape{s->c, 1, 1};
  }

  void reference_float(const Op&, const FloatCtx&, std::vector<float>* cur,
                       Shape* s) const override {
    const int64_t n = int64_t(s->h) * s->w;
    std::vector<float> out(size_t(s->c));
    for (int c = 0; c < s->c; ++c) {
      double sum = 0;
      for (int64_t i = 0; i < n; ++i) sum += (*cur)[size_t(c * n + i)];
      out[size_t(c)] = float(sum / double(n));
    }
    *cur = std::move(out);
    *s = Shape{s->c, 1, 1};
  }

  bool check_kernel(const Graph&, const Node&, NodeKernel* nk, std::string* why) const override {
    if (nk->out != Shape{nk->in.c, 1, 1})
      return fail(why, "global_avg_pool output must be " + std::to_string(nk->in.c) + "x1x1");
    return true;
  }

  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    return channel_tilings(nk);
  }

  static std::vector<double> coefs(const CostTable& tab) {
    const auto it = tab.rows.find(kName);
    if (it != tab.rows.end() && it->second.size() == 2) return it->second;
    return {tab.relu_fixed, tab.relu_per_elem};
  }

  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    const int c = nk.in.c;
    const int64_t n = int64_t(nk.in.h) * nk.in.w;
    if (!complete_channel_tiles(nk, t)) return false;
    const int copies = t->n_kout > 1 ? 2 : 1;
    add_buffer(t, "in", "input maps [c][h][w]", int64_t(t->kout_tile) * n * 2, copies);
    add_buffer(t, "out", "means [c]", int64_t(t->kout_tile) * 2, copies);
    // The next tile's maps load while this one computes; a tile's means drain before their
    // buffer is reused.
    const std::vector<double> k = coefs(tab);
    TileCost cost;
    for (const Part& p : parts(c, t->kout_tile)) {
      const double per_core = double(ceil_div(p.size, t->cores)) * double(n);
      const double comp = k[0] + k[1] * per_core;
      const double in = dma_engine_cycles(tab, int64_t(p.size) * n * 2, 0);
      const double out = dma_engine_cycles(tab, int64_t(p.size) * 2, 0);
      cost.compute += p.count * comp;
      cost.features.v[0] += p.count;
      cost.features.v[1] += p.count * per_core;
      cost.dma_exposed += p.count * ((t->in_resident ? 0.0 : std::max(0.0, in - comp)) + out);
      cost.fixed += p.count * (tab.step + 2 * tab.dma_setup);
    }
    cost.fixed += tab.node;
    cost.dma_exposed += dma_engine_cycles(tab, int64_t(t->kout_tile) * n * 2, 0);
    t->cost = cost;
    return true;
  }

  std::string label(const Tiling& t) const override { return tiles("c", t.kout_tile, t.n_kout); }

  std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) const override {
    std::vector<double>& r = tab->rows[kName];
    if (r.size() != 2) r = coefs(*tab);
    return {&r[0], &r[1]};
  }

  void emit(CWriter& w, const NodeEmit& e) const override {
    const NodeKernel& nk = e.nk;
    const Tiling& t = e.t;
    const char* P = e.P.c_str();
    w.comment(e.title +
              strf("\nTiling: %s (channels over the cores), %lld bytes of L1.", e.label.c_str(),
                   static_cast<long long>(t.l1_bytes)) +
              "\nSteps: channel tile a.");
    define(w, e.P, "C", nk.in.c, "channels");
    define(w, e.P, "N", int64_t(nk.in.h) * nk.in.w, "values per channel (H * W)");
    define(w, e.P, "C_T", t.kout_tile, "channels per tile");
    define(w, e.P, "NC", t.n_kout, "channel tiles");
    define(w, e.P, "L1_BYTES", t.l1_bytes, "L1 block of this node");
    w.blank();
    emit_node_fn_head(w, e);
    emit_out_and_l1(w, e);
    emit_step_state(w, e, {"in_dma"}, "bk_global_avgpool_args_t");
    e.api.dma(w,
              {true, l1(t, "in", "0"), "in",
               strf("(uint32_t)(net_min(%s_C_T, %s_C) * %s_N * 2)", P, P, P)},
              "in_dma");
    w.open_scope(strf("for (int a = 0; a < %s_NC; a++)", P));
    w.comment("Channel tiles: channels [c0, c0 + cn)");
    w.line(strf("const int c0 = a * %s_C_T;", P));
    w.line(strf("const int cn = net_min(%s_C_T, %s_C - c0);", P, P));
    w.line(strf("int16_t* const y = %s;", l1(t, "out", "a & 1").c_str()));
    w.line(net_wait(e, "in_dma"));
    if (t.n_kout > 1) {
      w.open_scope(strf("if (a + 1 < %s_NC)", P));
      w.comment("The next tile's maps load while this one computes.");
      w.line(strf("const int c1 = c0 + %s_C_T;", P));
      e.api.dma(
          w,
          {true, "l1_in[(a + 1) & 1]", strf("in + (int32_t)c1 * %s_N", P),
           strf("\n                         (uint32_t)(net_min(%s_C_T, %s_C - c1) * %s_N * 2)", P,
                P, P)},
          "in_dma");
      w.close_scope();
    }
    w.line(net_wait(e, "out_dma[a & 1]", "if (out_busy[a & 1]) "));
    emit_bk_call(w, "bk_global_avgpool_q16",
                 {{"in", l1(t, "in", "a & 1"), 0, true},
                  {"out", "y", 0, true},
                  {"c", "(uint16_t)cn", t.kout_tile},
                  {"n", strf("%s_N", P), int64_t(nk.in.h) * nk.in.w}});
    e.api.dma(w, {false, "y", "out + c0", "(uint32_t)cn * 2"}, "out_dma[a & 1]");
    w.line("out_busy[a & 1] = 1;");
    w.close_scope();
    emit_drain_and_free(w, e, true);
  }

  bool nonnegative(const Op&, bool in) const override { return in; }

  bool reference_int8(const Op& op, const Int8Ctx& c, std::vector<int32_t>* cur, Shape* s,
                      std::string*) const override {
    *cur = ref::int8::global_avg_pool(
        *cur, *s, ref::int8::in_scale(op, c) / ref::int8::out_scale(c), ref::int8::out_clamp(c));
    *s = Shape{s->c, 1, 1};
    return true;
  }
};

}  // namespace

AT_OP_ROW(GlobalAvgPool, GlobalAvgPoolOp)

}  // namespace at
