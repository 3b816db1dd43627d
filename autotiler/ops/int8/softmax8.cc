// The int8 softmax kernel row: bk8_softmax over the channels at each position, on tiles of
// positions ([C][positions] bytes: C lines of a tile's positions, H*W apart in L2); the
// exponential table E[256] (uint32, built from the input scale at generate time) in L1.
#include "bk/bk8.h"
#include "ops/int8/common8.h"
#include "quant/tables.h"

namespace at::int8 {
namespace {

const std::vector<double> kDefaults = {400, 20};  // fixed, per output value per core

class Softmax8 final : public OpDef {
 public:
  Softmax8() : OpDef(OpKind::kSoftmax) { int8_row = true; }

  bool check_kernel(const Graph&, const Node&, NodeKernel* nk, std::string* why) const override {
    if (!nk->out_unsigned || nk->out_scale != double(1.0f / 256))
      return fail(why, "an int8 softmax's output is uint8 with scale 1/256");
    return true;
  }

  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    std::vector<Tiling> v;
    for (int p : tile_sizes(nk.in.h * nk.in.w)) {
      Tiling t;
      t.h_tile = p;  // positions per tile
      v.push_back(t);
    }
    return v;
  }

  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    const int hw = nk.in.h * nk.in.w, c = nk.in.c;
    if (t->h_tile < 1 || t->h_tile > hw) return false;
    t->scheme = Scheme::kSpatial;
    t->n_h = ceil_div(hw, t->h_tile);
    t->kin_tile = t->kout_tile = c;
    t->n_kin = t->n_kout = 1;
    t->in_resident = t->n_h == 1;
    t->wmode = WeightsMode::kNone;
    const int copies = t->n_h > 1 ? 2 : 1;
    add_buffer(t, "in", "input tile [C][positions] (bytes)", int64_t(c) * t->h_tile, copies);
    t->buffers.back().ctype = ctype(nk.in_unsigned);
    add_buffer(t, "out", "output tile [C][positions] (uint8)", int64_t(c) * t->h_tile, copies);
    t->buffers.back().ctype = "uint8_t";
    add_buffer(t, "table", "the exponential table E[256] (uint32)", 1024, 1);
    t->buffers.back().ctype = "uint32_t";
    const std::vector<double> k = cost_row8(tab, "int8 softmax", kDefaults);
    TileCost tc;
    for (const Part& p : parts(hw, t->h_tile))
      for (int i = 0; i < p.count; ++i) {
        const double per_core = double(ceil_div(p.size, t->cores)) * c;
        const double comp = k[0] + k[1] * per_core;
        tc.compute += comp;
        tc.features.v[0] += 1;
        tc.features.v[1] += per_core;
        tc.dma_exposed += std::max(
            0.0, 2 * dma_engine_cycles(tab, int64_t(p.size) * c, t->n_h > 1 ? c : 0) - comp);
        tc.fixed += tab.step + 2 * tab.dma_setup;
      }
    tc.dma_exposed += 2 * dma_engine_cycles(tab, int64_t(t->h_tile) * c, 0);
    t->cost = tc;
    return true;
  }

  std::string label(const Tiling& t) const override { return tiles("pos", t.h_tile, t.n_h); }

  std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) const override {
    return cost_row8_ptrs(tab, "int8 softmax", kDefaults);
  }

  void emit(CWriter& w, const NodeEmit& e) const override {
    const NodeKernel& nk = e.nk;
    const Tiling& t = e.t;
    const std::string& P = e.P;
    const std::string& p = e.p;
    const char* Pc = P.c_str();
    const std::array<uint32_t, 256> tab = quant::softmax_exp_table(nk.in_scale);
    w.comment(e.title + strf("\nTiling: %s (positions over the cores), %lld bytes of L1.",
                             e.label.c_str(), static_cast<long long>(t.l1_bytes)));
    define(w, P, "C", nk.in.c, "channels (the softmax's axis)");
    define(w, P, "HW", int64_t(nk.in.h) * nk.in.w, "positions");
    define(w, P, "P_T", t.h_tile, "positions per tile");
    define(w, P, "NT", t.n_h, "tiles");
    define(w, P, "L1_BYTES", t.l1_bytes, "L1 block of this node");
    w.blank();
    emit_array(w, "uint32_t", p + "_e", std::vector<int64_t>(tab.begin(), tab.end()),
               strf("E[d] = exp(-d * %.9g) * 65536", nk.in_scale));
    w.blank();
    emit_fn_head(w, e);
    emit_out_and_l1_8(w, e);
    emit_step_state(w, e, {"in_dma"}, "bk8_softmax_args_t");
    w.line(strf("memcpy(l1_table, %s_e, sizeof %s_e); /* the cores read it at random */", p.c_str(),
                p.c_str()));
    const std::string in0 = t.n_h > 1 ? "l1_in[0]" : "l1_in";
    if (t.n_h == 1)
      e.api.dma(w, {true, in0, "in", strf("%s_C * %s_HW", Pc, Pc)}, "in_dma");
    else
      e.api.dma(w,
                {true, in0, "in", strf("(uint32_t)(%s_C * %s_P_T)", Pc, Pc), P + "_HW",
                 strf("%s_P_T", Pc)},
                "in_dma");
    w.open_scope(strf("for (int t = 0; t < %s_NT; t++)", Pc));
    w.comment("Position tiles: positions [p0, p0 + pn)");
    w.line(strf("const int p0 = t * %s_P_T;", Pc));
    w.line(strf("const int pn = net_min(%s_P_T, (int)%s_HW - p0);", Pc, Pc));
    w.line(strf("uint8_t* const y = %s;", l1(t, "out", "t & 1").c_str()));
    w.line(net_wait(e, "in_dma"));
    if (t.n_h > 1) {
      w.open_scope(strf("if (t + 1 < %s_NT)", Pc));
      w.comment("The next tile loads while this one computes.");
      w.line(strf("const int p1 = p0 + %s_P_T;", Pc));
      w.line(strf("const int pn1 = net_min(%s_P_T, (int)%s_HW - p1);", Pc, Pc));
      e.api.dma(w,
                {true, "l1_in[(t + 1) & 1]", "in + p1", strf("(uint32_t)(%s_C * pn1)", Pc),
                 P + "_HW", "(uint32_t)pn1"},
                "in_dma");
      w.close_scope();
    }
    w.line(net_wait(e, "out_dma[t & 1]", "if (out_busy[t & 1]) "));
    emit_bk_call(w, "bk8_softmax",
                 {
                     {"in", l1(t, "in", "t & 1")},
                     {"out", "y"},
                     {"e", "l1_table"},
                     {"c", P + "_C"},
                     {"hw", "(uint32_t)pn"},
                     {"in_unsigned", nk.in_unsigned ? "1" : "0"},
                 });
    if (t.n_h == 1)
      e.api.dma(w, {false, "y", "out", strf("%s_C * %s_HW", Pc, Pc)}, "out_dma[t & 1]");
    else
      e.api.dma(
          w, {false, "y", "out + p0", strf("(uint32_t)(%s_C * pn)", Pc), P + "_HW", "(uint32_t)pn"},
          "out_dma[t & 1]");
    w.line("out_busy[t & 1] = 1;");
    w.close_scope();
    emit_drain_and_free(w, e, true);
  }
};

}  // namespace

const OpDef& softmax8() {
  static const Softmax8 r;
  return r;
}

}  // namespace at::int8
