// The int8 conv kernel row: bk8_conv (any kh x kw, strides, padding per side, depthwise,
// fused max-pool, fused ReLU as the clamp) on tiles of output rows and output channels.
// The weights are packed at generate time in the layout the kernel's path reads
// (bk8_conv_pack_weights: HWC blocks of 4 output channels, or the one-channel row sets), so
// a K_out tile of a multiple of 4 channels is one contiguous piece of them; the bias
// (int32) and the requantisation constants M[c] (int32) and n[c] (uint8) stay in L1.
// Input channels are not tiled: a step reads every input channel of its rows.
#include <cstring>

#include "bk/bk8.h"
#include "ops/int8/common8.h"
#include "ops/window.h"
#include "tiling/build.h"

namespace at::int8 {
namespace {

// The kernel's arguments for channels [0, cout) over conv rows [0, conv_rows) from in_rows
// input rows with the given virtual padding rows.
bk8_conv_args_t conv_args(const NodeKernel& nk, int cout, int in_rows, int conv_rows, int pad_top,
                          int pad_bottom, Scheme s, int cores) {
  bk8_conv_args_t a;
  std::memset(&a, 0, sizeof a);
  // Depthwise: the tile's input channels are its output channels' (multiplier cout / cin).
  a.cin = uint16_t(nk.depthwise ? cout / (nk.out.c / nk.in.c) : nk.in.c);
  a.in_h = uint16_t(in_rows);
  a.in_w = uint16_t(nk.in.w);
  a.cout = uint16_t(cout);
  a.out_h = uint16_t(conv_rows);
  a.out_w = uint16_t(nk.conv_out.w);
  a.kh = uint8_t(nk.k);
  a.kw = uint8_t(nk.kw);
  a.stride_h = uint8_t(nk.stride);
  a.stride_w = uint8_t(nk.stride_w);
  a.pad_top = uint8_t(pad_top);
  a.pad_bottom = uint8_t(pad_bottom);
  a.pad_left = uint8_t(nk.pad_left);
  a.pad_right = uint8_t(nk.pad_right);
  a.in_unsigned = nk.in_unsigned;
  a.depthwise = nk.depthwise;
  a.scheme = s == Scheme::kFeature ? BK_SCHEME_FEATURE : BK_SCHEME_SPATIAL;
  a.first = a.last = 1;
  a.pool_k = uint8_t(nk.pool_k);
  a.pool_stride = uint8_t(nk.pool_stride);
  a.nb_cores = uint8_t(cores);
  a.w_packed = 1;
  return a;
}

// The whole layer's arguments: what the weights are packed for.
bk8_conv_args_t layer_args(const NodeKernel& nk) {
  return conv_args(nk, nk.out.c, nk.in.h, nk.conv_out.h, nk.pad, nk.pad_bottom, Scheme::kSpatial,
                   8);
}

// Packed weight bytes per output channel (the same for every channel and every tile).
int64_t wco(const NodeKernel& nk) {
  const bk8_conv_args_t a = layer_args(nk);
  return int64_t(bk8_conv_packed_weights_size(&a)) / nk.out.c;
}

bool row_path(const NodeKernel& nk) {
  return nk.depthwise || nk.in.c == 1;
}

std::string row_name(const NodeKernel& nk) {
  return strf("int8 conv %s %dx%d/%d", row_path(nk) ? "row" : "hwc", nk.k, nk.kw, nk.stride);
}

// fixed, per MAC, per output, per input byte, per pooled output; counts per core.
std::vector<double> defaults(const NodeKernel& nk) {
  if (row_path(nk)) return {800, 0.45, 6, 1.5, 4};
  return {800, 0.55, 6, 1.2, 4};
}

class Conv8 final : public OpDef {
 public:
  Conv8() : OpDef(OpKind::kConv) {
    int8_row = true;
    prologues = op_def(OpKind::kConv).prologues;
    // The clamp takes a Clip too (the int8 fusion, tiling/fuse8.h, moves Clip nodes here).
    epilogues = {OpKind::kRelu, OpKind::kClip, OpKind::kMaxPool};
    has_weights = true;
    // Packed, an output channel's weights follow the previous one's (<node>_WCO bytes):
    // chunks of whole K_out tiles are ranges of them.
    streams_weights = true;
  }

  void fuse(const Op& op, NodeKernel* nk) const override {
    nk->k = op.kh;
    nk->kw = op.kw;
    nk->stride = op.sh;
    nk->stride_w = op.sw;
    nk->pad = op.pad_top;
    nk->pad_bottom = op.pad_bottom;
    nk->pad_left = op.pad_left;
    nk->pad_right = op.pad_right;
    nk->depthwise = op.group != 1;
  }

  bool check_kernel(const Graph&, const Node& nd, NodeKernel* nk, std::string* why) const override {
    if (!nd.weights || nd.weights->scale.empty())
      return fail(why, "an int8 conv needs weights with per-channel scales");
    const Op& op = *body_op(nd);
    if (op.group != 1 && (op.group != nk->in.c || nk->out.c % nk->in.c != 0))
      return fail(why, "op 'conv' with group " + std::to_string(op.group) +
                           " is not supported by the GAP8 code generator yet (it takes group 1 "
                           "and depthwise)");
    if (op.kh > 255 || op.kw > 255 || op.sh > 255 || op.sw > 255)
      return fail(why, "op 'conv' with a window or stride above 255");
    for (const Op& e : nd.ops) {
      if (e.kind == OpKind::kMaxPool && !plain_pool(e)) return fail(why, unsupported_pool(e));
      if (e.stage == Stage::kEpilogue && e.kind != OpKind::kMaxPool) fuse_clamp(e, nk);
      if (e.kind == OpKind::kMaxPool) {
        nk->pool_k = e.kh;
        nk->pool_stride = e.sh;
      }
    }
    nk->conv_out = Shape{nk->out.c, op.out_h(nk->in.h), op.out_w(nk->in.w)};
    if (nk->pool_k) {
      if ((nk->conv_out.h - nk->pool_k) / nk->pool_stride + 1 != nk->out.h ||
          (nk->conv_out.w - nk->pool_k) / nk->pool_stride + 1 != nk->out.w)
        return fail(why, "output shape does not match conv + max_pool");
    } else if (nk->conv_out != nk->out) {
      return fail(why, "output shape does not match the conv");
    }
    nk->macs = nk->conv_out.elems() * (nk->depthwise ? 1 : nk->in.c) * nk->k * nk->kw;
    const bk8_conv_args_t a = layer_args(*nk);
    if (bk8_conv_packed_weights_size(&a) % uint32_t(nk->out.c) != 0)
      return fail(why, "internal: packed conv weights are not whole channels");
    return true;
  }

  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    std::vector<Tiling> v;
    for (Tiling t : row_channel_tilings(nk, false)) {
      // K_out tiles: whole blocks of 4 channels of the packed weights (HWC path); depthwise:
      // whole groups of the channel multiplier (the tile reads its own input channels).
      const int m = nk.depthwise ? nk.out.c / nk.in.c : 1;
      if (t.kout_tile != nk.out.c && ((!row_path(nk) && t.kout_tile % 4) || t.kout_tile % m))
        continue;
      if (nk.pool_k && t.h_tile != nk.out.h && t.scheme == Scheme::kFeature) continue;
      v.push_back(t);
    }
    return v;
  }

  static double compute(const NodeKernel& nk, const CostTable& tab, const StepWork& st,
                        ComputeFeatures* f) {
    const int cores = st.cores;
    const int64_t wc = nk.conv_out.w;
    int64_t outs_core, pooled_core = 0;
    if (st.scheme == Scheme::kFeature) {
      outs_core = ceil_div(st.kout_n, cores) * int64_t(st.conv_rows) * wc;
      if (nk.pool_k) pooled_core = ceil_div(st.kout_n, cores) * int64_t(st.out_rows) * nk.out.w;
    } else {
      outs_core = int64_t(st.kout_n) * ceil_div(st.conv_rows, cores) * wc;
      if (nk.pool_k) pooled_core = int64_t(st.kout_n) * ceil_div(st.out_rows, cores) * nk.out.w;
    }
    const int64_t taps = (nk.depthwise ? 1 : nk.in.c) * nk.taps();
    *f = ComputeFeatures{};
    f->v[0] = 1;
    f->v[1] = double(outs_core) * double(taps);
    f->v[2] = double(outs_core);
    f->v[3] = double(int64_t(nk.in.c) * st.in_rows * nk.in.w) / cores;
    f->v[4] = double(pooled_core);
    const std::vector<double> c = cost_row8(tab, row_name(nk), defaults(nk));
    return dot(c.data(), 5, *f);
  }

  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    const int cin = nk.in.c, cout = nk.out.c;
    if (t->h_tile < 1 || t->h_tile > nk.out.h || t->kout_tile < 1 || t->kout_tile > cout)
      return false;
    t->kin_tile = cin;
    t->n_kin = 1;
    t->n_h = ceil_div(nk.out.h, t->h_tile);
    t->n_kout = ceil_div(cout, t->kout_tile);
    if (t->scheme == Scheme::kFeature && t->n_h != 1) return false;
    t->in_resident = t->n_h == 1 && (!nk.depthwise || t->n_kout == 1);
    t->wmode = t->n_kout == 1 ? WeightsMode::kResident : WeightsMode::kPerKout;
    int in_rows, conv_rows;
    max_rows(nk, t->h_tile, t->n_h, &in_rows, &conv_rows);
    const int64_t per_co = wco(nk);
    const int kin = nk.depthwise ? t->kout_tile / (cout / cin) : cin;
    add_buffer(t, "in", "input tile [cin][rows][w] (bytes)", int64_t(kin) * in_rows * nk.in.w,
               t->in_resident ? 1 : 2);
    t->buffers.back().ctype = ctype(nk.in_unsigned);
    if (t->wmode == WeightsMode::kResident)
      add_buffer(t, "w", "weights, all of them, packed for bk8_conv (int8)", cout * per_co, 1);
    else
      add_buffer(t, "w", "weights of a K_out tile, packed for bk8_conv (int8)",
                 t->kout_tile * per_co, 2);
    t->buffers.back().ctype = "int8_t";
    if (nk.has_bias) {
      add_buffer(t, "bias", "bias [cout] (int32)", int64_t(cout) * 4, 1);
      t->buffers.back().ctype = "int32_t";
    }
    add_buffer(t, "m", "requantisation multipliers M[cout] (int32)", int64_t(cout) * 4, 1);
    t->buffers.back().ctype = "int32_t";
    add_buffer(t, "n", "requantisation shifts n[cout] (uint8)", cout, 1);
    t->buffers.back().ctype = "uint8_t";
    add_buffer(t, "out", "output tile [kout][rows][w] (bytes)",
               int64_t(t->kout_tile) * t->h_tile * nk.out.w, t->n_kout * t->n_h > 1 ? 2 : 1);
    t->buffers.back().ctype = ctype(nk.out_unsigned);
    // The kernel's scratch for the largest tile, and a check that every tile reads the
    // packed weights as the layer was packed.
    uint32_t scratch = 0;
    for (int i = 0; i < t->n_h; ++i) {
      const RowSpan r = row_span(nk, i * t->h_tile, std::min(nk.out.h, (i + 1) * t->h_tile));
      for (int on : {t->kout_tile, cout - (t->n_kout - 1) * t->kout_tile}) {
        const bk8_conv_args_t a =
            conv_args(nk, on, r.in_rows, r.conv_rows, r.pad_top, r.pad_bottom, t->scheme, t->cores);
        if (int64_t(bk8_conv_packed_weights_size(&a)) != on * per_co) return false;
        scratch = std::max(scratch, bk8_conv_buffer_size(&a));
      }
    }
    t->scratch = scratch;
    add_buffer(t, "scratch", "bk8_conv's scratch: the tile re-laid out", scratch, 1);
    cost_steps(nk, tab, false, compute, t);
    return true;
  }

  std::string label(const Tiling& t) const override {
    return tiles("h", t.h_tile, t.n_h) + tiles("kout", t.kout_tile, t.n_kout) +
           " w=" + to_string(t.wmode);
  }

  std::vector<double*> cost_row(CostTable* tab, const NodeKernel& nk) const override {
    return cost_row8_ptrs(tab, row_name(nk), defaults(nk));
  }

  int64_t param_bytes(const NodeKernel& nk, bool bias) const override {
    if (bias) return int64_t(nk.out.c) * 4;
    const bk8_conv_args_t a = layer_args(nk);
    return bk8_conv_packed_weights_size(&a);
  }

  bool pack_params(const NodeKernel& nk, const std::vector<int8_t>& w,
                   const std::vector<int32_t>& b, std::vector<uint8_t>* wb,
                   std::vector<uint8_t>* bb) const override {
    const bk8_conv_args_t a = layer_args(nk);
    const int64_t want = int64_t(nk.out.c) * (nk.depthwise ? 1 : nk.in.c) * nk.taps();
    if (int64_t(w.size()) != want) return false;
    std::vector<uint32_t> words((bk8_conv_packed_weights_size(&a) + 3) / 4);
    if (bk8_conv_pack_weights(&a, w.data(), reinterpret_cast<int8_t*>(words.data())) != BK_OK)
      return false;
    const uint8_t* p = reinterpret_cast<const uint8_t*>(words.data());
    wb->assign(p, p + bk8_conv_packed_weights_size(&a));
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
    const bk8_conv_args_t la = layer_args(nk);
    w.comment(e.title +
              strf("\nTiling: %s (%s), %lld bytes of L1; bk8_conv's %s path.", e.label.c_str(),
                   t.scheme == Scheme::kFeature ? "output channels over the cores"
                                                : "output rows over the cores",
                   static_cast<long long>(t.l1_bytes), row_path(nk) ? "row" : "HWC") +
              "\nSteps: K_out tile a, row tile t (innermost); s = a * NH + t.");
    define(w, P, "CIN", nk.in.c, "input channels");
    define(w, P, "H", nk.in.h, "input rows");
    define(w, P, "W", nk.in.w, "input columns");
    define(w, P, "COUT", nk.out.c, "output channels");
    define(w, P, "HO", nk.out.h, "output rows");
    define(w, P, "WO", nk.out.w, "output columns");
    define(w, P, "WC", nk.conv_out.w, "conv output columns (before pooling)");
    define(w, P, "WCO", wco(nk), "packed weight bytes per output channel");
    if (nk.depthwise) define(w, P, "MULT", nk.out.c / nk.in.c, "depthwise channel multiplier");
    define(w, P, "KOUT_T", t.kout_tile, "output channels per K_out tile");
    define(w, P, "NKOUT", t.n_kout, "K_out tiles");
    define(w, P, "NH", t.n_h, "row tiles");
    define(w, P, "STEPS", t.steps(), "NKOUT * NH");
    define(w, P, "L1_BYTES", t.l1_bytes, "L1 block of this node");
    w.blank();
    emit_requant_arrays(w, p, channel_multipliers(e.nd, nk, nk.out.c));
    w.blank();
    emit_rows_table(w, e);
    w.blank();
    if (nk.depthwise)
      emit_fetch_rows8(
          w, e,
          "Starts the DMA of step s's input tile (the input channels of K_out tile a, rows of\n"
          "row tile t).",
          {strf("const int c0 = (s / %s_NH) * %s_KOUT_T / %s_MULT;", Pc, Pc, Pc),
           strf("const int cn = net_min(%s_KOUT_T, %s_COUT - (s / %s_NH) * %s_KOUT_T) / %s_MULT;",
                Pc, Pc, Pc, Pc, Pc),
           strf("const net_rows_t* r = &%s_rows[s %% %s_NH];", p.c_str(), Pc)});
    else
      emit_fetch_rows8(
          w, e, "Starts the DMA of step s's input tile (every input channel, rows of row tile t).",
          {"const int c0 = 0;", strf("const int cn = %s_CIN;", Pc),
           strf("const net_rows_t* r = &%s_rows[s %% %s_NH];", p.c_str(), Pc)});
    if (t.wmode == WeightsMode::kPerKout) {
      w.comment("Starts the DMA of K_out tile a's packed weights (contiguous in L2).");
      w.open_scope(e.api.fetch_head(p + "_fetch_w", "const int8_t* w, int8_t* dst, int a"));
      w.line(strf("const int c0 = a * %s_KOUT_T;", Pc));
      w.line(strf("const int cn = net_min(%s_KOUT_T, %s_COUT - c0);", Pc, Pc));
      // Weight streaming (memory planner): the chunk slot in L2 that holds these channels.
      const bool chunked = weights_chunked(e.mp, e.n);
      if (chunked) w.line("(void)w; /* streamed in chunks: see net_chunk */");
      const int ch = chunked ? e.mp.stream[size_t(e.n)].out_channels_per_chunk : 0;
      const std::string src =
          chunked
              ? strf("(const int8_t*)net_chunk(c0 / %d) + (int32_t)(c0 %% %d) * %s_WCO", ch, ch, Pc)
              : strf("w + (int32_t)c0 * %s_WCO", Pc);
      e.api.fetch_return(w, {true, "dst", src, strf("(uint32_t)(cn * %s_WCO)", Pc)});
      w.close_scope();
      w.blank();
    }
    emit_fn_head(w, e);
    const std::string& w_m = e.weights_macro();
    w.line(strf("const int8_t* w = (const int8_t*)(ctx->l2 + %s); /* weights, packed: %u bytes */",
                w_m.c_str(), bk8_conv_packed_weights_size(&la)));
    if (nk.has_bias)
      w.line(strf("const int32_t* bias = (const int32_t*)(ctx->l2 + %s + %lld); /* bias [%d] */",
                  w_m.c_str(), static_cast<long long>(bias_in_buffer(e.mp, e.n)), nk.out.c));
    emit_out_and_l1_8(w, e);
    emit_step_state(w, e,
                    t.wmode != WeightsMode::kResident ? std::vector<std::string>{"in_dma", "w_dma"}
                                                      : std::vector<std::string>{"in_dma"},
                    "bk8_conv_args_t");
    w.comment("Before the first step: bias, requantisation constants, weights, the first input.");
    if (nk.has_bias) e.api.dma_now(w, {true, "l1_bias", "bias", strf("%s_COUT * 4", Pc)}, "in_dma");
    w.line(strf("memcpy(l1_m, %s_m, sizeof %s_m); /* a few words: core 0 copies them */", p.c_str(),
                p.c_str()));
    w.line(strf("memcpy(l1_n, %s_n, sizeof %s_n);", p.c_str(), p.c_str()));
    if (t.wmode == WeightsMode::kResident)
      e.api.dma_now(w, {true, "l1_w", "w", strf("%s_COUT * %s_WCO", Pc, Pc)}, "in_dma");
    else
      e.api.fetch_call(w, p + "_fetch_w", "w, l1_w[0], 0", "w_dma");
    if (t.in_resident)
      e.api.fetch_now(w, p + "_fetch_in", "in, l1_in, 0", "in_dma");
    else
      e.api.fetch_call(w, p + "_fetch_in", "in, l1_in[0], 0", "in_dma");
    w.open_scope(strf("for (int a = 0; a < %s_NKOUT; a++)", Pc));
    w.comment("K_out tiles: output channels [o0, o0 + on)");
    w.line(strf("const int o0 = a * %s_KOUT_T;", Pc));
    w.line(strf("const int on = net_min(%s_KOUT_T, %s_COUT - o0);", Pc, Pc));
    if (t.wmode == WeightsMode::kPerKout) {
      w.comment("This tile's weights; the next tile's load while this one computes.");
      w.line(net_wait(e, "w_dma"));
      e.api.fetch_call(w, p + "_fetch_w", "w, l1_w[(a + 1) & 1], a + 1", "w_dma",
                       strf("if (a + 1 < %s_NKOUT) ", Pc));
    }
    w.open_scope(strf("for (int t = 0; t < %s_NH; t++)", Pc));
    w.comment("Row tiles");
    w.line(strf("const net_rows_t* r = &%s_rows[t];", p.c_str()));
    w.line(strf("const int s = a * %s_NH + t; /* step */", Pc));
    w.line(strf("%s* const y = %s;", ctype(nk.out_unsigned), l1(t, "out", "s & 1").c_str()));
    w.line(net_wait(e, "out_dma[s & 1]", "if (out_busy[s & 1]) "));
    if (!t.in_resident) {
      w.comment("This step's input tile; the next one loads while the cores compute.");
      w.line(net_wait(e, "in_dma"));
      e.api.fetch_call(w, p + "_fetch_in", "in, l1_in[(s + 1) & 1], s + 1", "in_dma",
                       strf("if (s + 1 < %s_STEPS) ", Pc));
    }
    const bool feature = t.scheme == Scheme::kFeature;
    emit_bk_call(
        w, "bk8_conv",
        {
            {"in", l1(t, "in", "s & 1")},
            {"w", t.wmode == WeightsMode::kResident ? strf("l1_w + (int32_t)o0 * %s_WCO", Pc)
                                                    : "l1_w[a & 1]"},
            {"bias", nk.has_bias ? "l1_bias + o0" : "NULL"},
            {"q.m", "l1_m + o0"},
            {"q.n", "l1_n + o0"},
            {"q.lo", std::to_string(nk.lo)},
            {"q.hi", std::to_string(nk.hi)},
            {"out", "y"},
            {"scratch", t.buffer("scratch") ? "l1_scratch" : "NULL"},
            {"cin", nk.depthwise ? "(uint16_t)(on / " + P + "_MULT)" : P + "_CIN"},
            {"in_h", "r->in_rows"},
            {"in_w", P + "_W"},
            {"cout", "(uint16_t)on"},
            {"out_h", "r->conv_rows"},
            {"out_w", P + "_WC"},
            {"kh", std::to_string(nk.k)},
            {"kw", std::to_string(nk.kw)},
            {"stride_h", std::to_string(nk.stride)},
            {"stride_w", std::to_string(nk.stride_w)},
            {"pad_top", "(uint8_t)r->pad_top"},
            {"pad_bottom", "(uint8_t)r->pad_bottom"},
            {"pad_left", std::to_string(nk.pad_left)},
            {"pad_right", std::to_string(nk.pad_right)},
            {"in_unsigned", nk.in_unsigned ? "1" : "0"},
            {"depthwise", nk.depthwise ? "1" : "0"},
            {"scheme", feature ? "BK_SCHEME_FEATURE" : "BK_SCHEME_SPATIAL"},
            {"first", "1"},
            {"last", "1"},
            {"pool_k", std::to_string(nk.pool_k)},
            {"pool_stride", std::to_string(nk.pool_stride)},
            {"nb_cores", "NET_CORES"},
            {"w_packed", "1"},
        });
    w.comment("Output tile (a, t) back to L2.");
    emit_out_tile8(w, e, "s", "o0", "on");
    w.close_scope();
    w.close_scope();
    emit_drain_and_free(w, e, true);
  }
};

}  // namespace

const OpDef& conv8() {
  static const Conv8 r;
  return r;
}

}  // namespace at::int8
