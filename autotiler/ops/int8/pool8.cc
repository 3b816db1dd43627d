// The int8 max_pool and avg_pool kernel rows: bk8_pool on tiles of channels and output
// rows, as the Fixed16 pool (ops/max_pool.cc) with 1-byte values; a fused ReLU / Clip is
// the clamp. Square windows of one stride with padding per side and ceil_mode: the window
// is the node kernel's (k, stride, pad, as a conv's), so each row tile gets its input rows
// and its own virtual padding from row_span (the first pads the top, the last the bottom and
// what a ceil_mode window hangs over, which the kernel ignores and does not count). The
// average requantises its int32 window sums by the multipliers of (s_in / s_out) / taps,
// one per tap count (ref::int8::avg_pool), copied to L1 by the node.
#include "bk/bk8.h"
#include "ops/int8/common8.h"
#include "ops/window.h"
#include "ref/int8_ops.h"
#include "tiling/build.h"

namespace at::int8 {
namespace {

const std::vector<double> kPoolDefaults = {250, 20};  // fixed, per output per core

class Pool8 final : public OpDef {
  const bool avg_;

 public:
  explicit Pool8(OpKind k) : OpDef(k), avg_(k == OpKind::kAvgPool) {
    int8_row = true;
    stages = op_def(k).stages;
    epilogues = op_def(k).epilogues;
  }

  void fuse(const Op& op, NodeKernel* nk) const override {
    if (op.kind == kind && op.stage == Stage::kEpilogue) {
      // A conv's epilogue (ops/int8/conv8.cc): its plain pool.
      nk->pool_k = op.kh;
      nk->pool_stride = op.sh;
    } else if (op.kind == kind) {
      nk->k = op.kh;
      nk->kw = op.kw;
      nk->stride = op.sh;
      nk->stride_w = op.sw;
      nk->pad = op.pad_top;
      nk->pad_bottom = op.pad_bottom;
      nk->pad_left = op.pad_left;
      nk->pad_right = op.pad_right;
    } else {
      fuse_clamp(op, nk);
    }
  }

  bool check_kernel(const Graph&, const Node& nd, NodeKernel* nk, std::string* why) const override {
    for (const Op& op : nd.ops)
      if (op.kind == kind && (op.kh != op.kw || op.sh != op.sw || op.kh > 255 || op.sh > 255))
        return fail(why, "op '" + std::string(to_string(kind)) + "' with window " +
                             kernel_text(op) + ", stride " + stride_text(op) +
                             " on int8 tensors is not supported by the GAP8 code generator yet "
                             "(it takes square windows up to 255, one stride)");
    if (!avg_ && (nk->in_scale != nk->out_scale || nk->in_unsigned != nk->out_unsigned))
      return fail(why, "an int8 max_pool keeps its input's type and scale");
    if (avg_ && !(nk->in_scale > 0 && nk->out_scale > 0))
      return fail(why, "an int8 avg_pool needs its input's and output's scales");
    return true;
  }

  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    return row_channel_tilings(nk, false);
  }

  static double compute_rows(const char* row, const NodeKernel& nk, const CostTable& tab,
                             const StepWork& s, ComputeFeatures* f) {
    const int64_t per_core = s.scheme == Scheme::kFeature
                                 ? int64_t(ceil_div(s.kout_n, s.cores)) * s.out_rows * nk.out.w
                                 : int64_t(s.kout_n) * ceil_div(s.out_rows, s.cores) * nk.out.w;
    *f = ComputeFeatures{};
    f->v[0] = 1;
    f->v[1] = double(per_core);
    const std::vector<double> c = cost_row8(tab, row, kPoolDefaults);
    return c[0] + c[1] * double(per_core);
  }

  static double compute_max(const NodeKernel& nk, const CostTable& tab, const StepWork& s,
                            ComputeFeatures* f) {
    return compute_rows("int8 max_pool", nk, tab, s, f);
  }
  static double compute_avg(const NodeKernel& nk, const CostTable& tab, const StepWork& s,
                            ComputeFeatures* f) {
    return compute_rows("int8 avg_pool", nk, tab, s, f);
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
    add_buffer(t, "in", "input tile [c][rows][w] (bytes)",
               int64_t(t->kout_tile) * in_rows * nk.in.w, t->in_resident ? 1 : 2);
    t->buffers.back().ctype = ctype(nk.in_unsigned);
    add_buffer(t, "out", "output tile [c][rows][w] (bytes)",
               int64_t(t->kout_tile) * t->h_tile * nk.out.w, t->steps() > 1 ? 2 : 1);
    t->buffers.back().ctype = ctype(nk.out_unsigned);
    if (avg_) {
      const int64_t counts = int64_t(nk.k) * nk.k + 1;
      add_buffer(t, "m", "multipliers M[taps] of (s_in / s_out) / taps (int32)", counts * 4, 1);
      t->buffers.back().ctype = "int32_t";
      add_buffer(t, "n", "shifts n[taps] (uint8)", counts, 1);
      t->buffers.back().ctype = "uint8_t";
    }
    cost_steps(nk, tab, true, avg_ ? compute_avg : compute_max, t);
    return true;
  }

  std::string label(const Tiling& t) const override {
    return tiles("h", t.h_tile, t.n_h) + tiles("c", t.kout_tile, t.n_kout);
  }

  std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) const override {
    return cost_row8_ptrs(tab, avg_ ? "int8 avg_pool" : "int8 max_pool", kPoolDefaults);
  }

  void emit(CWriter& w, const NodeEmit& e) const override {
    const NodeKernel& nk = e.nk;
    const Tiling& t = e.t;
    const std::string& P = e.P;
    const std::string& p = e.p;
    emit_pool_head(w, e);
    if (avg_) {
      // Every count 1..k*k: a border window (padding not counted, ceil_mode) has any number
      // of rows times any number of columns.
      const int kk = nk.k * nk.k;
      const double ratio = nk.in_scale / nk.out_scale;
      std::vector<int64_t> mv{0}, nv{0};
      for (int c = 1; c <= kk; ++c) {
        const quant::Multiplier m = ref::int8::pool_multiplier(ratio, c);
        mv.push_back(m.m);
        nv.push_back(m.n);
      }
      emit_array(w, "int32_t", p + "_m", mv,
                 strf("multipliers M[taps] of (s_in / s_out) / taps = %.9g / taps", ratio));
      emit_array(w, "uint8_t", p + "_n", nv, "shifts n[taps] (uint8)");
      w.blank();
    }
    emit_fetch_rows8(w, e,
                     "Starts the DMA of step s's input tile (channel tile a, rows of row tile t).",
                     {strf("const int c0 = (s / %s_NH) * %s_C_T;", P.c_str(), P.c_str()),
                      strf("const int cn = net_min(%s_C_T, %s_C - c0);", P.c_str(), P.c_str()),
                      strf("const net_rows_t* r = &%s_rows[s %% %s_NH];", p.c_str(), P.c_str())});
    emit_fn_head(w, e);
    emit_out_and_l1_8(w, e);
    emit_step_state(w, e, {"in_dma"}, "bk8_pool_args_t");
    if (avg_) {
      w.line(strf("memcpy(l1_m, %s_m, sizeof %s_m); /* a few words: core 0 copies them */",
                  p.c_str(), p.c_str()));
      w.line(strf("memcpy(l1_n, %s_n, sizeof %s_n);", p.c_str(), p.c_str()));
    }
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
    w.line(strf("%s* const y = %s;", ctype(nk.out_unsigned), l1(t, "out", "s & 1").c_str()));
    if (!t.in_resident) {
      w.line(net_wait(e, "in_dma"));
      e.api.fetch_call(w, p + "_fetch_in", "in, l1_in[(s + 1) & 1], s + 1", "in_dma",
                       strf("if (s + 1 < %s_STEPS) ", P.c_str()));
    }
    w.line(net_wait(e, "out_dma[s & 1]", "if (out_busy[s & 1]) "));
    const bool feature = t.scheme == Scheme::kFeature;
    std::vector<BkArg> args = {
        {"in", l1(t, "in", "s & 1")},
        {"out", "y"},
        {"c", "(uint16_t)cn"},
        {"in_h", "r->in_rows"},
        {"in_w", P + "_W"},
        {"out_h", "r->out_rows"},
        {"out_w", P + "_WO"},
        {"k", std::to_string(nk.k)},
        {"stride", std::to_string(nk.stride)},
        {"kind", avg_ ? "BK8_POOL_AVG" : "BK8_POOL_MAX"},
        {"in_unsigned", nk.in_unsigned ? "1" : "0"},
        {"scheme", feature ? "BK_SCHEME_FEATURE" : "BK_SCHEME_SPATIAL"},
        {"q.lo", std::to_string(nk.lo)},
        {"q.hi", std::to_string(nk.hi)},
    };
    // The row tile's virtual padding; a ceil_mode window's overhang lies beyond the bottom
    // and right padding the kernel is given.
    const Op& op = *body_op(e.nd);
    const RowSpan last = row_span(nk, (t.n_h - 1) * t.h_tile, nk.out.h);
    if (padded(op) || op.ceil_mode) {
      args.push_back({"pad_top", "r->pad_top"});
      args.push_back({"pad_bottom", last.pad_bottom > nk.pad_bottom
                                        ? strf("net_min(r->pad_bottom, %d)", nk.pad_bottom)
                                        : std::string("r->pad_bottom")});
      args.push_back({"pad_left", std::to_string(nk.pad_left)});
      args.push_back({"pad_right", std::to_string(nk.pad_right)});
    }
    if (avg_ && op.count_include_pad) args.push_back({"count_include_pad", "1"});
    if (avg_) {
      args.push_back({"q.m", "l1_m"});
      args.push_back({"q.n", "l1_n"});
    }
    emit_bk_call(w, "bk8_pool", args);
    emit_out_tile8(w, e, "s", "c0", "cn");
    w.close_scope();
    w.close_scope();
    emit_drain_and_free(w, e, true);
  }
};

}  // namespace

const OpDef& max_pool8() {
  static const Pool8 r(OpKind::kMaxPool);
  return r;
}

const OpDef& avg_pool8() {
  static const Pool8 r(OpKind::kAvgPool);
  return r;
}

}  // namespace at::int8
