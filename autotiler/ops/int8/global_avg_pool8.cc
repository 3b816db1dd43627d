// The int8 global_avg_pool kernel row: bk8_global_avgpool on tiles of whole channels (each
// [cn][H*W] bytes, contiguous in L2), double-buffered; the C outputs gather in L1 and go
// back to L2 once. out = requant(sum, ratio / (H*W)), ratio = s_in / s_out.
#include "bk/bk8.h"
#include "ops/int8/common8.h"
#include "ref/int8_ops.h"

namespace at::int8 {
namespace {

const std::vector<double> kDefaults = {300, 1.2};  // fixed, per input byte per core

class GlobalAvgPool8 final : public OpDef {
 public:
  GlobalAvgPool8() : OpDef(OpKind::kGlobalAvgPool) { int8_row = true; }

  bool check_kernel(const Graph&, const Node&, NodeKernel* nk, std::string* why) const override {
    if (int64_t(nk->in.h) * nk->in.w > (1 << 23))
      return fail(why, "an int8 global_avg_pool of more than 2^23 values per channel");
    return true;
  }

  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    return channel_tilings(nk);
  }

  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    const int c = nk.in.c;
    const int64_t hw = int64_t(nk.in.h) * nk.in.w;
    if (!complete_channel_tiles(nk, t)) return false;
    add_buffer(t, "in", "input tile [c][H*W] (bytes)", t->kout_tile * hw, t->in_resident ? 1 : 2);
    t->buffers.back().ctype = ctype(nk.in_unsigned);
    add_buffer(t, "out", "the output [C] (bytes)", c, 1);
    t->buffers.back().ctype = ctype(nk.out_unsigned);
    const std::vector<double> k = cost_row8(tab, "int8 global_avg_pool", kDefaults);
    TileCost tc;
    for (const Part& p : parts(c, t->kout_tile))
      for (int i = 0; i < p.count; ++i) {
        const double per_core = double(ceil_div(p.size, t->cores)) * double(hw);
        const double comp = k[0] + k[1] * per_core;
        tc.compute += comp;
        tc.features.v[0] += 1;
        tc.features.v[1] += per_core;
        tc.dma_exposed += std::max(0.0, dma_engine_cycles(tab, p.size * hw, 0) - comp);
        tc.fixed += tab.step + tab.dma_setup;
      }
    tc.dma_exposed += dma_engine_cycles(tab, t->kout_tile * hw + c, 0);
    tc.fixed += tab.dma_setup;
    t->cost = tc;
    return true;
  }

  std::string label(const Tiling& t) const override { return tiles("c", t.kout_tile, t.n_kout); }

  std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) const override {
    return cost_row8_ptrs(tab, "int8 global_avg_pool", kDefaults);
  }

  void emit(CWriter& w, const NodeEmit& e) const override {
    const NodeKernel& nk = e.nk;
    const Tiling& t = e.t;
    const std::string& P = e.P;
    const char* Pc = P.c_str();
    const double ratio = nk.in_scale / nk.out_scale;
    const quant::Multiplier m = ref::int8::pool_multiplier(ratio, int64_t(nk.in.h) * nk.in.w);
    w.comment(e.title + strf("\nTiling: %s (channels over the cores), %lld bytes of L1.",
                             e.label.c_str(), static_cast<long long>(t.l1_bytes)));
    define(w, P, "C", nk.in.c, "channels");
    define(w, P, "HW", int64_t(nk.in.h) * nk.in.w, "values per channel");
    define(w, P, "C_T", t.kout_tile, "channels per tile");
    define(w, P, "NC", t.n_kout, "channel tiles");
    define(w, P, "L1_BYTES", t.l1_bytes, "L1 block of this node");
    w.blank();
    emit_fn_head(w, e);
    emit_out_and_l1_8(w, e);
    emit_step_state(w, e, {"in_dma"}, "bk8_global_avgpool_args_t");
    const std::string in0 = t.in_resident ? "l1_in" : "l1_in[0]";
    e.api.dma(w, {true, in0, "in", strf("(uint32_t)(net_min(%s_C_T, %s_C) * %s_HW)", Pc, Pc, Pc)},
              "in_dma");
    w.open_scope(strf("for (int a = 0; a < %s_NC; a++)", Pc));
    w.comment("Channel tiles: channels [c0, c0 + cn)");
    w.line(strf("const int c0 = a * %s_C_T;", Pc));
    w.line(strf("const int cn = net_min(%s_C_T, %s_C - c0);", Pc, Pc));
    w.line(net_wait(e, "in_dma"));
    if (!t.in_resident) {
      w.open_scope(strf("if (a + 1 < %s_NC)", Pc));
      w.comment("The next tile loads while this one computes.");
      w.line(strf("const int c1 = c0 + %s_C_T;", Pc));
      e.api.dma(w,
                {true, "l1_in[(a + 1) & 1]", strf("in + (int32_t)c1 * %s_HW", Pc),
                 strf("(uint32_t)(net_min(%s_C_T, %s_C - c1) * %s_HW)", Pc, Pc, Pc)},
                "in_dma");
      w.close_scope();
    }
    emit_bk_call(w, "bk8_global_avgpool",
                 {
                     {"in", t.in_resident ? "l1_in" : "l1_in[a & 1]"},
                     {"out", "l1_out + c0"},
                     {"c", "(uint16_t)cn"},
                     {"n", P + "_HW"},
                     {"in_unsigned", nk.in_unsigned ? "1" : "0"},
                     {"m", strf("%d /* s_in / s_out / HW = %.9g */", m.m,
                                ratio / double(int64_t(nk.in.h) * nk.in.w))},
                     {"sh", std::to_string(m.n)},
                     {"lo", std::to_string(nk.lo)},
                     {"hi", std::to_string(nk.hi)},
                 });
    w.close_scope();
    w.comment("The output back to L2.");
    e.api.dma(w, {false, "l1_out", "out", strf("%s_C", Pc)}, "out_dma[0]");
    w.line("out_busy[0] = 1;");
    emit_drain_and_free(w, e, true);
  }
};

}  // namespace

const OpDef& global_avg_pool8() {
  static const GlobalAvgPool8 r;
  return r;
}

}  // namespace at::int8
