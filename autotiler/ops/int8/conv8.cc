// The int8 conv kernel row: bk8_conv (any kh x kw, strides, padding per side, depthwise,
// grouped, fused max-pool, fused ReLU as the clamp) on tiles of output rows, output channels
// and input channels. A grouped conv's K_out tiles lie inside one group, each step a dense
// conv over that group's input channels. A K_in split keeps the tile's int32 sums in an L1
// acc buffer between its calls (the first starts from the bias, the last requantises; with
// a fused max-pool the last pools the whole conv tile's sums).
// The weights are packed at generate time as the steps read them: per K_out tile, per K_in
// tile, the piece bk8_conv_pack_weights makes for that call (HWC blocks of 4 output channels,
// or the one-channel row sets). A K_out tile's pieces follow each other, so a step's weights
// are one contiguous piece, a K_out tile's are <node>_WCO bytes per channel, and chunks of
// whole K_out tiles are ranges of them; without a K_in split and with K_out tiles of whole
// blocks of 4 this is the layer's own packing. The bias (int32) and the requantisation
// constants M[c] (int32) and n[c] (uint8) stay in L1.
#include <algorithm>
#include <cstring>

#include "bk/bk8.h"
#include "ops/conv_work.h"
#include "ops/int8/common8.h"
#include "ops/window.h"
#include "tiling/build.h"

namespace at::int8 {
namespace {

// Input channels one output channel reads (a dense conv: all; grouped: its group's; the
// per-call count of depthwise is its tile's channels, see conv_args).
int cin_g(const NodeKernel& nk) {
  return nk.depthwise ? 1 : nk.in.c / nk.group;
}
int cout_g(const NodeKernel& nk) {
  return nk.depthwise ? nk.out.c : nk.out.c / nk.group;
}
bool grouped(const NodeKernel& nk) {
  return !nk.depthwise && nk.group > 1;
}

// The kernel's arguments for cout output channels from cin input channels over conv rows
// [0, conv_rows) of in_rows input rows with the given virtual padding rows; depthwise: cin is
// the tile's input channels (cout / multiplier).
bk8_conv_args_t conv_args(const NodeKernel& nk, int cin, int cout, int in_rows, int conv_rows,
                          int pad_top, int pad_bottom, Scheme s, int cores, bool first = true,
                          bool last = true) {
  bk8_conv_args_t a;
  std::memset(&a, 0, sizeof a);
  a.cin = uint16_t(cin);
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
  a.first = first;
  a.last = last;
  a.pool_k = uint8_t(nk.pool_k);
  a.pool_stride = uint8_t(nk.pool_stride);
  a.nb_cores = uint8_t(cores);
  a.w_packed = 1;
  return a;
}

// The call over the whole map of cin -> cout channels: what the weights are packed for.
bk8_conv_args_t map_args(const NodeKernel& nk, int cin, int cout) {
  return conv_args(nk, cin, cout, nk.in.h, nk.conv_out.h, nk.pad, nk.pad_bottom, Scheme::kSpatial,
                   8);
}
int tile_cin(const NodeKernel& nk, int cout) {
  return nk.depthwise ? cout / (nk.out.c / nk.in.c) : cin_g(nk);
}
bk8_conv_args_t layer_args(const NodeKernel& nk) {
  return map_args(nk, tile_cin(nk, nk.out.c), nk.out.c);
}

// Packed weight bytes per output channel (the same for every channel and every tile).
int64_t wco(const NodeKernel& nk) {
  const bk8_conv_args_t a = layer_args(nk);
  return int64_t(bk8_conv_packed_weights_size(&a)) / nk.out.c;
}

// The packed bytes of one step's weights: on output channels, cn input channels each.
int64_t piece_bytes(const NodeKernel& nk, int on, int cn) {
  const bk8_conv_args_t a = map_args(nk, nk.depthwise ? tile_cin(nk, on) : cn, on);
  return bk8_conv_packed_weights_size(&a);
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

// A K_in split's call past the conv row: its fixed cycles (fork, re-layout set-up, the
// barrier) and cycles per output of the call on the slowest core (measured on gap8-emu:
// PULP-DroNet v2's 3x3/2 and 1x1/2 layers split over K_in).
constexpr double kSplitCall = 1000, kSplitOut = 6;

// K_in tile sizes worth trying for n input channels: all of them, then whole words of 4
// channels (the packed weights' unit) for each tile count, the last tile at least 2 channels
// (one channel would run the one-channel path, whose weights are laid out otherwise).
std::vector<int> kin_sizes(int n) {
  std::vector<int> v = {n};
  for (int c = 2; c <= n; ++c) {
    const int t = (ceil_div(n, c) + 3) / 4 * 4;
    if (t >= n || t == v.back() || n % t == 1) continue;
    v.push_back(t);
  }
  return v;
}

class Conv8 final : public OpDef {
 public:
  Conv8() : OpDef(OpKind::kConv) {
    int8_row = true;
    prologues = op_def(OpKind::kConv).prologues;
    // The clamp takes a Clip too (the int8 fusion, tiling/fuse8.h, moves Clip nodes here).
    epilogues = {OpKind::kRelu, OpKind::kClip, OpKind::kMaxPool};
    has_weights = true;
    // Packed, a K_out tile's weights follow the previous tile's (<node>_WCO bytes a
    // channel): chunks of whole K_out tiles are ranges of them.
    streams_weights = true;
  }

  void fuse(const Op& op, NodeKernel* nk) const override {
    set_window(op, nk);
    nk->group = op.group;
  }

  bool check_kernel(const Graph&, const Node& nd, NodeKernel* nk, std::string* why) const override {
    if (!nd.weights || nd.weights->scale.empty())
      return fail(why, "an int8 conv needs weights with per-channel scales");
    const Op& op = *body_op(nd);
    if (op.group < 1 || nk->in.c % op.group || nk->out.c % op.group)
      return fail(why, "op 'conv' with group " + std::to_string(op.group) +
                           " that does not divide its channels");
    nk->group = op.group;
    nk->depthwise = op.group != 1 && op.group == nk->in.c;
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
    nk->macs = nk->conv_out.elems() * (nk->depthwise ? 1 : cin_g(*nk)) * nk->k * nk->kw;
    const bk8_conv_args_t a = layer_args(*nk);
    if (bk8_conv_packed_weights_size(&a) % uint32_t(nk->out.c) != 0)
      return fail(why, "internal: packed conv weights are not whole channels");
    return true;
  }

  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    const int cout = nk.out.c, m = nk.depthwise ? cout / nk.in.c : 1, cog = cout_g(nk);
    // K_out tiles: grouped, inside one group (its channels' divisors); depthwise, whole groups
    // of the multiplier (the tile reads its own input channels); else whole blocks of 4
    // channels (the 4x4 steps), and when the channels are no multiple of 4, the tiles of each
    // count rounded up to one (the last tile takes the rest).
    std::vector<int> kouts;
    if (grouped(nk)) {
      for (int ko = cog; ko >= 1; --ko)
        if (cog % ko == 0) kouts.push_back(ko);
    } else {
      for (int ko : tile_sizes(cout))
        if (ko == cout || (row_path(nk) ? ko % m == 0 : ko % 4 == 0)) kouts.push_back(ko);
      if (!row_path(nk) && cout % 4)
        for (int n = 2; n <= cout; ++n) {
          const int ko = (ceil_div(cout, n) + 3) / 4 * 4;
          if (ko < cout && std::find(kouts.begin(), kouts.end(), ko) == kouts.end())
            kouts.push_back(ko);
        }
      std::sort(kouts.rbegin(), kouts.rend());
    }
    const std::vector<int> kins =
        row_path(nk) ? std::vector<int>{nk.depthwise ? nk.in.c : 1} : kin_sizes(cin_g(nk));
    std::vector<Tiling> v;
    for (Tiling t : row_channel_tilings(nk, false)) {
      if (t.kout_tile != cout) continue;  // one of each (scheme, rows)
      if (nk.pool_k && t.h_tile != nk.out.h && t.scheme == Scheme::kFeature) continue;
      for (int ko : kouts)
        for (int ki : kins) {
          t.kout_tile = ko;
          t.kin_tile = ki;
          t.wmode = WeightsMode::kNone;
          v.push_back(t);
          // Split over K_in with one K_out tile and several row tiles: all the weights in L1
          // (fetched once), or a step's piece at a time (less L1).
          if (ki != kins.front() && ko == cout && t.h_tile < nk.out.h) {
            t.wmode = WeightsMode::kPerStep;
            v.push_back(t);
          }
        }
    }
    return v;
  }

  // The compute of one step's call on its slowest core; nk is the step's view (a grouped
  // conv: a dense conv over one group's input channels). A call of a K_in split runs the
  // path on its conv tile unpooled, its sums kept in acc; with a fused pool the last call
  // then pools them (bk8_conv's pool_finish, costed as the Fixed16 split's finish, a
  // feature past the row: a middle step's share of it).
  static double compute(const NodeKernel& nk, const CostTable& tab, const StepWork& st,
                        ComputeFeatures* f) {
    const int cores = st.cores;
    const bool split = !nk.depthwise && st.kin_n != nk.in.c;
    const bool pooled = nk.pool_k && !split;
    const int64_t wc = nk.conv_out.w;
    int64_t outs_core, pooled_core = 0;
    if (st.scheme == Scheme::kFeature) {
      outs_core = ceil_div(st.kout_n, cores) * int64_t(st.conv_rows) * wc;
      if (pooled) pooled_core = ceil_div(st.kout_n, cores) * int64_t(st.out_rows) * nk.out.w;
    } else {
      outs_core = int64_t(st.kout_n) * ceil_div(st.conv_rows, cores) * wc;
      if (pooled) pooled_core = int64_t(st.kout_n) * ceil_div(st.out_rows, cores) * nk.out.w;
    }
    // The input channels the call re-lays out: its K_in tile, depthwise its own channels.
    const int64_t kin = nk.depthwise ? tile_cin(nk, st.kout_n) : st.kin_n;
    const int64_t taps = (nk.depthwise ? 1 : st.kin_n) * nk.taps();
    *f = ComputeFeatures{};
    f->v[0] = 1;
    f->v[1] = double(outs_core) * double(taps);
    f->v[2] = double(outs_core);
    f->v[3] = double(kin * st.in_rows * nk.in.w) / cores;
    f->v[4] = double(pooled_core);
    if (split && nk.pool_k) {
      ConvCall last;
      last.cout = st.kout_n;
      last.out_h = st.conv_rows;
      last.out_w = nk.conv_out.w;
      last.pool_k = nk.pool_k;
      last.pool_stride = nk.pool_stride;
      last.first = false;
      last.cores = cores;
      f->v[kConvRowFeatures] = pool_finish_reads(last) / double(ceil_div(nk.in.c, st.kin_n));
    }
    // A split's calls run the general loop of 4x4 steps (start sums from acc, end sums to
    // it; not the tight loop from the bias that requantises): per call and per output of the
    // call, features past the row, costed by the row "int8 conv split".
    if (split) {
      f->v[5] = 1;
      f->v[6] = double(outs_core);
    }
    const std::vector<double> c = cost_row8(tab, row_name(nk), defaults(nk));
    const std::vector<double> sc = cost_row8(tab, "int8 conv split", {kSplitCall, kSplitOut});
    return dot(c.data(), 5, *f) + sc[0] * f->v[5] + sc[1] * f->v[6] + pool_finish_cycles(tab, *f);
  }

  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    // K_in: one group's input channels (depthwise: every input channel, one call each).
    const int cout = nk.out.c, cig = cin_g(nk), kext = nk.depthwise ? nk.in.c : cig;
    if (t->h_tile < 1 || t->h_tile > nk.out.h || t->kout_tile < 1 || t->kout_tile > cout)
      return false;
    if (nk.depthwise || t->kin_tile < 1 || t->kin_tile > kext) t->kin_tile = kext;
    if (grouped(nk) && cout_g(nk) % t->kout_tile) return false;
    t->n_h = ceil_div(nk.out.h, t->h_tile);
    t->n_kin = ceil_div(kext, t->kin_tile);
    t->n_kout = ceil_div(cout, t->kout_tile);
    if (t->scheme == Scheme::kFeature && t->n_h != 1) return false;
    if (t->n_kin > 1 && (row_path(nk) || t->kin_tile % 4)) return false;
    // The whole input once: a dense conv's steps all read it, depthwise one tile's channels.
    t->in_resident =
        t->n_h == 1 && t->n_kin == 1 && (t->n_kout == 1 || (!nk.depthwise && !grouped(nk)));
    // A step's piece at a time when the candidate asks for it (one K_out tile, several row
    // tiles: all the weights would fit the rule below, fetched once but held whole).
    const bool step_w = t->wmode == WeightsMode::kPerStep && t->n_kin > 1;
    t->wmode = step_w ? WeightsMode::kPerStep : conv_weights_mode(*t);
    int in_rows, conv_rows;
    max_rows(nk, t->h_tile, t->n_h, &in_rows, &conv_rows);
    const int64_t per_co = wco(nk);
    const int kin = nk.depthwise ? tile_cin(nk, t->kout_tile) : t->kin_tile;
    add_buffer(t, "in", "input tile [cin][rows][w] (bytes)", int64_t(kin) * in_rows * nk.in.w,
               t->in_resident ? 1 : 2);
    t->buffers.back().ctype = ctype(nk.in_unsigned);
    // The K_in tiles' packed bytes per output channel: every tile's pieces must add up to
    // the layer's (param_bytes), the last K_in tile's piece possibly smaller.
    const std::vector<Part> kparts = parts(kext, t->kin_tile);
    for (const Part& po : parts(cout, t->kout_tile)) {
      int64_t sum = 0;
      for (const Part& pi : kparts) sum += pi.count * piece_bytes(nk, po.size, pi.size);
      if (sum != po.size * per_co) return false;
    }
    if (t->wmode == WeightsMode::kResident)
      add_buffer(t, "w", "weights, all of them, packed for bk8_conv (int8)", cout * per_co, 1);
    else if (t->wmode == WeightsMode::kPerKout)
      add_buffer(t, "w", "weights of a K_out tile, packed for bk8_conv (int8)",
                 t->kout_tile * per_co, 2);
    else
      add_buffer(t, "w", "weights of a step (K_out tile, K_in tile), packed for bk8_conv (int8)",
                 piece_bytes(nk, t->kout_tile, t->kin_tile), 2);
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
    // The kernel's scratch and the K_in split's sums for the largest call: the first, a
    // middle and the last K_in tile of every row tile and K_out tile size.
    uint32_t scratch = 0, acc = 0;
    std::vector<int> js = {0};
    if (t->n_kin > 2) js.push_back(1);
    if (t->n_kin > 1) js.push_back(t->n_kin - 1);
    for (int i = 0; i < t->n_h; ++i) {
      const RowSpan r = row_span(nk, i * t->h_tile, std::min(nk.out.h, (i + 1) * t->h_tile));
      for (int on : {t->kout_tile, cout - (t->n_kout - 1) * t->kout_tile})
        for (int j : js) {
          const int cn =
              nk.depthwise ? tile_cin(nk, on) : std::min(t->kin_tile, cig - j * t->kin_tile);
          const bk8_conv_args_t a =
              conv_args(nk, cn, on, r.in_rows, r.conv_rows, r.pad_top, r.pad_bottom, t->scheme,
                        t->cores, j == 0, j == t->n_kin - 1);
          scratch = std::max(scratch, bk8_conv_buffer_size(&a));
          acc = std::max(acc, bk8_conv_acc_size(&a));
        }
    }
    if (acc) {
      add_buffer(t, "acc", "int32 partial sums of the K_in split [kout][conv rows][w]", acc, 1);
      t->buffers.back().ctype = "int32_t";
    }
    t->scratch = scratch;
    add_buffer(t, "scratch", "bk8_conv's scratch: the tile re-laid out", scratch, 1);
    // A grouped conv's steps as dense convs over one group's input channels.
    NodeKernel view = nk;
    view.in.c = kext;
    cost_steps(view, tab, false, compute, t, true);
    return true;
  }

  // A K_in split only when no tiling of whole input channels fits: on PULP-DroNet v2 the
  // rows predict splits of its 3x3/2 layers 30 to 50% low, and they ran slower than whole.
  bool fallback(const Tiling& t) const override { return t.n_kin > 1; }

  std::string label(const Tiling& t) const override {
    return tiles("h", t.h_tile, t.n_h) + (t.n_kin > 1 ? tiles("kin", t.kin_tile, t.n_kin) : "") +
           tiles("kout", t.kout_tile, t.n_kout) + " w=" + to_string(t.wmode);
  }

  std::vector<double*> cost_row(CostTable* tab, const NodeKernel& nk) const override {
    return cost_row8_ptrs(tab, row_name(nk), defaults(nk));
  }

  int64_t param_bytes(const NodeKernel& nk, bool bias) const override {
    if (bias) return int64_t(nk.out.c) * 4;
    const bk8_conv_args_t a = layer_args(nk);
    return bk8_conv_packed_weights_size(&a);
  }

  // The layout without a tiling: K_out tiles of one group (the whole layer when dense).
  bool pack_params(const NodeKernel& nk, const std::vector<int8_t>& w,
                   const std::vector<int32_t>& b, std::vector<uint8_t>* wb,
                   std::vector<uint8_t>* bb) const override {
    Tiling t;
    t.kout_tile = cout_g(nk);
    t.kin_tile = nk.depthwise ? nk.in.c : cin_g(nk);
    return pack_tiled_params(nk, t, w, b, wb, bb);
  }

  // Per K_out tile a, per K_in tile j, the weights w[o0 .. o0 + on][c0 .. c0 + cn][kh][kw]
  // (c0 within the group) packed for the step's call.
  bool pack_tiled_params(const NodeKernel& nk, const Tiling& t, const std::vector<int8_t>& w,
                         const std::vector<int32_t>& b, std::vector<uint8_t>* wb,
                         std::vector<uint8_t>* bb) const override {
    const int cout = nk.out.c, cig = cin_g(nk), kext = nk.depthwise ? nk.in.c : cig;
    const int64_t kk = nk.taps();
    if (int64_t(w.size()) != int64_t(cout) * cig * kk) return false;
    if (t.kout_tile < 1 || t.kin_tile < 1 || (grouped(nk) && cout_g(nk) % t.kout_tile))
      return false;
    wb->clear();
    std::vector<int8_t> sub;
    std::vector<uint32_t> words;
    for (int o0 = 0; o0 < cout; o0 += t.kout_tile) {
      const int on = std::min(t.kout_tile, cout - o0);
      for (int c0 = 0; c0 < kext; c0 += t.kin_tile) {
        const int cn = nk.depthwise ? cig : std::min(t.kin_tile, kext - c0);
        sub.clear();
        for (int o = o0; o < o0 + on; ++o)
          for (int c = c0; c < c0 + cn; ++c)
            for (int64_t k = 0; k < kk; ++k)
              sub.push_back(w[size_t((int64_t(o) * cig + c) * kk + k)]);
        const bk8_conv_args_t a = map_args(nk, nk.depthwise ? tile_cin(nk, on) : cn, on);
        const uint32_t bytes = bk8_conv_packed_weights_size(&a);
        words.assign((bytes + 3) / 4, 0);
        if (bk8_conv_pack_weights(&a, sub.data(), reinterpret_cast<int8_t*>(words.data())) != BK_OK)
          return false;
        const uint8_t* p = reinterpret_cast<const uint8_t*>(words.data());
        wb->insert(wb->end(), p, p + bytes);
        if (nk.depthwise) break;
      }
    }
    if (int64_t(wb->size()) != param_bytes(nk, false)) return false;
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
    const bool split = t.n_kin > 1, grp = grouped(nk);
    const bk8_conv_args_t la = layer_args(nk);
    w.comment(e.title +
              strf("\nTiling: %s (%s), %lld bytes of L1; bk8_conv's %s path.", e.label.c_str(),
                   t.scheme == Scheme::kFeature ? "output channels over the cores"
                                                : "output rows over the cores",
                   static_cast<long long>(t.l1_bytes), row_path(nk) ? "row" : "HWC") +
              (split ? "\nSteps: K_out tile a, row tile t, K_in tile j (innermost); s = (a * NH + "
                       "t) * NKIN + j."
                     : "\nSteps: K_out tile a, row tile t (innermost); s = a * NH + t.") +
              (grp ? "\nGroups: K_out tile a lies in group g = a * KOUT_T / COUT_G, whose input "
                     "channels\nit reads: a dense conv per step."
                   : ""));
    define(w, P, "CIN", nk.in.c, "input channels");
    define(w, P, "H", nk.in.h, "input rows");
    define(w, P, "W", nk.in.w, "input columns");
    define(w, P, "COUT", nk.out.c, "output channels");
    define(w, P, "HO", nk.out.h, "output rows");
    define(w, P, "WO", nk.out.w, "output columns");
    define(w, P, "WC", nk.conv_out.w, "conv output columns (before pooling)");
    define(w, P, "WCO", wco(nk), "packed weight bytes per output channel");
    if (nk.depthwise) define(w, P, "MULT", nk.out.c / nk.in.c, "depthwise channel multiplier");
    if (grp) {
      define(w, P, "CIN_G", cin_g(nk), "input channels of a group");
      define(w, P, "COUT_G", cout_g(nk), "output channels of a group");
    }
    if (split) {
      define(w, P, "KIN_T", t.kin_tile, "input channels per K_in tile");
      define(w, P, "NKIN", t.n_kin, "K_in tiles");
      define(w, P, "WKIN", piece_bytes(nk, 1, t.kin_tile),
             "packed weight bytes per output channel of a whole K_in tile");
    }
    define(w, P, "KOUT_T", t.kout_tile, "output channels per K_out tile");
    define(w, P, "NKOUT", t.n_kout, "K_out tiles");
    define(w, P, "NH", t.n_h, "row tiles");
    define(w, P, "STEPS", t.steps(), split ? "NKOUT * NH * NKIN" : "NKOUT * NH");
    define(w, P, "L1_BYTES", t.l1_bytes, "L1 block of this node");
    w.blank();
    emit_requant_arrays(w, p, channel_multipliers(e.nd, nk, nk.out.c));
    w.blank();
    emit_rows_table(w, e);
    w.blank();
    // The step's input channels [c0, c0 + cn).
    const std::string group0 =
        grp ? strf("(a * %s_KOUT_T / %s_COUT_G) * %s_CIN_G", Pc, Pc, Pc) : "";
    const std::string cext = grp ? P + "_CIN_G" : P + "_CIN";
    if (nk.depthwise) {
      emit_fetch_rows8(
          w, e,
          "Starts the DMA of step s's input tile (the input channels of K_out tile a, rows of\n"
          "row tile t).",
          {strf("const int c0 = (s / %s_NH) * %s_KOUT_T / %s_MULT;", Pc, Pc, Pc),
           strf("const int cn = net_min(%s_KOUT_T, %s_COUT - (s / %s_NH) * %s_KOUT_T) / %s_MULT;",
                Pc, Pc, Pc, Pc, Pc),
           strf("const net_rows_t* r = &%s_rows[s %% %s_NH];", p.c_str(), Pc)});
    } else if (split) {
      std::vector<std::string> head;
      if (grp) head.push_back(strf("const int a = s / (%s_NH * %s_NKIN);", Pc, Pc));
      head.push_back(strf("const int j = s %% %s_NKIN;", Pc));
      head.push_back(
          strf("const int c0 = %sj * %s_KIN_T;", grp ? (group0 + " + ").c_str() : "", Pc));
      head.push_back(
          strf("const int cn = net_min(%s_KIN_T, %s - j * %s_KIN_T);", Pc, cext.c_str(), Pc));
      head.push_back(
          strf("const net_rows_t* r = &%s_rows[(s / %s_NKIN) %% %s_NH];", p.c_str(), Pc, Pc));
      emit_fetch_rows8(w, e,
                       std::string("Starts the DMA of step s's input tile (K_in tile j") +
                           (grp ? " of the group's input channels" : "") + ", rows of row tile t).",
                       head);
    } else if (grp) {
      emit_fetch_rows8(w, e,
                       "Starts the DMA of step s's input tile (the input channels of K_out tile "
                       "a's group, rows\n"
                       "of row tile t).",
                       {strf("const int a = s / %s_NH;", Pc), "const int c0 = " + group0 + ";",
                        strf("const int cn = %s_CIN_G;", Pc),
                        strf("const net_rows_t* r = &%s_rows[s %% %s_NH];", p.c_str(), Pc)});
    } else {
      emit_fetch_rows8(
          w, e, "Starts the DMA of step s's input tile (every input channel, rows of row tile t).",
          {"const int c0 = 0;", strf("const int cn = %s_CIN;", Pc),
           strf("const net_rows_t* r = &%s_rows[s %% %s_NH];", p.c_str(), Pc)});
    }
    // Weight streaming (memory planner): the chunk slot in L2 that holds these channels.
    const bool chunked = weights_chunked(e.mp, e.n);
    const int ch = chunked ? e.mp.stream[size_t(e.n)].out_channels_per_chunk : 0;
    auto weights_at = [&](const char* o0, const std::string& rest) {
      return chunked ? strf("(const int8_t*)net_chunk(%s / %d) + (int32_t)(%s %% %d) * %s_WCO%s",
                            o0, ch, o0, ch, Pc, rest.c_str())
                     : strf("w + (int32_t)%s * %s_WCO%s", o0, Pc, rest.c_str());
    };
    if (t.wmode == WeightsMode::kPerKout) {
      w.comment("Starts the DMA of K_out tile a's packed weights (contiguous in L2).");
      w.open_scope(e.api.fetch_head(p + "_fetch_w", "const int8_t* w, int8_t* dst, int a"));
      w.line(strf("const int c0 = a * %s_KOUT_T;", Pc));
      w.line(strf("const int cn = net_min(%s_KOUT_T, %s_COUT - c0);", Pc, Pc));
      if (chunked) w.line("(void)w; /* streamed in chunks: see net_chunk */");
      e.api.fetch_return(w,
                         {true, "dst", weights_at("c0", ""), strf("(uint32_t)(cn * %s_WCO)", Pc)});
      w.close_scope();
      w.blank();
    } else if (t.wmode == WeightsMode::kPerStep) {
      w.comment(
          "Starts the DMA of step s's packed weights: K_out tile a's piece of K_in tile j, one\n"
          "contiguous piece in L2 (K_out tile a's pieces follow each other, WKIN bytes a channel\n"
          "for a whole K_in tile).");
      w.open_scope(e.api.fetch_head(p + "_fetch_w", "const int8_t* w, int8_t* dst, int s"));
      w.line(strf("const int o0 = (s / (%s_NH * %s_NKIN)) * %s_KOUT_T;", Pc, Pc, Pc));
      w.line(strf("const int on = net_min(%s_KOUT_T, %s_COUT - o0);", Pc, Pc));
      w.line(strf("const int j = s %% %s_NKIN;", Pc));
      w.line(
          strf("const int32_t wk = j + 1 < %s_NKIN ? %s_WKIN : %s_WCO - (%s_NKIN - 1) * %s_WKIN;",
               Pc, Pc, Pc, Pc, Pc));
      if (chunked) w.line("(void)w; /* streamed in chunks: see net_chunk */");
      e.api.fetch_return(w,
                         {true, "dst", weights_at("o0", strf(" + (int32_t)on * %s_WKIN * j", Pc)),
                          "(uint32_t)(on * wk)"});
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
    emit_kout_row_loops(w, e);
    // o: the output tile (a, t); s: the step.
    const char* o = split ? "o" : "s";
    w.line(strf(split ? "const int o = a * %s_NH + t; /* output tile */"
                      : "const int s = a * %s_NH + t; /* step */",
                Pc));
    w.line(
        strf("%s* const y = %s;", ctype(nk.out_unsigned), l1(t, "out", strf("%s & 1", o)).c_str()));
    w.line(net_wait(e, strf("out_dma[%s & 1]", o), strf("if (out_busy[%s & 1]) ", o)));
    if (split) {
      w.open_scope(strf("for (int j = 0; j < %s_NKIN; j++)", Pc));
      w.comment("K_in tiles: the sums of input channels [j * KIN_T, +cn) in l1_acc between calls");
      w.line(strf("const int s = o * %s_NKIN + j; /* step */", Pc));
      w.line(strf("const int cn = net_min(%s_KIN_T, %s - j * %s_KIN_T);", Pc, cext.c_str(), Pc));
    }
    emit_step_fetches(w, e);
    const std::string jw = split ? strf(" + (int32_t)on * %s_WKIN * j", Pc) : "";
    std::string wexpr;
    if (t.wmode == WeightsMode::kResident)
      wexpr = strf("l1_w + (int32_t)o0 * %s_WCO", Pc) + jw;
    else if (t.wmode == WeightsMode::kPerKout)
      wexpr = "l1_w[a & 1]" + jw;
    else
      wexpr = "l1_w[s & 1]";
    std::string cin_arg = P + "_CIN";
    if (nk.depthwise)
      cin_arg = "(uint16_t)(on / " + P + "_MULT)";
    else if (split)
      cin_arg = "(uint16_t)cn";
    else if (grp)
      cin_arg = P + "_CIN_G";
    const bool feature = t.scheme == Scheme::kFeature;
    std::vector<BkArg> args = {
        {"in", l1(t, "in", "s & 1")},
        {"w", wexpr},
        {"bias", nk.has_bias ? "l1_bias + o0" : "NULL"},
        {"q.m", "l1_m + o0"},
        {"q.n", "l1_n + o0"},
        {"q.lo", std::to_string(nk.lo)},
        {"q.hi", std::to_string(nk.hi)},
        {"out", "y"},
        {"scratch", t.buffer("scratch") ? "l1_scratch" : "NULL"},
        {"cin", cin_arg},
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
        {"first", split ? "(uint8_t)(j == 0)" : "1"},
        {"last", split ? strf("(uint8_t)(j == %s_NKIN - 1)", Pc) : "1"},
        {"pool_k", std::to_string(nk.pool_k)},
        {"pool_stride", std::to_string(nk.pool_stride)},
        {"nb_cores", "NET_CORES"},
        {"w_packed", "1"},
    };
    if (t.buffer("acc")) args.insert(args.begin() + 8, BkArg{"acc", "l1_acc"});
    emit_bk_call(w, "bk8_conv", args);
    if (split) w.close_scope();
    w.comment("Output tile (a, t) back to L2.");
    emit_out_tile8(w, e, o, "o0", "on");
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
