// The int8 linear kernel row: bk8_linear on the whole input in L1 and tiles of outputs,
// each tile's weights [kout][nin] (int8, as the graph holds them) double-buffered; the
// outputs split over the cores (BK_LINEAR_OVER_OUTPUTS) or, for few outputs, the inputs with
// a reduction (BK_LINEAR_OVER_INPUTS). Weights larger than L2 stream from L3 in chunks of
// whole K_out tiles: an output's weights are one row of nin bytes, so a chunk is a range of
// rows.
#include <cstring>

#include "bk/bk8.h"
#include "ops/int8/common8.h"
#include "tiling/build.h"

namespace at::int8 {
namespace {

const std::vector<double> kDefaults = {400, 0.3, 20};  // fixed, per MAC per core, per output

bk8_linear_args_t lin_args(const NodeKernel& nk, int nout, Scheme s, int cores) {
  bk8_linear_args_t a;
  std::memset(&a, 0, sizeof a);
  a.nin = uint32_t(nk.in.elems());
  a.w_stride = a.nin;
  a.nout = uint16_t(nout);
  a.in_unsigned = nk.in_unsigned;
  a.scheme = s == Scheme::kFeature ? BK_LINEAR_OVER_OUTPUTS : BK_LINEAR_OVER_INPUTS;
  a.first = a.last = 1;
  a.nb_cores = uint8_t(cores);
  return a;
}

class Linear8 final : public OpDef {
 public:
  Linear8() : OpDef(OpKind::kLinear) {
    int8_row = true;
    prologues = op_def(OpKind::kLinear).prologues;
    epilogues = op_def(OpKind::kLinear).epilogues;
    has_weights = true;
    streams_weights = true;
  }

  int64_t weight_rows(const Shape& out) const override { return out.elems(); }

  void fuse(const Op& op, NodeKernel* nk) const override {
    if (op.kind == OpKind::kLinear) nk->has_bias = true;
  }

  bool check_kernel(const Graph&, const Node& nd, NodeKernel* nk, std::string* why) const override {
    if (!nd.weights || nd.weights->scale.empty())
      return fail(why, "an int8 linear needs weights with per-output scales");
    for (const Op& e : nd.ops)
      if (e.stage == Stage::kEpilogue) fuse_clamp(e, nk);
    if (nk->out.c > 65535) return fail(why, "an int8 linear of more than 65535 outputs");
    nk->macs = nk->in.elems() * nk->out.c;
    return true;
  }

  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    std::vector<Tiling> v;
    for (Scheme s : {Scheme::kSpatial, Scheme::kFeature})
      for (int ko : tile_sizes(nk.out.c)) {
        Tiling t;
        t.scheme = s;
        t.kout_tile = ko;
        v.push_back(t);
      }
    return v;
  }

  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    const int64_t nin = nk.in.elems();
    const int nout = nk.out.c;
    if (t->kout_tile < 1 || t->kout_tile > nout) return false;
    t->h_tile = t->n_h = 1;
    t->kin_tile = int(nin);
    t->n_kin = 1;
    t->n_kout = ceil_div(nout, t->kout_tile);
    t->in_resident = true;
    t->wmode = t->n_kout == 1 ? WeightsMode::kResident : WeightsMode::kPerKout;
    add_buffer(t, "in", "the input [nin] (bytes)", nin, 1);
    t->buffers.back().ctype = ctype(nk.in_unsigned);
    add_buffer(t, "w", "weights of a K_out tile [kout][nin] (int8)", int64_t(t->kout_tile) * nin,
               t->n_kout > 1 ? 2 : 1);
    t->buffers.back().ctype = "int8_t";
    if (nk.has_bias) {
      add_buffer(t, "bias", "bias [nout] (int32)", int64_t(nout) * 4, 1);
      t->buffers.back().ctype = "int32_t";
    }
    add_buffer(t, "m", "requantisation multipliers M[nout] (int32)", int64_t(nout) * 4, 1);
    t->buffers.back().ctype = "int32_t";
    add_buffer(t, "n", "requantisation shifts n[nout] (uint8)", nout, 1);
    t->buffers.back().ctype = "uint8_t";
    add_buffer(t, "out", "the output [nout] (bytes)", nout, 1);
    t->buffers.back().ctype = ctype(nk.out_unsigned);
    const bk8_linear_args_t a = lin_args(nk, t->kout_tile, t->scheme, t->cores);
    t->scratch = bk8_linear_buffer_size(&a);
    add_buffer(t, "scratch", "bk8_linear's per-core partial sums", t->scratch, 1);
    // Cost: per tile the fork over the cores, the next tile's weights overlapped.
    const std::vector<double> c = cost_row8(tab, "int8 linear", kDefaults);
    TileCost tc;
    double prev_w = 0;
    for (const Part& p : parts(nout, t->kout_tile))
      for (int k = 0; k < p.count; ++k) {
        const double macs_core = t->scheme == Scheme::kFeature
                                     ? double(ceil_div(p.size, t->cores)) * double(nin)
                                     : double(p.size) * double(ceil_div(nin, t->cores));
        const double comp = c[0] + c[1] * macs_core + c[2] * p.size;
        tc.compute += comp;
        tc.features.v[0] += 1;
        tc.features.v[1] += macs_core;
        tc.features.v[2] += p.size;
        const double wd = dma_engine_cycles(tab, int64_t(p.size) * nin, 0);
        if (prev_w == 0)
          tc.dma_exposed += wd;
        else
          tc.dma_exposed += std::max(0.0, wd - comp);
        prev_w = wd;
        tc.fixed += tab.step + tab.dma_setup;
      }
    tc.dma_exposed += dma_engine_cycles(tab, nin + int64_t(nout) * 9, 0);
    tc.fixed += 4 * tab.dma_setup;
    t->cost = tc;
    return true;
  }

  std::string label(const Tiling& t) const override {
    return tiles("kout", t.kout_tile, t.n_kout) + " w=" + to_string(t.wmode);
  }

  std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) const override {
    return cost_row8_ptrs(tab, "int8 linear", kDefaults);
  }

  int64_t param_bytes(const NodeKernel& nk, bool bias) const override {
    return bias ? int64_t(nk.out.c) * 4 : nk.in.elems() * nk.out.c;
  }

  bool pack_params(const NodeKernel& nk, const std::vector<int8_t>& w,
                   const std::vector<int32_t>& b, std::vector<uint8_t>* wb,
                   std::vector<uint8_t>* bb) const override {
    if (int64_t(w.size()) != nk.in.elems() * nk.out.c) return false;
    wb->assign(w.begin(), w.end());
    bb->clear();
    for (int32_t v : b)
      for (int k = 0; k < 4; ++k) bb->push_back(uint8_t(uint32_t(v) >> (8 * k)));
    return true;
  }

  void emit(CWriter& w, const NodeEmit& e) const override {
    const NodeKernel& nk = e.nk;
    const Tiling& t = e.t;
    const std::string& P = e.P;
    const std::string& p = e.p;
    const char* Pc = P.c_str();
    w.comment(e.title + strf("\nTiling: %s (%s), %lld bytes of L1.", e.label.c_str(),
                             t.scheme == Scheme::kFeature
                                 ? "outputs over the cores"
                                 : "inputs over the cores, then a reduction",
                             static_cast<long long>(t.l1_bytes)));
    define(w, P, "NIN", nk.in.elems(), "inputs");
    define(w, P, "NOUT", nk.out.c, "outputs");
    define(w, P, "KOUT_T", t.kout_tile, "outputs per K_out tile");
    define(w, P, "NKOUT", t.n_kout, "K_out tiles");
    define(w, P, "L1_BYTES", t.l1_bytes, "L1 block of this node");
    w.blank();
    emit_requant_arrays(w, p, channel_multipliers(e.nd, nk, nk.out.c));
    w.blank();
    w.comment("Starts the DMA of K_out tile a's weights [kout][NIN] (contiguous in L2).");
    w.open_scope(e.api.fetch_head(p + "_fetch_w", "const int8_t* w, int8_t* dst, int a"));
    w.line(strf("const int c0 = a * %s_KOUT_T;", Pc));
    w.line(strf("const int cn = net_min(%s_KOUT_T, %s_NOUT - c0);", Pc, Pc));
    // Weight streaming (memory planner): the chunk slot in L2 that holds these outputs.
    const bool chunked = weights_chunked(e.mp, e.n);
    if (chunked) w.line("(void)w; /* streamed in chunks: see net_chunk */");
    const std::string src =
        chunked ? chunk_weights_expr(e.mp, e.n, "c0", P + "_NIN", "", "const int8_t*")
                : strf("w + (int32_t)c0 * %s_NIN", Pc);
    e.api.fetch_return(w, {true, "dst", src, strf("(uint32_t)cn * %s_NIN", Pc)});
    w.close_scope();
    w.blank();
    emit_fn_head(w, e);
    const std::string& w_m = e.weights_macro();
    w.line(strf("const int8_t* w = (const int8_t*)(ctx->l2 + %s); /* weights [%d][%lld] */",
                w_m.c_str(), nk.out.c, static_cast<long long>(nk.in.elems())));
    if (nk.has_bias)
      w.line(strf("const int32_t* bias = (const int32_t*)(ctx->l2 + %s + %lld); /* bias [%d] */",
                  w_m.c_str(), static_cast<long long>(bias_in_buffer(e.mp, e.n)), nk.out.c));
    emit_out_and_l1_8(w, e);
    emit_step_state(w, e, {"in_dma", "w_dma"}, "bk8_linear_args_t");
    w.comment("Before the first tile: bias, requantisation constants, the input, weights.");
    if (nk.has_bias) e.api.dma_now(w, {true, "l1_bias", "bias", strf("%s_NOUT * 4", Pc)}, "in_dma");
    w.line(strf("memcpy(l1_m, %s_m, sizeof %s_m); /* a few words: core 0 copies them */", p.c_str(),
                p.c_str()));
    w.line(strf("memcpy(l1_n, %s_n, sizeof %s_n);", p.c_str(), p.c_str()));
    e.api.dma_now(w, {true, "l1_in", "in", strf("%s_NIN", Pc)}, "in_dma");
    const std::string w0 = t.n_kout > 1 ? "l1_w[0]" : "l1_w";
    e.api.fetch_call(w, p + "_fetch_w", "w, " + w0 + ", 0", "w_dma");
    w.open_scope(strf("for (int a = 0; a < %s_NKOUT; a++)", Pc));
    w.comment("K_out tiles: outputs [o0, o0 + on)");
    w.line(strf("const int o0 = a * %s_KOUT_T;", Pc));
    w.line(strf("const int on = net_min(%s_KOUT_T, %s_NOUT - o0);", Pc, Pc));
    w.line(net_wait(e, "w_dma"));
    if (t.n_kout > 1)
      e.api.fetch_call(w, p + "_fetch_w", "w, l1_w[(a + 1) & 1], a + 1", "w_dma",
                       strf("if (a + 1 < %s_NKOUT) ", Pc));
    const bool feature = t.scheme == Scheme::kFeature;
    emit_bk_call(w, "bk8_linear",
                 {
                     {"in", "l1_in"},
                     {"w", t.n_kout > 1 ? "l1_w[a & 1]" : "l1_w"},
                     {"bias", nk.has_bias ? "l1_bias + o0" : "NULL"},
                     {"q.m", "l1_m + o0"},
                     {"q.n", "l1_n + o0"},
                     {"q.lo", std::to_string(nk.lo)},
                     {"q.hi", std::to_string(nk.hi)},
                     {"out", "l1_out + o0"},
                     {"scratch", t.buffer("scratch") ? "l1_scratch" : "NULL"},
                     {"nin", P + "_NIN"},
                     {"w_stride", P + "_NIN"},
                     {"nout", "(uint16_t)on"},
                     {"in_unsigned", nk.in_unsigned ? "1" : "0"},
                     {"scheme", feature ? "BK_LINEAR_OVER_OUTPUTS" : "BK_LINEAR_OVER_INPUTS"},
                     {"first", "1"},
                     {"last", "1"},
                     {"nb_cores", "NET_CORES"},
                 });
    w.close_scope();
    w.comment("The output back to L2.");
    e.api.dma(w, {false, "l1_out", "out", strf("%s_NOUT", Pc)}, "out_dma[0]");
    w.line("out_busy[0] = 1;");
    emit_drain_and_free(w, e, true);
  }
};

}  // namespace

const OpDef& linear8() {
  static const Linear8 r;
  return r;
}

}  // namespace at::int8
