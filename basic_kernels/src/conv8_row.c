/*
 * int8 convolution with one input channel per output channel: a first layer (cin 1, e.g.
 * the camera's uint8 pixels x int8 weights, pv.sdotusp.b) and depthwise convolutions. The
 * input channels are re-laid out (by the team, then a barrier) as padded rows of words,
 * X[c][hp][wpe] (wpe a multiple of 4, zeros beyond the map), so that window row ky of an
 * output whose window starts at padded column c0 is the words at (c0 & ~3) .. of row
 * oy*stride_h + ky; the weights hold one set per start offset o = c0 & 3, the taps shifted
 * by o bytes into nwo(o) = ceil((o + kw) / 4) words: W[co][o][kh][nw] (nw = nwo(3), the
 * unused words zero). A 5x5/2 window is 2 words a row (10 dot products per 25 MAC) at either
 * parity; pixels 2m and 2m+1 read the same two words, so a block of 8 pixels reads 5 input
 * words and 4 weight words per window row for 16 dot products. 3x3/1 (depthwise): 4
 * consecutive pixels read 2 words with 6 weight words (o = 0, 1: one word, o = 2, 3: two).
 *
 * Team work: the re-layout in (channel, row) units; feature: output channels split over
 * the cores, spatial: (channel, output row) units (pooled rows with a fused pool). Fused
 * max-pool: the int32 sums of a pooled row's conv rows in a per-core buffer, pooled, then
 * requantised once per pooled output.
 */
#include <stddef.h>

#include "conv8_internal.h"

typedef struct {
  uint32_t nch;   /* channels in X: cin (1) or the depthwise channels */
  uint32_t hp;    /* rows of X per channel */
  uint32_t wpe;   /* bytes per row */
  uint32_t nw;    /* words per window row and offset in W */
  uint32_t wco;   /* weight bytes per output channel: 4 offsets x kh x nw words */
  uint32_t x_bytes, w_bytes;
} rgeom_t;

static void rgeom(const bk8_conv_args_t* a, rgeom_t* g) {
  const uint32_t hp = (uint32_t)a->pad_top + a->in_h + a->pad_bottom;
  const uint32_t hn = (a->out_h - 1u) * a->stride_h + a->kh;
  const uint32_t wp = (uint32_t)a->pad_left + a->in_w + a->pad_right;
  /* The words of the last window end by (ow-1)*sw + 3 + kw. */
  const uint32_t need = (a->out_w - 1u) * a->stride_w + 3u + a->kw;
  g->nch = a->depthwise ? a->cin : 1u;
  g->hp = hp < hn ? hp : hn;
  g->wpe = ((wp > need ? wp : need) + 3u) & ~3u;
  g->nw = (3u + a->kw + 3u) / 4u;
  g->wco = 4u * a->kh * g->nw * 4u;
  g->x_bytes = g->nch * g->hp * g->wpe;
  g->w_bytes = (uint32_t)a->cout * g->wco;
}

static uint32_t pool_buf_words(const bk8_conv_args_t* a) {
  return a->pool_k ? (uint32_t)a->pool_k * a->out_w : 0u;
}

uint32_t bk8__row_scratch(const bk8_conv_args_t* a) {
  rgeom_t g;
  rgeom(a, &g);
  return g.x_bytes + (a->w_packed ? 0u : g.w_bytes) + bk8__conv_team(a) * pool_buf_words(a) * 4u;
}

uint32_t bk8__row_wsize(const bk8_conv_args_t* a) {
  rgeom_t g;
  rgeom(a, &g);
  return g.w_bytes;
}

static void relayout_w(const bk8_conv_args_t* a, const rgeom_t* g, const int8_t* src, int8_t* w,
                       int id, int nc) {
  uint32_t lo, hi;
  bk_split(a->cout, id, nc, &lo, &hi);
  const uint32_t kh = a->kh, kw = a->kw, nw = g->nw;
  for (uint32_t co = lo; co < hi; ++co) {
    const int8_t* s = src + (size_t)co * kh * kw;
    uint8_t* d = (uint8_t*)w + (size_t)co * g->wco;
    for (uint32_t o = 0; o < 4; ++o)
      for (uint32_t ky = 0; ky < kh; ++ky)
        for (uint32_t wi = 0; wi < nw; ++wi, d += 4) {
          uint32_t v = 0;
          for (uint32_t j = 0; j < 4; ++j) {
            const int kx = (int)(4u * wi + j) - (int)o;
            if (kx >= 0 && kx < (int)kw) v |= (uint32_t)(uint8_t)s[ky * kw + (uint32_t)kx] << (8 * j);
          }
          bk_st4(d, v);
        }
  }
}

void bk8__row_pack(const bk8_conv_args_t* a, const int8_t* src, int8_t* dst, int id, int nc) {
  rgeom_t g;
  rgeom(a, &g);
  relayout_w(a, &g, src, dst, id, nc);
}

static __attribute__((noinline)) void relayout_x(const bk8_conv_args_t* a, const rgeom_t* g, uint8_t* x, int id, int nc) {
  uint32_t lo, hi;
  bk_split(g->nch * g->hp, id, nc, &lo, &hi);
  const uint8_t* in = (const uint8_t*)a->in;
  const uint32_t pl = a->pad_left, iw = a->in_w;
  const uint32_t w = g->wpe - pl < iw ? g->wpe - pl : iw;
  for (uint32_t u = lo; u < hi; ++u) {
    const uint32_t c = u / g->hp, y = u - c * g->hp;
    uint8_t* row = x + (size_t)u * g->wpe;
    const int iy = (int)y - a->pad_top;
    if (iy < 0 || iy >= a->in_h) {
      for (uint32_t i = 0; i < g->wpe; i += 4) bk_st4(row + i, 0);
      continue;
    }
    const uint8_t* s = in + ((size_t)c * a->in_h + (uint32_t)iy) * iw;
    for (uint32_t i = 0; i < pl; ++i) row[i] = 0;
    for (uint32_t i = 0; i < w; ++i) row[pl + i] = s[i];
    for (uint32_t i = pl + w; i < g->wpe; ++i) row[i] = 0;
  }
}

typedef struct {
  const bk8_conv_args_t* a;
  const rgeom_t* g;
  const uint8_t* x;
  const int8_t* w;
  int u;
} rctx_t;

static inline __attribute__((always_inline)) int32_t dot4(int u, int32_t acc, uint32_t x,
                                                          uint32_t w) {
  return u ? bk_sdotu4(acc, x, w) : bk_sdot4(acc, x, w);
}

/* Stride 2, 2 <= kw <= 6 (nw >= 2), 8 pixels from an even ox: 5 input words and 4 weight words per window
 * row (the o = 0 and o = 2 sets), 16 dot products. */
static inline __attribute__((always_inline)) void block8_s2(int u, int32_t s[8], const uint8_t* x,
                                                            const uint8_t* w0, const uint8_t* w2,
                                                            uint32_t kh, uint32_t wpe,
                                                            uint32_t wrow) {
  int32_t s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3], s4 = s[4], s5 = s[5], s6 = s[6], s7 = s[7];
  for (uint32_t ky = 0; ky < kh; ++ky, x += wpe, w0 += wrow, w2 += wrow) {
    const uint32_t a0 = bk_ld4(w0), a1 = bk_ld4(w0 + 4), b0 = bk_ld4(w2), b1 = bk_ld4(w2 + 4);
    const uint32_t x0 = bk_ld4(x), x1 = bk_ld4(x + 4), x2 = bk_ld4(x + 8), x3 = bk_ld4(x + 12),
                   x4 = bk_ld4(x + 16);
    s0 = dot4(u, dot4(u, s0, x0, a0), x1, a1);
    s1 = dot4(u, dot4(u, s1, x0, b0), x1, b1);
    s2 = dot4(u, dot4(u, s2, x1, a0), x2, a1);
    s3 = dot4(u, dot4(u, s3, x1, b0), x2, b1);
    s4 = dot4(u, dot4(u, s4, x2, a0), x3, a1);
    s5 = dot4(u, dot4(u, s5, x2, b0), x3, b1);
    s6 = dot4(u, dot4(u, s6, x3, a0), x4, a1);
    s7 = dot4(u, dot4(u, s7, x3, b0), x4, b1);
  }
  s[0] = s0, s[1] = s1, s[2] = s2, s[3] = s3, s[4] = s4, s[5] = s5, s[6] = s6, s[7] = s7;
}

/* Stride 1, 2 <= kw <= 5, 4 pixels from ox = 0 mod 4: pixel j has offset j; 2 input words. */
static inline __attribute__((always_inline)) void block4_s1(int u, int32_t s[4], const uint8_t* x,
                                                            const uint8_t* w, uint32_t kh,
                                                            uint32_t wpe, uint32_t nw) {
  const uint32_t wrow = 4u * nw, wo = kh * wrow; /* bytes between offsets' sets */
  int32_t s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3];
  for (uint32_t ky = 0; ky < kh; ++ky, x += wpe, w += wrow) {
    const uint32_t x0 = bk_ld4(x), x1 = bk_ld4(x + 4);
    s0 = dot4(u, dot4(u, s0, x0, bk_ld4(w)), x1, bk_ld4(w + 4));
    s1 = dot4(u, dot4(u, s1, x0, bk_ld4(w + wo)), x1, bk_ld4(w + wo + 4));
    s2 = dot4(u, dot4(u, s2, x0, bk_ld4(w + 2 * wo)), x1, bk_ld4(w + 2 * wo + 4));
    s3 = dot4(u, dot4(u, s3, x0, bk_ld4(w + 3 * wo)), x1, bk_ld4(w + 3 * wo + 4));
  }
  s[0] = s0, s[1] = s1, s[2] = s2, s[3] = s3;
}

/* One pixel, any stride and kw: nwo(o) words per window row. */
static inline __attribute__((always_inline)) int32_t pixel1(int u, int32_t s, const uint8_t* x,
                                                           const uint8_t* w, uint32_t kh,
                                                           uint32_t wpe, uint32_t nw,
                                                           uint32_t nwo) {
  for (uint32_t ky = 0; ky < kh; ++ky, x += wpe, w += 4u * nw)
    for (uint32_t i = 0; i < nwo; ++i) s = dot4(u, s, bk_ld4(x + 4 * i), bk_ld4(w + 4 * i));
  return s;
}

/* The sums of output channel co, conv row oy, pixels [x0, x0 + nx) (x0 a multiple of 4),
 * into s (which holds the starting sums). */
static inline __attribute__((always_inline)) void row_sums_u(int u, const rctx_t* c, uint32_t co,
                                                             uint32_t oy, uint32_t x0,
                                                             uint32_t nx, int32_t* s) {
  const bk8_conv_args_t* a = c->a;
  const rgeom_t* g = c->g;
  const uint32_t kh = a->kh, kw = a->kw, sw = a->stride_w, nw = g->nw, wpe = g->wpe;
  const uint32_t ci = a->depthwise ? co : 0u;
  const uint8_t* x = c->x + ((size_t)ci * g->hp + oy * a->stride_h) * wpe + x0 * sw;
  const uint8_t* w = (const uint8_t*)c->w + (size_t)co * g->wco;
  const uint32_t wo = kh * nw * 4u; /* bytes between the offsets' sets */
  uint32_t ox = 0;
  if (sw == 2 && kw >= 2 && kw <= 6)
    for (; ox + 8 <= nx; ox += 8) block8_s2(u, s + ox, x + 2 * ox, w, w + 2 * wo, kh, wpe, 4u * nw);
  else if (sw == 1 && kw >= 2 && kw <= 5)
    for (; ox + 4 <= nx; ox += 4) block4_s1(u, s + ox, x + ox, w, kh, wpe, nw);
  for (; ox < nx; ++ox) {
    const uint32_t c0 = ox * sw, o = c0 & 3u;
    s[ox] = pixel1(u, s[ox], x + (c0 & ~3u), w + o * wo, kh, wpe, nw, (o + kw + 3u) / 4u);
  }
}

static __attribute__((noinline)) void row_sums(const rctx_t* c, uint32_t co, uint32_t oy,
                                               uint32_t x0, uint32_t nx, int32_t* s) {
  if (c->u)
    row_sums_u(1, c, co, oy, x0, nx, s);
  else
    row_sums_u(0, c, co, oy, x0, nx, s);
}

void bk8__row_run(const bk8_conv_args_t* a, int id, int nc) {
  rgeom_t g;
  rgeom(a, &g);
  uint8_t* x = (uint8_t*)a->scratch;
  int8_t* wbuf = (int8_t*)(x + g.x_bytes);
  if (id < nc) {
    relayout_x(a, &g, x, id, nc);
    if (!a->w_packed) relayout_w(a, &g, a->w, wbuf, id, nc);
  }
  rt_team_barrier();
  if (id >= nc) return;
  const rctx_t c = {a, &g, x, a->w_packed ? a->w : wbuf, a->in_unsigned};
  const uint32_t pk = a->pool_k, ps = a->pool_stride, ow = a->out_w;
  const uint32_t rows = pk ? bk8__pooled(a->out_h, pk, ps) : a->out_h;
  const uint32_t pw = pk ? bk8__pooled(ow, pk, ps) : ow;
  int32_t* buf = (int32_t*)(x + g.x_bytes + (a->w_packed ? 0u : g.w_bytes)) +
                 (size_t)id * pool_buf_words(a);
  uint8_t* out = (uint8_t*)a->out;
  uint32_t lo, hi;
  if (a->scheme == BK_SCHEME_FEATURE) {
    bk_split(a->cout, id, nc, &lo, &hi);
    lo *= rows, hi *= rows;
  } else {
    bk_split((uint32_t)a->cout * rows, id, nc, &lo, &hi);
  }
  for (uint32_t it = lo; it < hi; ++it) {
    const uint32_t co = it / rows, r = it - co * rows;
    const int32_t b = a->first ? (a->bias ? a->bias[co] : 0) : 0;
    const bk8_rq_t rq = a->last ? bk8_rq_prep(a->q.m[co], a->q.n[co]) : bk8_rq_prep(0, 0);
    if (!pk) {
      /* The sums in acc when not last, else in this core's... acc or out directly. */
      const size_t off = ((size_t)co * a->out_h + r) * ow;
      int32_t* s = a->last && a->first ? NULL : a->acc + off;
      int32_t tmp[32]; /* cluster stacks are 1 KB */
      for (uint32_t x0 = 0; x0 < ow; x0 += 32) {
        const uint32_t n = ow - x0 < 32 ? ow - x0 : 32;
        int32_t* t = s ? s + x0 : tmp;
        if (a->first)
          for (uint32_t i = 0; i < n; ++i) t[i] = b;
        row_sums(&c, co, r, x0, n, t);
        if (a->last)
          for (uint32_t i = 0; i < n; ++i) out[off + x0 + i] = (uint8_t)bk8_rq(&rq, t[i], a->q.lo, a->q.hi);
      }
      continue;
    }
    for (uint32_t j = 0; j < pk; ++j) {
      int32_t* t = buf + j * ow;
      for (uint32_t i = 0; i < ow; ++i) t[i] = b;
      row_sums(&c, co, r * ps + j, 0, ow, t);
    }
    uint8_t* o = out + ((size_t)co * rows + r) * pw;
    for (uint32_t px = 0; px < pw; ++px) {
      int32_t m = buf[px * ps];
      for (uint32_t ky = 0; ky < pk; ++ky)
        for (uint32_t kx = 0; kx < pk; ++kx) m = bk_max(m, buf[ky * ow + px * ps + kx]);
      o[px] = (uint8_t)bk8_rq(&rq, m, a->q.lo, a->q.hi);
    }
  }
}
