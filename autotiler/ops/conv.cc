// conv: a 2D convolution (kernel kh x kw, strides, padding per side, groups: dense, grouped
// or depthwise), with set_bias in its prologue (the bias as the accumulators' initial value)
// and relu and max_pool fused as its epilogue; bk_conv_q16 (square, symmetric, dense only).
// The set_bias row is here too: it exists only as a conv's prologue.
#include <Eigen/Dense>
#include <algorithm>
#include <climits>

#include "bk/bk.h"
#include "codegen/bk_call.h"
#include "codegen/node_emit.h"
#include "ops/common.h"
#include "ops/conv_work.h"
#include "ops/op.h"
#include "ops/window.h"
#include "ref/int8_ctx.h"
#include "ref/ops.h"
#include "tiling/build.h"

namespace at {
namespace {

class ConvOp final : public OpDef {
 public:
  ConvOp() : OpDef(OpKind::kConv) {
    attrs = {attr_pair("k", &Op::kh, &Op::kw, true, 1),
             attr_pair("stride", &Op::sh, &Op::sw, false, 1, true), attr_pads(),
             attr_int("group", &Op::group, false, 1, true), attr_int("out", &Op::out, true, 1)};
    attrs_hint = "k, ...";
    prologues = {OpKind::kSetBias};
    epilogues = {OpKind::kRelu, OpKind::kMaxPool};
    has_weights = true;
    convolution = true;
    streams_weights = true;
    codegen = true;
  }

  // ---- graph file and shapes

  std::string check_attrs(const Op& op, const char** key) const override {
    return check_window_pads(op, key);
  }

  bool infer(const Op& op, ShapeCtx& c, Shape* sp) const override {
    Shape& s = *sp;
    int oh = 0, ow = 0;
    if (!window_out(op, c, s, "kernel", &oh, &ow)) return false;
    const int cout = c.ns.cout;
    if (s.c % op.group != 0 || cout % op.group != 0)
      return c.d->error(op.loc, "group " + num(op.group) + " must divide the input channels (" +
                                    num(s.c) + ") and the output channels (" + num(cout) + ")");
    const int cin_g = s.c / op.group;
    const int64_t wcount = sat_mul(sat_mul(sat_mul(cout, cin_g), op.kh), op.kw);
    if (!check_bytes(c.d, c.n.weights->src.loc, "the weights", wcount,
                     num(cout) + "x" + num(cin_g) + "x" + num(op.kh) + "x" + num(op.kw)))
      return false;
    c.n.weights->count = wcount;
    s = Shape{cout, oh, ow};
    return check_bytes(c.d, op.loc, "the conv output", sat_elems(s), to_string(s));
  }

  // Per element of the conv's own output, before a pooling epilogue.
  int64_t macs(const Op& op, const Shape& in, const Shape& out) const override {
    return int64_t(out.c) * op.out_h(in.h) * op.out_w(in.w) * (in.c / op.group) * op.kh * op.kw;
  }

  std::string word(const Op& op) const override {
    std::string s = "conv" + kernel_text(op);
    if (op.sh != 1 || op.sw != 1) s += "/" + stride_text(op);
    if (padded(op)) s += "p" + pad_text(op);
    if (op.group != 1) s += "g" + std::to_string(op.group);
    return s;
  }

  std::string note(const Op& op) const override {
    if (op.square() && op.group == 1)
      return strf(" %dx%d/%d pad %d", op.kh, op.kh, op.sh, op.pad_top);
    return window_note(op) + (op.group != 1 ? strf(" group %d", op.group) : "");
  }

  // ---- reference

  void reference(const Op& op, const RefCtx& c, std::vector<int16_t>* cur,
                 Shape* s) const override {
    ref::ConvParams p;
    p.win = ref::window_of(op);
    p.group = op.group;
    p.shift = c.n.shift;
    p.mode = c.n.mode;
    const int16_t* bias = c.n.has(OpKind::kSetBias) ? c.bias.data() : nullptr;
    *cur = ref::conv(*cur, *s, c.weights.data(), bias, c.cout, p, s);
  }

  using Mat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  // Convolution as one matrix product per group: W_g [cout/g][cin/g*kh*kw] x im2col_g
  // [cin/g*kh*kw][oh*ow] (ONNX Conv: zero padding, weights [cout][cin/g][kh][kw]).
  void reference_float(const Op& op, const FloatCtx& c, std::vector<float>* cur,
                       Shape* sp) const override {
    const Shape is = *sp;
    const std::vector<float>& in = *cur;
    const int cout = c.cout, g = op.group;
    const int cin_g = is.c / g, cout_g = cout / g;
    const int64_t taps = int64_t(cin_g) * op.kh * op.kw;
    const int oh = op.out_h(is.h), ow = op.out_w(is.w);
    std::vector<float> result(size_t(int64_t(cout) * oh * ow));
    for (int gi = 0; gi < g; ++gi) {
      const Mat w =
          Eigen::Map<const Mat>(c.weights.data() + int64_t(gi) * cout_g * taps, cout_g, taps);
      Mat cols = Mat::Zero(taps, int64_t(oh) * ow);
      for (int cj = 0; cj < cin_g; ++cj) {
        const int ci = gi * cin_g + cj;
        for (int ky = 0; ky < op.kh; ++ky)
          for (int kx = 0; kx < op.kw; ++kx) {
            const int64_t row = (int64_t(cj) * op.kh + ky) * op.kw + kx;
            for (int oy = 0; oy < oh; ++oy) {
              const int iy = oy * op.sh - op.pad_top + ky;
              if (iy < 0 || iy >= is.h) continue;
              for (int ox = 0; ox < ow; ++ox) {
                const int ix = ox * op.sw - op.pad_left + kx;
                if (ix < 0 || ix >= is.w) continue;
                cols(row, int64_t(oy) * ow + ox) =
                    in[size_t((int64_t(ci) * is.h + iy) * is.w + ix)];
              }
            }
          }
      }
      Mat out = w * cols;
      if (c.n.has(OpKind::kSetBias) && !c.bias.empty())
        for (int co = 0; co < cout_g; ++co) out.row(co).array() += c.bias[size_t(gi * cout_g + co)];
      std::copy(out.data(), out.data() + out.size(),
                result.begin() + int64_t(gi) * cout_g * oh * ow);
    }
    *sp = Shape{cout, oh, ow};
    *cur = std::move(result);
  }

  // ---- the node kernel

  void fuse(const Op& op, NodeKernel* nk) const override {
    nk->k = op.kh;
    nk->stride = op.sh;
    nk->pad = op.pad_top;
  }

  bool check_kernel(const Graph&, const Node& nd, NodeKernel* nk, std::string* why) const override {
    if (!nd.weights) return fail(why, "conv without weights");
    const Op& op = *body_op(nd);
    if (!op.square() || op.group != 1)
      return fail(why, "op 'conv' with kernel " + kernel_text(op) + ", stride " + stride_text(op) +
                           ", pad " + pad_text(op) + ", group " + std::to_string(op.group) +
                           " is not supported by the GAP8 code generator yet (it takes square "
                           "kernels, one stride, symmetric padding and group 1)");
    for (const Op& e : nd.ops)
      if (e.kind == OpKind::kMaxPool && !plain_pool(e)) return fail(why, unsupported_pool(e));
    nk->conv_out.c = nk->out.c;
    nk->conv_out.h = (nk->in.h + 2 * nk->pad - nk->k) / nk->stride + 1;
    nk->conv_out.w = (nk->in.w + 2 * nk->pad - nk->k) / nk->stride + 1;
    if (nk->pool_k) {
      if (nk->pool_stride <= 0) return fail(why, "bad max_pool");
      if ((nk->conv_out.h - nk->pool_k) / nk->pool_stride + 1 != nk->out.h ||
          (nk->conv_out.w - nk->pool_k) / nk->pool_stride + 1 != nk->out.w)
        return fail(why, "output shape does not match conv + max_pool");
    } else if (nk->conv_out != nk->out) {
      return fail(why, "output shape does not match the conv");
    }
    nk->macs = nk->conv_out.elems() * nk->in.c * nk->k * nk->k;
    return true;
  }

  // bk_conv_q16's arguments: the C of a step of the node function (s, a, o, j, cn, on, r in
  // scope) and the values of the largest tile (in_rows, conv_rows) for bk_conv_buffer_size.
  static std::vector<BkArg> conv_args(const NodeKernel& nk, const Tiling& t, const std::string& P,
                                      int in_rows, int conv_rows) {
    const char* p = P.c_str();
    const std::string w = t.wmode == WeightsMode::kResident
                              ? strf("l1_w + (int32_t)j * %s_COUT * %s_KIN_T * %s_KK", p, p, p)
                          : t.wmode == WeightsMode::kPerKout ? "l1_w[a & 1]"
                                                             : "l1_w[s & 1]";
    const bool i32 = nk.mode == Mode::kInt32;
    const bool feature = t.scheme == Scheme::kFeature;
    return {
        {"in", l1(t, "in", "s & 1"), 0, true},
        {"w", w, 0, true},
        {"bias", nk.has_bias ? "l1_bias + o0" : "NULL", 0, true},
        {"out", "y", 0, true},
        {"acc", t.buffer("acc") ? "l1_acc" : "NULL", 0, true},
        {"scratch", t.buffer("scratch") ? "l1_scratch" : "NULL", 0, true},
        {"cin", "(uint16_t)cn", t.kin_tile},
        {"in_h", "r->in_rows", in_rows},
        {"in_w", P + "_W", nk.in.w},
        {"cout", "(uint16_t)on", t.kout_tile},
        {"out_h", "r->conv_rows", conv_rows},
        {"out_w", P + "_WC", nk.conv_out.w},
        {"k", std::to_string(nk.k), nk.k},
        {"stride", std::to_string(nk.stride), nk.stride},
        {"pad_top", "(uint8_t)r->pad_top", nk.pad},
        {"pad_bottom", "(uint8_t)r->pad_bottom", nk.pad},
        {"pad_left", std::to_string(nk.pad), nk.pad},
        {"pad_right", std::to_string(nk.pad), nk.pad},
        {"shift", std::to_string(nk.shift), nk.shift},
        {"mode", i32 ? "BK_MODE_INT32" : "BK_MODE_PER_INPUT_CHANNEL",
         i32 ? BK_MODE_INT32 : BK_MODE_PER_INPUT_CHANNEL},
        {"scheme", feature ? "BK_SCHEME_FEATURE" : "BK_SCHEME_SPATIAL",
         feature ? BK_SCHEME_FEATURE : BK_SCHEME_SPATIAL},
        {"first", "(uint8_t)(j == 0)", 1},
        {"last", "(uint8_t)(j == " + P + "_NKIN - 1)", t.n_kin == 1},
        {"relu", nk.relu ? "1" : "0", nk.relu},
        {"pool_k", std::to_string(nk.pool_k), nk.pool_k},
        {"pool_stride", std::to_string(nk.pool_stride), nk.pool_stride},
        {"nb_cores", "NET_CORES", t.cores},
    };
  }

  static const std::vector<BkField<bk_conv_args_t>>& conv_fields() {
    using S = bk_conv_args_t;
    static const std::vector<BkField<S>> fields = {
        AT_BK_FIELD(S, cin),        AT_BK_FIELD(S, in_h),        AT_BK_FIELD(S, in_w),
        AT_BK_FIELD(S, cout),       AT_BK_FIELD(S, out_h),       AT_BK_FIELD(S, out_w),
        AT_BK_FIELD(S, k),          AT_BK_FIELD(S, stride),      AT_BK_FIELD(S, pad_top),
        AT_BK_FIELD(S, pad_bottom), AT_BK_FIELD(S, pad_left),    AT_BK_FIELD(S, pad_right),
        AT_BK_FIELD(S, shift),      AT_BK_FIELD(S, mode),        AT_BK_FIELD(S, scheme),
        AT_BK_FIELD(S, first),      AT_BK_FIELD(S, last),        AT_BK_FIELD(S, relu),
        AT_BK_FIELD(S, pool_k),     AT_BK_FIELD(S, pool_stride), AT_BK_FIELD(S, nb_cores),
    };
    return fields;
  }

  static uint32_t bk_conv_buffer_size_of(const std::vector<BkArg>& args) {
    return bk_buffer_size(args, conv_fields(), bk_conv_buffer_size);
  }

  // acc's bytes (bk_conv_acc_size): the int32 sums of a K_in split, or with a fused pool in
  // per_input_channel mode the int16 state of the tile's conv rows.
  static uint32_t bk_conv_acc_size_of(const std::vector<BkArg>& args) {
    return bk_buffer_size(args, conv_fields(), bk_conv_acc_size);
  }

  // The kernel library's path for the node's calls (bk_conv_path), asked of the library on
  // the arguments of a whole-layer call: the path depends on the layer's shape, mode, shift
  // and pooling, not on its tiling (the one-channel paths need the whole sum in one call,
  // which a one-channel conv always is).
  static int conv_path(const NodeKernel& nk) {
    Tiling t;
    t.h_tile = nk.out.h;
    t.kin_tile = nk.in.c;
    t.kout_tile = nk.out.c;
    t.n_h = t.n_kin = t.n_kout = 1;
    using S = bk_conv_args_t;
    const S s = bk_struct(conv_args(nk, t, "", nk.in.h, nk.conv_out.h), conv_fields());
    return bk_conv_path(&s);
  }

  // The path's variant for the layer (conv_variant), from its whole-layer call.
  static int layer_variant(const NodeKernel& nk, int path) {
    ConvCall call;
    call.path = path;
    call.cin = nk.in.c;
    call.k = nk.k;
    call.stride = nk.stride;
    call.pool_k = nk.pool_k;
    return conv_variant(call);
  }

  // Compute cycles of one fork on a tile (the slowest core, the fork included); *f gets the
  // fork's counts (ops/conv_work.h). A row tile of several is taken as a middle one (its
  // receptive field whole, no padding rows); K_in tiles of several are partial sums.
  // A pooled K_in split runs the path of the unpooled tile (conv_work.h), its row too.
  static double conv_compute(const NodeKernel& nk, const CostTable& tab, const StepWork& st,
                             ComputeFeatures* f) {
    const bool split = st.kin_n != nk.in.c;
    NodeKernel unpooled = nk;
    if (split) unpooled.pool_k = unpooled.pool_stride = 0;
    const int path = conv_path(unpooled);
    const ConvCoef& c =
        conv_coef(tab, nk.k, nk.stride, path, layer_variant(unpooled, path), nk.mode);
    ConvCall call;
    call.path = path;
    call.cin = st.kin_n;
    call.in_h = st.in_rows;
    call.in_w = nk.in.w;
    call.cout = st.kout_n;
    call.out_h = st.conv_rows;
    call.out_w = nk.conv_out.w;
    call.k = nk.k;
    call.stride = nk.stride;
    const int pad_rows = st.in_rows == nk.in.h ? nk.pad : 0;
    call.pad_top = call.pad_bottom = pad_rows;
    call.pad_left = call.pad_right = nk.pad;
    call.pool_k = nk.pool_k;
    call.pool_stride = nk.pool_stride;
    call.feature = st.scheme == Scheme::kFeature;
    call.first = call.last = st.kin_n == nk.in.c;
    call.cores = st.cores;
    *f = conv_work(call);
    f->v[kConvRowFeatures - 1] = 1.0 / double(std::max<int64_t>(1, st.steps));
    // The finish runs on the last of a K_in tile's calls: a middle step's share of it.
    if (split) {
      ConvCall last = call;
      last.last = true;
      f->v[kConvRowFeatures] = pool_finish_reads(last) / double(ceil_div(nk.in.c, st.kin_n));
    }
    const double coef[kConvRowFeatures] = {c.fixed,       c.per_lane,   c.per_out,   c.per_out_cin,
                                           c.per_in,      c.per_pooled, c.per_w,     c.per_rem_lane,
                                           c.per_partial, c.per_call,   c.per_setup, c.per_node};
    return dot(coef, kConvRowFeatures, *f) + pool_finish_cycles(tab, *f);
  }

  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    return row_channel_tilings(nk, true);
  }

  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    const int64_t kk = int64_t(nk.k) * nk.k;
    const int cin = nk.in.c, cout = nk.out.c;
    if (t->h_tile < 1 || t->h_tile > nk.out.h || t->kin_tile < 1 || t->kin_tile > cin ||
        t->kout_tile < 1 || t->kout_tile > cout)
      return false;
    t->n_h = ceil_div(nk.out.h, t->h_tile);
    t->n_kin = ceil_div(cin, t->kin_tile);
    t->n_kout = ceil_div(cout, t->kout_tile);
    if (t->scheme == Scheme::kFeature && t->n_h != 1) return false;
    t->in_resident = t->n_h == 1 && t->n_kin == 1;
    t->wmode = conv_weights_mode(*t);
    int in_rows, conv_rows;
    max_rows(nk, t->h_tile, t->n_h, &in_rows, &conv_rows);
    add_buffer(t, "in", "input tile [kin][rows][w]", int64_t(t->kin_tile) * in_rows * nk.in.w * 2,
               t->in_resident ? 1 : 2);
    if (t->wmode == WeightsMode::kResident)
      add_buffer(t, "w", "weights, all of them, [kin tile][cout][kin][k][k]",
                 int64_t(cout) * cin * kk * 2, 1);
    else if (t->wmode == WeightsMode::kPerKout)
      add_buffer(t, "w", "weights of a K_out tile [kout][cin][k][k]",
                 int64_t(t->kout_tile) * cin * kk * 2, 2);
    else
      add_buffer(t, "w", "weights of a step [kout][kin][k][k]",
                 int64_t(t->kout_tile) * t->kin_tile * kk * 2, 2);
    if (nk.has_bias) add_buffer(t, "bias", "bias [cout]", int64_t(cout) * 2, 1);
    add_buffer(t, "out", "output tile [kout][rows][w]",
               int64_t(t->kout_tile) * t->h_tile * nk.out.w * 2, t->n_kout * t->n_h > 1 ? 2 : 1);
    // A K_in split keeps the state of the tile's conv rows in acc: int32 sums, or with a
    // fused pool in per_input_channel mode the int16 state (out holds pooled rows only).
    const int64_t acc = bk_conv_acc_size_of(conv_args(nk, *t, "", in_rows, conv_rows));
    if (acc > 0)
      add_buffer(t, "acc",
                 nk.mode == Mode::kInt32 ? "int32 partial sums [kout][conv rows][w]"
                                         : "int16 conv state before pooling [kout][conv rows][w]",
                 acc, 1);
    t->scratch = bk_conv_buffer_size_of(conv_args(nk, *t, "", in_rows, conv_rows));
    add_buffer(t, "scratch", "kernel scratch (bk_conv_buffer_size)", t->scratch, 1);
    cost_steps(nk, tab, false, conv_compute, t);
    return true;
  }

  std::string label(const Tiling& t) const override {
    return tiles("h", t.h_tile, t.n_h) + tiles("kin", t.kin_tile, t.n_kin) +
           tiles("kout", t.kout_tile, t.n_kout) + " w=" + to_string(t.wmode);
  }

  // One row per kernel size, stride, kernel path, its variant and mode; the general row of a
  // path, variant and mode has k = stride = 0.
  static std::vector<double*> conv_row(CostTable* tab, int k, int stride, int path, int variant,
                                       Mode mode) {
    ConvCoef* row = nullptr;
    for (ConvCoef& c : tab->conv)
      if (c.k == k && c.stride == stride && c.path == path && c.variant == variant &&
          c.mode == mode)
        row = &c;
    if (!row) {
      ConvCoef c;
      c.k = k;
      c.stride = stride;
      c.path = path;
      c.variant = variant;
      c.mode = mode;
      tab->conv.push_back(c);
      row = &tab->conv.back();
    }
    return {&row->fixed,       &row->per_lane,   &row->per_out,   &row->per_out_cin,
            &row->per_in,      &row->per_pooled, &row->per_w,     &row->per_rem_lane,
            &row->per_partial, &row->per_call,   &row->per_setup, &row->per_node};
  }

  std::vector<double*> cost_row(CostTable* tab, const NodeKernel& nk) const override {
    const int path = conv_path(nk);
    return conv_row(tab, nk.k, nk.stride, path, layer_variant(nk, path), nk.mode);
  }

  std::vector<double*> general_cost_row(CostTable* tab, const NodeKernel& nk) const override {
    const int path = conv_path(nk);
    return conv_row(tab, 0, 0, path, layer_variant(nk, path), nk.mode);
  }

  int64_t weight_rows(const Shape& out) const override { return out.c; }

  // ---- the node function

  void emit(CWriter& w, const NodeEmit& e) const override {
    const NodeKernel& nk = e.nk;
    const Tiling& t = e.t;
    const std::string& P = e.P;
    const std::string& p = e.p;
    w.comment(
        e.title +
        strf("\nTiling: %s (%s), %lld bytes of L1.", e.label.c_str(),
             t.scheme == Scheme::kFeature ? "output channels over the cores"
                                          : "output rows over the cores",
             static_cast<long long>(t.l1_bytes)) +
        "\nSteps: K_out tile a, row tile t, K_in tile j (innermost); s = (a * NH + t) * NKIN + j.");
    define(w, P, "CIN", nk.in.c, "input channels");
    define(w, P, "H", nk.in.h, "input rows");
    define(w, P, "W", nk.in.w, "input columns");
    define(w, P, "COUT", nk.out.c, "output channels");
    define(w, P, "HO", nk.out.h, "output rows");
    define(w, P, "WO", nk.out.w, "output columns");
    define(w, P, "WC", nk.conv_out.w, "conv output columns (before pooling)");
    define(w, P, "KK", int64_t(nk.k) * nk.k, "taps per filter");
    define(w, P, "KIN_T", t.kin_tile, "input channels per K_in tile");
    define(w, P, "NKIN", t.n_kin, "K_in tiles");
    define(w, P, "KOUT_T", t.kout_tile, "output channels per K_out tile");
    define(w, P, "NKOUT", t.n_kout, "K_out tiles");
    define(w, P, "NH", t.n_h, "row tiles");
    define(w, P, "STEPS", t.steps(), "NKOUT * NH * NKIN");
    define(w, P, "L1_BYTES", t.l1_bytes, "L1 block of this node");
    w.blank();
    emit_rows_table(w, e);
    w.blank();

    // Input tile fetch.
    emit_fetch_rows(
        w, e,
        strf("Starts the DMA of step s's input tile (K_in tile j, rows of row tile t)%s.",
             rows_contiguous(nk, t)
                 ? ""
                 : ": cn lines\nof in_rows * W pixels, H * W pixels apart in L2"),
        {strf("const int t = (s / %s_NKIN) %% %s_NH;", P.c_str(), P.c_str()),
         strf("const int c0 = (s %% %s_NKIN) * %s_KIN_T;", P.c_str(), P.c_str()),
         strf("const int cn = net_min(%s_KIN_T, %s_CIN - c0);", P.c_str(), P.c_str()),
         strf("const net_rows_t* r = &%s_rows[t];", p.c_str())});

    // Weights fetch.
    if (t.wmode == WeightsMode::kPerKout) {
      w.comment("Starts the DMA of K_out tile a's weights [kout][CIN][k][k] (contiguous in L2).");
      w.open_scope(e.api.fetch_head(p + "_fetch_w", "const int16_t* w, int16_t* dst, int a"));
      w.line(strf("const int c0 = a * %s_KOUT_T;", P.c_str()));
      w.line(strf("const int cn = net_min(%s_KOUT_T, %s_COUT - c0);", P.c_str(), P.c_str()));
      // Weight streaming (memory planner): the chunk slot in L2 that holds these channels.
      const bool chunked = weights_chunked(e.mp, e.n);
      if (chunked) w.line("(void)w; /* streamed in chunks: see net_chunk */");
      const std::string src =
          chunked ? chunk_weights_expr(e.mp, e.n, "c0",
                                       strf("%s_CIN * %s_KK", P.c_str(), P.c_str()), "")
                  : strf("w + (int32_t)c0 * %s_CIN * %s_KK", P.c_str(), P.c_str());
      e.api.fetch_return(
          w, {true, "dst", src, strf("(uint32_t)(cn * %s_CIN * %s_KK * 2)", P.c_str(), P.c_str())});
      w.close_scope();
      w.blank();
    } else if (t.wmode == WeightsMode::kPerStep) {
      w.comment(
          "Starts the DMA of step s's weights [kout][kin][k][k]: kout lines of kin * KK taps,\n"
          "CIN * KK taps apart in L2.");
      w.open_scope(e.api.fetch_head(p + "_fetch_w", "const int16_t* w, int16_t* dst, int s"));
      w.line(strf("const int o0 = (s / (%s_NH * %s_NKIN)) * %s_KOUT_T;", P.c_str(), P.c_str(),
                  P.c_str()));
      w.line(strf("const int on = net_min(%s_KOUT_T, %s_COUT - o0);", P.c_str(), P.c_str()));
      w.line(strf("const int c0 = (s %% %s_NKIN) * %s_KIN_T;", P.c_str(), P.c_str()));
      w.line(strf("const int cn = net_min(%s_KIN_T, %s_CIN - c0);", P.c_str(), P.c_str()));
      // Weight streaming (memory planner): the chunk slot in L2 that holds these channels.
      const bool chunked = weights_chunked(e.mp, e.n);
      if (chunked) w.line("(void)w; /* streamed in chunks: see net_chunk */");
      const std::string src =
          chunked
              ? chunk_weights_expr(e.mp, e.n, "o0", strf("%s_CIN * %s_KK", P.c_str(), P.c_str()),
                                   strf(" + c0 * %s_KK", P.c_str()))
              : strf("w + ((int32_t)o0 * %s_CIN + c0) * %s_KK", P.c_str(), P.c_str());
      e.api.fetch_return(
          w, {true, "dst", src, strf("(uint32_t)(on * cn * %s_KK * 2)", P.c_str()),
              strf("\n                          %s_CIN * %s_KK * 2", P.c_str(), P.c_str()),
              strf("(uint32_t)(cn * %s_KK * 2)", P.c_str())});
      w.close_scope();
      w.blank();
    }

    // The node function.
    const std::string& w_m = e.weights_macro();
    emit_node_fn_head(w, e);
    w.line(strf("const int16_t* w = (const int16_t*)(ctx->l2 + %s); /* weights [%d][%d][%d][%d] */",
                w_m.c_str(), nk.out.c, nk.in.c, nk.k, nk.k));
    if (nk.has_bias)
      w.line(strf("const int16_t* bias = (const int16_t*)(ctx->l2 + %s + %lld); /* bias [%d] */",
                  w_m.c_str(), static_cast<long long>(bias_in_buffer(e.mp, e.n)), nk.out.c));
    emit_out_and_l1(w, e);
    emit_step_state(w, e,
                    t.wmode != WeightsMode::kResident ? std::vector<std::string>{"in_dma", "w_dma"}
                                                      : std::vector<std::string>{"in_dma"},
                    "bk_conv_args_t");
    w.comment("Before the first step: bias, resident weights, the first input tile and weights.");
    if (nk.has_bias)
      e.api.dma_now(w, {true, "l1_bias", "bias", strf("%s_COUT * 2", P.c_str())}, "in_dma");
    if (t.wmode == WeightsMode::kResident) {
      if (t.n_kin == 1) {
        e.api.dma_now(w,
                      {true, "l1_w", "w",
                       strf("%s_COUT * %s_CIN * %s_KK * 2", P.c_str(), P.c_str(), P.c_str())},
                      "in_dma");
      } else {
        w.comment("All weights, rearranged per K_in tile j as [j][COUT][kin][k][k].");
        w.open_scope(strf("for (int j = 0; j < %s_NKIN; j++)", P.c_str()));
        w.line(strf("const int c0 = j * %s_KIN_T;", P.c_str()));
        w.line(strf("const int cn = net_min(%s_KIN_T, %s_CIN - c0);", P.c_str(), P.c_str()));
        e.api.dma_now(
            w,
            {true,
             strf("l1_w + (int32_t)j * %s_COUT * %s_KIN_T * %s_KK", P.c_str(), P.c_str(),
                  P.c_str()),
             strf("w + c0 * %s_KK", P.c_str()),
             strf("\n                                (uint32_t)(%s_COUT * cn * %s_KK * 2)",
                  P.c_str(), P.c_str()),
             strf("%s_CIN * %s_KK * 2", P.c_str(), P.c_str()),
             strf("\n                                (uint32_t)(cn * %s_KK * 2)", P.c_str())},
            "in_dma");
        w.close_scope();
      }
    } else {
      e.api.fetch_call(w, p + "_fetch_w", "w, l1_w[0], 0", "w_dma");
    }
    emit_kout_row_loops(w, e);
    w.line(strf("const int o = a * %s_NH + t; /* output tile */", P.c_str()));
    w.line(strf("int16_t* const y = %s;", l1(t, "out", "o & 1").c_str()));
    w.line(net_wait(e, "out_dma[o & 1]", "if (out_busy[o & 1]) "));
    w.open_scope(strf("for (int j = 0; j < %s_NKIN; j++)", P.c_str()));
    w.comment("K_in tiles: input channels [c0, c0 + cn)");
    if (!t.in_resident || t.wmode == WeightsMode::kPerStep)
      w.line(strf("const int s = o * %s_NKIN + j; /* step */", P.c_str()));
    w.line(strf("const int c0 = j * %s_KIN_T;", P.c_str()));
    w.line(strf("const int cn = net_min(%s_KIN_T, %s_CIN - c0);", P.c_str(), P.c_str()));
    emit_step_fetches(w, e);
    int in_rows, conv_rows;
    max_rows(nk, t.h_tile, t.n_h, &in_rows, &conv_rows);
    emit_bk_call(w, "bk_conv_q16", conv_args(nk, t, P, in_rows, conv_rows));
    w.close_scope();
    w.comment("Output tile (a, t) back to L2.");
    emit_out_tile(w, e, "o", "o0", "on");
    w.close_scope();
    w.close_scope();
    emit_drain_and_free(w, e, true);
  }

  bool nonnegative(const Op&, bool) const override { return false; }

  bool reference_int8(const Op& op, const Int8Ctx& c, std::vector<int32_t>* cur, Shape* s,
                      std::string* why) const override {
    if (!c.n.weights || c.n.weights->scale.empty()) {
      *why = "an int8 conv needs per-channel weight scales";
      return false;
    }
    const std::vector<quant::Multiplier> m =
        ref::int8::channel_multipliers(c, ref::int8::in_scale(op, c));
    *cur = ref::int8::conv(*cur, *s, c.weights.data(), c.bias.empty() ? nullptr : c.bias.data(),
                           c.cout, ref::window_of(op), op.group, m, ref::int8::out_clamp(c), s);
    return true;
  }
};

// set_bias: the conv's prologue; the conv starts from the bias (ref/ops.h, bk_conv_q16).
class SetBiasOp final : public OpDef {
 public:
  SetBiasOp() : OpDef(OpKind::kSetBias) {
    stages = kInPrologue;
    own_bias = true;
    needs_bias = true;
  }
  std::string word(const Op&) const override { return "bias"; }
  void fuse(const Op&, NodeKernel* nk) const override { nk->has_bias = true; }

  // The conv takes the node's bias as its accumulator's start.
  bool reference_int8(const Op&, const Int8Ctx&, std::vector<int32_t>*, Shape*,
                      std::string*) const override {
    return true;
  }
};

}  // namespace

AT_OP_ROW(Conv, ConvOp)
AT_OP_ROW(SetBias, SetBiasOp)

}  // namespace at
