// The int8 max_pool and avg_pool kernel rows: bk8_pool on tiles of channels and output
// rows, the tiling and node function of the Fixed16 pool (ops/pool_rows.h) with 1-byte
// values; a fused ReLU / Clip is the clamp. Any kh x kw window, strides, padding per side
// and ceil_mode: the window is the node kernel's (k, stride, pad, as a conv's), so each row
// tile gets its input rows and its own virtual padding from row_span (the first pads the
// top, the last the bottom and what a ceil_mode window hangs over, which the kernel ignores
// and does not count). The average requantises its int32 window sums by the multipliers of
// (s_in / s_out) / taps, one per tap count (ref::int8::avg_pool), copied to L1 by the node.
#include "bk/bk8.h"
#include "ops/int8/common8.h"
#include "ops/pool_rows.h"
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
      set_window(op, nk);
    } else {
      fuse_clamp(op, nk);
    }
  }

  bool check_kernel(const Graph&, const Node& nd, NodeKernel* nk, std::string* why) const override {
    for (const Op& op : nd.ops)
      if (op.kind == kind && (op.kh > 255 || op.kw > 255 || op.sh > 255 || op.sw > 255))
        return fail(why, "op '" + std::string(to_string(kind)) + "' with window " +
                             kernel_text(op) + ", stride " + stride_text(op) +
                             " on int8 tensors is not supported by the GAP8 code generator yet "
                             "(it takes windows and strides up to 255)");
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
    const int64_t per_core = pool_outputs_per_core(nk, s);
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
    if (!complete_pool_rows(nk, tab, avg_ ? compute_avg : compute_max, t)) return false;
    if (avg_) {
      const int64_t counts = int64_t(nk.k) * nk.kw + 1;
      add_buffer(t, "m", "multipliers M[taps] of (s_in / s_out) / taps (int32)", counts * 4, 1);
      t->buffers.back().ctype = "int32_t";
      add_buffer(t, "n", "shifts n[taps] (uint8)", counts, 1);
      t->buffers.back().ctype = "uint8_t";
    }
    return true;
  }

  std::string label(const Tiling& t) const override { return pool_rows_label(t); }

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
      // Every count 1..kh*kw: a border window (padding not counted, ceil_mode) has any
      // number of rows times any number of columns.
      const int kk = nk.k * nk.kw;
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
    PoolStep step;
    step.args_type = "bk8_pool_args_t";
    step.kernel = "bk8_pool";
    if (avg_)
      step.first_step = {
          strf("memcpy(l1_m, %s_m, sizeof %s_m); /* a few words: core 0 copies them */", p.c_str(),
               p.c_str()),
          strf("memcpy(l1_n, %s_n, sizeof %s_n);", p.c_str(), p.c_str())};
    const bool feature = t.scheme == Scheme::kFeature;
    std::vector<BkArg> args = {
        {"in", l1(t, "in", "s & 1")},
        {"out", "y"},
        {"c", "(uint16_t)cn"},
        {"in_h", "r->in_rows"},
        {"in_w", P + "_W"},
        {"out_h", "r->out_rows"},
        {"out_w", P + "_WO"},
        {"kh", std::to_string(nk.k)},
        {"kw", std::to_string(nk.kw)},
        {"sh", std::to_string(nk.stride)},
        {"sw", std::to_string(nk.stride_w)},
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
    step.args = std::move(args);
    emit_pool_rows(w, e, step);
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
