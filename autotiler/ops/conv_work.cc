#include "ops/conv_work.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace at {
namespace {

// bk_conv_path()'s values (basic_kernels/src/conv_internal.h).
enum Path { kDirect = 0, kHwc = 1, kChw2 = 2, kP1x1 = 3, kC1 = 4 };

// The feature indices (conv_work.h).
enum F {
  kFixed,
  kLanes,
  kOuts,
  kOutsCin,
  kInLayout,
  kPooled,
  kWLayout,
  kRemLanes,
  kPartial,
  kCalls,
  kSetups,
  kNode,
  kFinish,
};

int64_t cdiv(int64_t a, int64_t b) {
  return (a + b - 1) / b;
}

// bk_split: core id's share [lo, hi) of n units.
void split(int64_t n, int id, int nc, int64_t* lo, int64_t* hi) {
  const int64_t base = n / nc, rem = n % nc;
  *lo = id * base + std::min<int64_t>(id, rem);
  *hi = *lo + base + (id < rem ? 1 : 0);
}

// Which core is the slowest when the shares differ in kind (a core with the partial block of
// channels, or with the pixels at row ends): rough cycles per count, the kernels' own
// figures (4x4 SIMD step: 32 MAC in 24 cycles; one-channel steps about twice that per MAC).
double weight(const ComputeFeatures& f) {
  static const double w[kMaxFeatures] = {0, 0.75, 4, 2, 1, 5, 1, 1.5, 3, 4, 40, 0};
  double s = 0;
  for (int i = 0; i < kMaxFeatures; ++i) s += w[i] * f.v[i];
  return s;
}

void add(ComputeFeatures* a, const ComputeFeatures& b, double n = 1) {
  for (int i = 0; i < kMaxFeatures; ++i) a->v[i] += n * b.v[i];
}

// ---- HWC (conv_hwc.c): int32, and one input channel in per_input_channel

struct HwcGeom {
  int64_t hp, wp, c2, n, lanes;  // lanes: per output pixel and channel
  bool sub, kxp;
};

HwcGeom hwc_geom(const ConvCall& c) {
  HwcGeom g;
  g.sub = c.k == 1;
  g.kxp = !g.sub && c.cin == 1 && c.stride % 2 == 0;
  g.hp = c.pad_top + c.in_h + c.pad_bottom;
  g.wp = c.pad_left + c.in_w + c.pad_right;
  g.c2 = (c.cin + 1) & ~1;
  if (g.sub) {
    g.hp = c.out_h;
    g.wp = c.out_w;
    g.n = g.c2 / 2;
  } else if (g.kxp) {
    const int64_t ne = (c.k + 1) / 2, need = int64_t(c.out_w - 1) * c.stride + 2 * ne;
    g.c2 = 1;
    g.wp = (std::max(g.wp, need) + 1) & ~1;
    g.n = ne;
  } else {
    g.n = int64_t(c.k) * g.c2 / 2;
  }
  g.lanes = int64_t(c.k) * 2 * g.n;
  return g;
}

// px pixels of one block of `ch` channels (4: a full block) along rows of ow pixels. The
// 4x4 step is assembly; the 4x2 and 4x1 steps at a row's end and the one-channel steps of
// a partial block are C, slower per lane.
void hwc_block(const ConvCall& c, const HwcGeom& g, int ch, double px, int64_t ow,
               ComputeFeatures* f) {
  if (px <= 0) return;
  f->v[kOuts] += ch * px;
  f->v[kSetups] += ch == 4 ? 1 : ch;
  if (ch == 4) {
    const double steps4 = ow >= 4 ? std::floor(px / double(ow)) * double(ow / 4) +
                                        std::floor(std::fmod(px, double(ow)) / 4)
                                  : 0;
    const double rest = px - 4 * steps4;
    f->v[kLanes] += 16 * steps4 * double(g.lanes);
    f->v[kRemLanes] += 4 * rest * double(g.lanes);
    f->v[kCalls] += (steps4 + rest / 2) * c.k;
  } else {
    f->v[kRemLanes] += ch * px * double(g.lanes);
    f->v[kCalls] += ch * px / 2 * c.k;
  }
}

ComputeFeatures hwc(const ConvCall& c) {
  const HwcGeom g = hwc_geom(c);
  const int nc = c.cores;
  ComputeFeatures f;
  // The re-layout: (row, channel pair) units of wp pixels, or rows (one channel); the weights
  // by output channel.
  if (g.kxp)
    f.v[kInLayout] = double(cdiv(g.hp, nc) * g.wp);
  else
    f.v[kInLayout] = double(cdiv(g.hp * (g.c2 / 2), nc) * g.wp * 2);
  f.v[kWLayout] = double(cdiv(c.cout, nc) * c.cin * c.k * c.k);
  const int64_t hw = int64_t(c.out_h) * c.out_w, nb = cdiv(c.cout, 4);
  auto block_ch = [&](int64_t b) { return int(std::min<int64_t>(4, c.cout - 4 * b)); };
  ComputeFeatures worst;
  if (!c.pool_k) {
    const int64_t ow = g.sub ? hw : c.out_w;
    for (int id = 0; id < nc; ++id) {
      ComputeFeatures w;
      if (c.feature && nb % nc == 0) {
        const int64_t nbq = nb / nc;
        for (int64_t b = id * nbq; b < (id + 1) * nbq; ++b)
          hwc_block(c, g, block_ch(b), double(hw), ow, &w);
      } else {
        const int64_t lo = nb * hw * id / nc, hi = nb * hw * (id + 1) / nc;
        for (int64_t b = lo / hw; b * hw < hi; ++b)
          hwc_block(c, g, block_ch(b), double(std::min(hi, (b + 1) * hw) - std::max(lo, b * hw)),
                    ow, &w);
      }
      if (weight(w) > weight(worst)) worst = w;
    }
  } else {
    const int64_t pk = c.pool_k, ps = c.pool_stride;
    const int64_t ph = (c.out_h - pk) / ps + 1, pw = (c.out_w - pk) / ps + 1;
    // One item: a block of ch channels, one pooled row, in chunks of 16 pooled columns.
    auto item = [&](int ch) {
      ComputeFeatures it;
      for (int64_t q0 = 0; q0 < pw; q0 += 16) {
        const int64_t q1 = std::min(pw, q0 + 16), cw = (q1 - 1 - q0) * ps + pk;
        for (int64_t j = 0; j < pk; ++j) hwc_block(c, g, ch, double(cw), cw, &it);
        it.v[kCalls] += ch;  // the chunk's pooling per channel
      }
      it.v[kPooled] += double(ch * pw);
      return it;
    };
    for (int id = 0; id < nc; ++id) {
      int64_t c_lo = 0, c_hi = c.cout;
      if (c.feature) {
        if (c.cout / 4 >= nc) {
          split(nb, id, nc, &c_lo, &c_hi);
          c_lo *= 4;
          c_hi = std::min<int64_t>(c_hi * 4, c.cout);
        } else {
          split(c.cout, id, nc, &c_lo, &c_hi);
        }
      }
      if (c_lo >= c_hi) continue;
      const int64_t nblk = cdiv(c_hi - c_lo, 4);
      int64_t lo = 0, hi = nblk * ph;
      if (!c.feature) split(nblk * ph, id, nc, &lo, &hi);
      ComputeFeatures w;
      for (int64_t i = lo; i < hi; ++i) {
        const int64_t co = c_lo + (i / ph) * 4;
        add(&w, item(int(std::min<int64_t>(4, c_hi - co))));
      }
      if (weight(w) > weight(worst)) worst = w;
    }
  }
  add(&f, worst);
  return f;
}

// ---- CHW2 (conv_chw2.c): per_input_channel, SIMD along the window rows

ComputeFeatures chw2(const ConvCall& c) {
  const int nc = c.cores;
  const int64_t wp = c.pad_left + c.in_w + c.pad_right;
  const int64_t wpe = (wp + 2) & ~1;
  int64_t hp = c.pad_top + c.in_h + c.pad_bottom;
  const bool v = c.k == 3 && (c.stride == 1 || c.stride == 2);
  const bool ilv = v && c.stride == 2 && !c.pool_k;
  const int64_t ne = (c.k + 1) / 2;
  const int64_t lanes = v ? 10 : int64_t(c.k) * 2 * ne;  // per output and input channel
  ComputeFeatures f;
  if (v) {
    hp = (hp + 1) & ~1;
    f.v[kInLayout] = double(cdiv(c.cin * hp / 2, nc) * 4 * wpe);
    f.v[kWLayout] = double(cdiv(int64_t(c.cout) * c.cin, nc) * 9 * (c.stride == 1 ? 2 : 1));
  } else {
    f.v[kInLayout] = double(cdiv(c.cin * hp, nc) * wpe);
    f.v[kWLayout] = double(cdiv(int64_t(c.cout) * c.cin * c.k, nc) * c.k * (c.stride % 2 ? 2 : 1));
  }
  const int64_t ow = c.out_w;
  // Run kernels per channel and row: runs of 8 pixels (generic), blocks of up to 14 (stride
  // 1) or 8 (stride 2) columns down the rows of a parity (V), of up to 7 for a channel pair
  // (V, stride 2, interleaved weights); each loops over the input channels.
  const int64_t vb = c.stride == 1 ? (ow <= 14 ? ow : 14) : (ow <= 8 ? ow : 8);
  // The generated run kernels exist for the V view and for 5x5/2 (tools/gen_chw2.py); other
  // shapes take the portable pixel loop: slow lanes, one call per pixel.
  const bool generated = v || (c.k == 5 && c.stride == 2);
  auto rows = [&](double ch, double r, ComputeFeatures* w) {  // ch channels x r rows
    const double outs = ch * r * double(ow);
    if (!generated) {
      w->v[kRemLanes] += outs * c.cin * double(lanes);
      w->v[kOuts] += outs;
      w->v[kOutsCin] += outs * c.cin;
      w->v[kSetups] += outs;
      return;
    }
    w->v[kLanes] += outs * c.cin * double(lanes);
    w->v[kOuts] += outs;
    w->v[kOutsCin] += outs * c.cin;
    double runs;
    if (!v)
      runs = ch * r * double(cdiv(ow, 8));
    else if (ilv && ch >= 2)
      runs = ch / 2 * r * double(cdiv(ow, 7));
    else
      runs = ch * r * double(cdiv(ow, vb));
    w->v[kCalls] += runs * c.cin;
    // The V kernels run down the rows of a parity: their arguments are set once per
    // channel and parity.
    w->v[kSetups] += v ? (ilv && ch >= 2 ? ch / 2 : ch) * double(c.stride == 1 ? 2 : 1) : runs;
  };
  ComputeFeatures w;
  if (!c.pool_k) {
    const int64_t pairs = cdiv(c.cout, 2);
    if (c.feature) {
      const int64_t ch = ilv ? 2 * cdiv(pairs, nc) : cdiv(c.cout, nc);
      rows(double(std::min<int64_t>(ch, c.cout)), c.out_h, &w);
    } else {
      // (pair, row) units; a pair is 2 channels but the last of an odd count.
      const int64_t u = cdiv(pairs * c.out_h, nc);
      rows(2, double(u), &w);
    }
  } else {
    const int64_t pk = c.pool_k, ps = c.pool_stride;
    const int64_t ph = (c.out_h - pk) / ps + 1, pw = (c.out_w - pk) / ps + 1;
    const int64_t items = c.feature ? cdiv(c.cout, nc) * ph : cdiv(ph, nc) * c.cout;
    rows(double(items), double(pk), &w);
    w.v[kPooled] += double(items * pw);
  }
  add(&f, w);
  return f;
}

// ---- P1X1 (conv_p1x1.c): per_input_channel 1x1 from the tile, 2 channels x 4 pixels

ComputeFeatures p1x1(const ConvCall& c) {
  const int nc = c.cores;
  const int64_t hw = int64_t(c.out_h) * c.out_w, pairs = cdiv(c.cout, 2);
  const int64_t quads = cdiv(hw, 4), tail = hw % 4;
  double full, tails;  // 2x4 steps and tail pixels (one at a time) of the slowest core
  if (c.feature) {
    const int64_t p = cdiv(pairs, nc);
    full = double(p * (hw / 4));
    tails = double(p * tail);
  } else {
    const int64_t u = cdiv(pairs * quads, nc);
    const double ends = tail ? std::min<double>(double(pairs), double(cdiv(u, quads)) + 1) : 0;
    full = double(u) - ends;
    tails = ends * double(tail);
  }
  ComputeFeatures f;
  f.v[kLanes] = full * 8 * c.cin;
  f.v[kRemLanes] = tails * 2 * c.cin;
  f.v[kOuts] = full * 8 + tails * 2;
  f.v[kCalls] = full + tails;
  return f;
}

// ---- the others (the one-channel 5x5/2 + pool path, the direct path): outputs by rows

ComputeFeatures rowwise(const ConvCall& c) {
  const int nc = c.cores;
  int64_t outs, pooled = 0;
  if (c.feature) {
    outs = cdiv(c.cout, nc) * c.out_h * c.out_w;
  } else if (c.pool_k) {
    const int64_t ph = (c.out_h - c.pool_k) / c.pool_stride + 1;
    const int64_t pr = cdiv(ph, nc);
    outs =
        int64_t(c.cout) * std::min<int64_t>(c.out_h, (pr - 1) * c.pool_stride + c.pool_k) * c.out_w;
    pooled = c.cout * pr * ((c.out_w - c.pool_k) / c.pool_stride + 1);
  } else {
    outs = int64_t(c.cout) * cdiv(c.out_h, nc) * c.out_w;
  }
  if (c.pool_k && c.feature)
    pooled = cdiv(c.cout, nc) * ((c.out_h - c.pool_k) / c.pool_stride + 1) *
             ((c.out_w - c.pool_k) / c.pool_stride + 1);
  ComputeFeatures f;
  f.v[kLanes] = double(outs) * c.cin * c.k * c.k;
  f.v[kOuts] = double(outs);
  f.v[kOutsCin] = double(outs) * c.cin;
  f.v[kInLayout] = double(int64_t(c.cin) * c.in_h * c.in_w) / nc;
  f.v[kPooled] = double(pooled);
  return f;
}

}  // namespace

int conv_variant(const ConvCall& c) {
  if (c.path == kHwc) return c.k == 1 ? 1 : c.cin == 1 && c.stride % 2 == 0 ? 2 : 0;
  if (c.path != kChw2) return 0;
  if (c.k == 3 && (c.stride == 1 || c.stride == 2)) return c.stride == 2 && !c.pool_k ? 1 : 0;
  return c.k == 5 && c.stride == 2 ? 2 : 3;
}

double pool_finish_reads(const ConvCall& c) {
  if (!c.pool_k || (c.first && c.last)) return 0;
  const int64_t ph = (c.out_h - c.pool_k) / c.pool_stride + 1;
  const int64_t pw = (c.out_w - c.pool_k) / c.pool_stride + 1;
  return double(cdiv(int64_t(c.cout) * ph, c.cores) * pw * c.pool_k * c.pool_k);
}

ComputeFeatures conv_work(const ConvCall& call) {
  ConvCall c = call;
  if (c.pool_k && !(c.first && c.last)) {
    c.pool_k = c.pool_stride = 0;
    c.last = false;
  }
  ComputeFeatures f;
  switch (c.path) {
    case kHwc:
      f = hwc(c);
      break;
    case kChw2:
      f = chw2(c);
      break;
    case kP1x1:
      f = p1x1(c);
      break;
    default:
      f = rowwise(c);
      break;
  }
  f.v[kFixed] = 1;
  if (!(c.first && c.last)) f.v[kPartial] = f.v[kOuts];
  if (call.last) f.v[kFinish] = pool_finish_reads(call);
  return f;
}

}  // namespace at
