/*
 * int32-mode convolution, SIMD over input channels.
 *
 * The tile is first re-laid out (by the whole team, then a barrier) into scratch as
 * X[hp][wp][c2]: padded rows and columns (zeros), input channels innermost, rounded up to an
 * even count c2 with a zero channel. The weights become W[cout][k][k][c2]. One window row of
 * an output pixel is then k*c2 contiguous int16 in X, matched by k*c2 contiguous weights: a
 * run of k*c2/2 pv.sdotsp.h, whatever k and the stride. The inner step computes 4 output
 * channels x 2 output pixels: 6 word loads and 8 pv.sdotsp.h (16 MAC in 14 cycles, no
 * load-use stall), in a hardware loop nested in a hardware loop over the k window rows.
 * Pixel pairs run in row-major order across row ends, so an odd width costs nothing.
 */
#include <stddef.h>

#include "bk/xpulp.h"
#include "conv_internal.h"

typedef struct {
  uint32_t hp, wp, c2;
  uint32_t x_elems, w_elems;
} geom_t;

static void geom(const bk_conv_args_t* a, geom_t* g) {
  g->hp = (uint32_t)a->pad_top + a->in_h + a->pad_bottom;
  g->wp = (uint32_t)a->pad_left + a->in_w + a->pad_right;
  g->c2 = (a->cin + 1u) & ~1u;
  g->x_elems = g->hp * g->wp * g->c2;
  g->w_elems = (uint32_t)a->cout * a->k * a->k * g->c2;
}

/* Channel blocking of the fused-pool rows buffer. */
#define POOL_CO 4u

uint32_t bk__hwc_scratch(const bk_conv_args_t* a) {
  geom_t g;
  geom(a, &g);
  uint32_t bytes = (g.x_elems + (a->w_packed ? 0u : g.w_elems)) * 2u;
  if (a->pool_k) bytes += bk__conv_team(a) * POOL_CO * a->pool_k * a->out_w * 2u;
  return bytes;
}

/* ---- inner kernels: acc += window . weights, over k rows of n words --------------------
 * x0/x1: first window row of two pixels; xadv: int16 elements between window rows.
 * 4-channel kernels read w interleaved (word i of the 4 channels side by side); 1-channel
 * kernels read one channel's k*n words. */
#ifdef __riscv
/* Temporaries are fixed registers (clobbers): GCC allows only 30 asm operands. The loop
 * bodies are written without compressed instructions so that the hardware-loop end offsets
 * (in half-words from the lp.setup) are the constants below. */
#define SDOT(d, a, b) ".insn r 0x57, 0, 0x5C, " d ", " a ", " b "\n"
#define LW4(d, p) ".insn i 0x0b, 2, " d ", " p ", 4\n" /* p.lw d, 4(p!) */
static inline void k4x2(int32_t c[8], const int16_t* x0, const int16_t* x1, const int16_t* w,
                        uint32_t n, uint32_t k, uint32_t xadv) {
  int32_t c00 = c[0], c01 = c[1], c10 = c[2], c11 = c[3], c20 = c[4], c21 = c[5], c30 = c[6],
          c31 = c[7];
  uint32_t adv = xadv * 2u - n * 4u;
  __asm__ volatile(
      ".balign 4\n.option push\n.option norelax\n"
      ".option norvc\n"
      ".insn i 0x7b, 4, x1, %[k], 34\n" /* lp.setup L1, k: 17 instructions */
      ".insn i 0x7b, 4, x0, %[n], 28\n" /* lp.setup L0, n: 14 instructions */
      LW4("t0", "%[p0]") LW4("t1", "%[p1]") LW4("t2", "%[q]") LW4("t3", "%[q]")
      SDOT("%[c00]", "t0", "t2") SDOT("%[c01]", "t1", "t2") LW4("t4", "%[q]")
      SDOT("%[c10]", "t0", "t3") SDOT("%[c11]", "t1", "t3") LW4("t5", "%[q]")
      SDOT("%[c20]", "t0", "t4") SDOT("%[c21]", "t1", "t4") SDOT("%[c30]", "t0", "t5")
      SDOT("%[c31]", "t1", "t5")
      "add %[p0], %[p0], %[adv]\n"
      "add %[p1], %[p1], %[adv]\n"
      ".option pop\n"
      : [c00] "+r"(c00), [c01] "+r"(c01), [c10] "+r"(c10), [c11] "+r"(c11), [c20] "+r"(c20),
        [c21] "+r"(c21), [c30] "+r"(c30), [c31] "+r"(c31), [p0] "+r"(x0), [p1] "+r"(x1),
        [q] "+r"(w)
      : [k] "r"(k), [n] "r"(n), [adv] "r"(adv)
      : "t0", "t1", "t2", "t3", "t4", "t5", "memory");
  c[0] = c00, c[1] = c01, c[2] = c10, c[3] = c11, c[4] = c20, c[5] = c21, c[6] = c30, c[7] = c31;
}

static inline void k4x1(int32_t c[4], const int16_t* x0, const int16_t* w, uint32_t n, uint32_t k,
                        uint32_t xadv) {
  int32_t c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3];
  uint32_t adv = xadv * 2u - n * 4u;
  __asm__ volatile(
      ".balign 4\n.option push\n.option norelax\n"
      ".option norvc\n"
      ".insn i 0x7b, 4, x1, %[k], 24\n" /* 12 instructions */
      ".insn i 0x7b, 4, x0, %[n], 18\n" /* 9 instructions */
      LW4("t0", "%[p0]") LW4("t2", "%[q]") LW4("t3", "%[q]") SDOT("%[c0]", "t0", "t2")
      LW4("t4", "%[q]") SDOT("%[c1]", "t0", "t3") LW4("t5", "%[q]") SDOT("%[c2]", "t0", "t4")
      SDOT("%[c3]", "t0", "t5")
      "nop\n"
      "add %[p0], %[p0], %[adv]\n"
      ".option pop\n"
      : [c0] "+r"(c0), [c1] "+r"(c1), [c2] "+r"(c2), [c3] "+r"(c3), [p0] "+r"(x0), [q] "+r"(w)
      : [k] "r"(k), [n] "r"(n), [adv] "r"(adv)
      : "t0", "t2", "t3", "t4", "t5", "memory");
  c[0] = c0, c[1] = c1, c[2] = c2, c[3] = c3;
}

static inline void k1x2(int32_t c[2], const int16_t* x0, const int16_t* x1, const int16_t* w,
                        uint32_t wstep, uint32_t n, uint32_t k, uint32_t xadv) {
  int32_t c0 = c[0], c1 = c[1];
  uint32_t adv = xadv * 2u - n * 4u, wb = wstep * 2u;
  __asm__ volatile(
      ".balign 4\n.option push\n.option norelax\n"
      ".option norvc\n"
      ".insn i 0x7b, 4, x1, %[k], 16\n" /* 8 instructions */
      ".insn i 0x7b, 4, x0, %[n], 10\n" /* 5 instructions */
      ".insn r 0x0b, 7, 0x10, t2, %[q], %[wb]\n" /* p.lw t2, wb(q!) */ LW4("t0", "%[p0]") LW4("t1", "%[p1]") SDOT("%[c0]", "t0", "t2")
      SDOT("%[c1]", "t1", "t2")
      "add %[p0], %[p0], %[adv]\n"
      "add %[p1], %[p1], %[adv]\n"
      ".option pop\n"
      : [c0] "+r"(c0), [c1] "+r"(c1), [p0] "+r"(x0), [p1] "+r"(x1), [q] "+r"(w)
      : [k] "r"(k), [n] "r"(n), [adv] "r"(adv), [wb] "r"(wb)
      : "t0", "t1", "t2", "memory");
  c[0] = c0, c[1] = c1;
}
#else
static inline void k4x2(int32_t c[8], const int16_t* x0, const int16_t* x1, const int16_t* w,
                        uint32_t n, uint32_t k, uint32_t xadv) {
  for (uint32_t ky = 0; ky < k; ++ky, x0 += xadv, x1 += xadv)
    for (uint32_t i = 0; i < n; ++i, w += 8) {
      bk_v2_t xa = bk_ld2(x0 + 2 * i), xb = bk_ld2(x1 + 2 * i);
      for (uint32_t j = 0; j < 4; ++j) {
        bk_v2_t wj = bk_ld2(w + 2 * j);
        c[2 * j] = bk_sdotsp2(c[2 * j], xa, wj);
        c[2 * j + 1] = bk_sdotsp2(c[2 * j + 1], xb, wj);
      }
    }
}
static inline void k4x1(int32_t c[4], const int16_t* x0, const int16_t* w, uint32_t n, uint32_t k,
                        uint32_t xadv) {
  for (uint32_t ky = 0; ky < k; ++ky, x0 += xadv)
    for (uint32_t i = 0; i < n; ++i, w += 8) {
      bk_v2_t xa = bk_ld2(x0 + 2 * i);
      for (uint32_t j = 0; j < 4; ++j) c[j] = bk_sdotsp2(c[j], xa, bk_ld2(w + 2 * j));
    }
}
static inline void k1x2(int32_t c[2], const int16_t* x0, const int16_t* x1, const int16_t* w,
                        uint32_t wstep, uint32_t n, uint32_t k, uint32_t xadv) {
  for (uint32_t ky = 0; ky < k; ++ky, x0 += xadv, x1 += xadv)
    for (uint32_t i = 0; i < n; ++i, w += wstep) {
      bk_v2_t wa = bk_ld2(w);
      c[0] = bk_sdotsp2(c[0], bk_ld2(x0 + 2 * i), wa);
      c[1] = bk_sdotsp2(c[1], bk_ld2(x1 + 2 * i), wa);
    }
}
#endif

static inline void k1x1(int32_t* c, const int16_t* x0, const int16_t* w, uint32_t wstep, uint32_t n,
                        uint32_t k, uint32_t xadv) {
  int32_t s = *c;
  for (uint32_t ky = 0; ky < k; ++ky, x0 += xadv)
    for (uint32_t i = 0; i < n; ++i, w += wstep) s = bk_sdotsp2(s, bk_ld2(x0 + 2 * i), bk_ld2(w));
  *c = s;
}

/* ---- re-layout of the tile and the weights (shared by the team) ------------------------ */
/* n pixels of channels (s0, s1) into words d[0], d[step], ...: (s1[i] << 16) | s0[i];
 * s1 == NULL gives a zero high half (odd channel count). */
static void pack_pixels(int16_t* d, const int16_t* s0, const int16_t* s1, uint32_t n,
                        uint32_t step) {
#ifdef __riscv
  uint32_t sb = step * 2u, pairs = n / 2u;
  if (pairs && s1) {
    __asm__ volatile(
        ".balign 4\n.option push\n.option norvc\n"
        ".insn i 0x7b, 4, x0, %[n], 16\n" /* 8 instructions */
        ".insn i 0x0b, 1, t0, %[a], 2\n"  /* p.lh t0, 2(a!) */
        ".insn i 0x0b, 1, t1, %[b], 2\n"
        ".insn i 0x0b, 1, t2, %[a], 2\n"
        ".insn i 0x0b, 1, t3, %[b], 2\n"
        ".insn r 0x57, 0, 0x68, t4, t1, t0\n" /* pv.pack.h */
        ".insn r 0x57, 0, 0x68, t5, t3, t2\n"
        ".insn r 0x2b, 6, 0, %[sb], %[d], t4\n" /* p.sw t4, sb(d!) */
        ".insn r 0x2b, 6, 0, %[sb], %[d], t5\n"
        ".option pop\n"
        : [a] "+r"(s0), [b] "+r"(s1), [d] "+r"(d)
        : [n] "r"(pairs), [sb] "r"(sb)
        : "t0", "t1", "t2", "t3", "t4", "t5", "memory");
  } else if (pairs) {
    __asm__ volatile(
        ".balign 4\n.option push\n.option norvc\n"
        ".insn i 0x7b, 4, x0, %[n], 12\n" /* 6 instructions */
        ".insn i 0x0b, 1, t0, %[a], 2\n"
        ".insn i 0x0b, 1, t2, %[a], 2\n"
        ".insn r 0x57, 0, 0x68, t4, x0, t0\n"
        ".insn r 0x57, 0, 0x68, t5, x0, t2\n"
        ".insn r 0x2b, 6, 0, %[sb], %[d], t4\n"
        ".insn r 0x2b, 6, 0, %[sb], %[d], t5\n"
        ".option pop\n"
        : [a] "+r"(s0), [d] "+r"(d)
        : [n] "r"(pairs), [sb] "r"(sb)
        : "t0", "t2", "t4", "t5", "memory");
  }
  n -= 2u * pairs;
#endif
  for (uint32_t i = 0; i < n; ++i, d += step)
    bk_st2(d, bk_pack2(s1 ? (uint16_t)s1[i] : 0u, (uint16_t)s0[i]));
}

static void relayout_x(const bk_conv_args_t* a, const geom_t* g, int16_t* x, int id, int nc) {
  uint32_t lo, hi;
  bk_split(g->hp, id, nc, &lo, &hi);
  const uint32_t plane = (uint32_t)a->in_h * a->in_w, c2 = g->c2;
  for (uint32_t y = lo; y < hi; ++y) {
    int16_t* row = x + (size_t)y * g->wp * c2;
    const int iy = (int)y - a->pad_top;
    if (iy < 0 || iy >= a->in_h) {
      for (uint32_t i = 0; i < g->wp * c2; i += 2) bk_st2(row + i, 0);
      continue;
    }
    for (uint32_t i = 0; i < a->pad_left * c2; i += 2) bk_st2(row + i, 0);
    int16_t* tail = row + ((size_t)a->pad_left + a->in_w) * c2;
    for (uint32_t i = 0; i < a->pad_right * c2; i += 2) bk_st2(tail + i, 0);
    const int16_t* src = a->in + (size_t)iy * a->in_w;
    int16_t* d = row + (size_t)a->pad_left * c2;
    uint32_t c = 0;
    for (; c + 1 < a->cin; c += 2)
      pack_pixels(d + c, src + c * plane, src + (c + 1) * plane, a->in_w, c2);
    if (c < a->cin) pack_pixels(d + c, src + c * plane, NULL, a->in_w, c2);
  }
}

/* W: channels in full blocks of 4 are interleaved word by word ([co/4][k][k*c2/2][4] words),
 * the remaining ones plain ([co][k][k][c2]); both take wco elements per channel. */
static void relayout_w(const bk_conv_args_t* a, const geom_t* g, const int16_t* wsrc, int16_t* w,
                       int id, int nc) {
  uint32_t lo, hi;
  bk_split(a->cout, id, nc, &lo, &hi);
  const uint32_t kk = (uint32_t)a->k * a->k, wco = kk * g->c2, full = a->cout & ~3u;
  for (uint32_t co = lo; co < hi; ++co) {
    const int16_t* src = wsrc + (size_t)co * a->cin * kk;
    int16_t* dst;
    uint32_t step; /* elements between consecutive words of this channel */
    if (co < full) {
      dst = w + (size_t)(co & ~3u) * wco + 2u * (co & 3u);
      step = 8;
    } else {
      dst = w + (size_t)co * wco;
      step = 2;
    }
    for (uint32_t t = 0; t < kk; ++t) {
      for (uint32_t c = 0; c < g->c2; c += 2, dst += step) {
        uint16_t lo16 = c < a->cin ? (uint16_t)src[c * kk + t] : 0;
        uint16_t hi16 = c + 1 < a->cin ? (uint16_t)src[(c + 1) * kk + t] : 0;
        bk_st2(dst, bk_pack2(hi16, lo16));
      }
    }
  }
}

/* ---- compute ------------------------------------------------------------------------- */
typedef struct {
  const bk_conv_args_t* a;
  const geom_t* g;
  const int16_t* x;
  const int16_t* w;
  uint32_t n;    /* words per window row: k*c2/2 */
  uint32_t wco;  /* weight elements per output channel */
  uint32_t xadv; /* elements between window rows */
} ctx_t;

/* First window element of output pixel p (row-major over out_h x out_w). */
static inline const int16_t* pix(const ctx_t* c, uint32_t oy, uint32_t ox) {
  return c->x + ((size_t)oy * c->a->stride * c->g->wp + (size_t)ox * c->a->stride) * c->g->c2;
}

static inline int32_t init(const bk_conv_args_t* a, uint32_t co, const int32_t* acc) {
  return a->first ? bk_wshl(a->bias ? a->bias[co] : 0, a->shift) : *acc;
}
static inline void fin(const bk_conv_args_t* a, int32_t v, int16_t* dst, int32_t* acc) {
  if (a->last)
    *dst = bk__conv_fin(a, v);
  else
    *acc = v;
}

/* Conv outputs for channels [co_lo, co_hi) and pixels [p_lo, p_hi); value (co, p) goes to
 * dst[(co - co_lo) * ds + p - p_lo] (int16, when last) or acc[...] (int32, when not). */
static void compute(const ctx_t* c, uint32_t co_lo, uint32_t co_hi, uint32_t p_lo, uint32_t p_hi,
                    int16_t* dst, int32_t* acc, uint32_t ds) {
  const bk_conv_args_t* a = c->a;
  const uint32_t ow = a->out_w, n = c->n, k = a->k;
  const uint32_t full = a->cout & ~3u;
  for (uint32_t co = co_lo; co < co_hi;) {
    const size_t o = (size_t)(co - co_lo) * ds;
    uint32_t oy = p_lo / ow, ox = p_lo - oy * ow;
    if ((co & 3u) == 0 && co + 4 <= co_hi && a->first && a->last && p_hi - p_lo >= 2) {
      /* The common case, with the per-value work hoisted: start at bias << N, end with
       * round, p.clip and a p.max against 0 (ReLU) or -32768. */
      const int16_t* w = c->w + (size_t)co * c->wco;
      const int sh = a->shift;
      const int32_t rnd = sh ? (int32_t)1 << (sh - 1) : 0, floor_v = a->relu ? 0 : -32768;
      int32_t b[4];
      for (uint32_t j = 0; j < 4; ++j) b[j] = bk_wshl(a->bias ? a->bias[co + j] : 0, sh);
      int16_t *d0 = dst + o, *d1 = d0 + ds, *d2 = d1 + ds, *d3 = d2 + ds;
      uint32_t p = p_lo;
      for (; p + 1 < p_hi; p += 2, d0 += 2, d1 += 2, d2 += 2, d3 += 2) {
        const int16_t* x0 = pix(c, oy, ox);
        if (++ox == ow) ox = 0, ++oy;
        const int16_t* x1 = pix(c, oy, ox);
        if (++ox == ow) ox = 0, ++oy;
        int32_t s[8] = {b[0], b[0], b[1], b[1], b[2], b[2], b[3], b[3]};
        k4x2(s, x0, x1, w, n, k, c->xadv);
#define FIN(v) (int16_t) bk_max(BK_CLIP(bk_wadd((v), rnd) >> sh, 16), floor_v)
        d0[0] = FIN(s[0]), d0[1] = FIN(s[1]), d1[0] = FIN(s[2]), d1[1] = FIN(s[3]);
        d2[0] = FIN(s[4]), d2[1] = FIN(s[5]), d3[0] = FIN(s[6]), d3[1] = FIN(s[7]);
      }
      if (p < p_hi) {
        int32_t s[4] = {b[0], b[1], b[2], b[3]};
        k4x1(s, pix(c, oy, ox), w, n, k, c->xadv);
        d0[0] = FIN(s[0]), d1[0] = FIN(s[1]), d2[0] = FIN(s[2]), d3[0] = FIN(s[3]);
#undef FIN
      }
      co += 4;
      continue;
    }
    if ((co & 3u) == 0 && co + 4 <= co_hi) {
      const int16_t* w = c->w + (size_t)co * c->wco;
      for (uint32_t p = p_lo; p < p_hi;) {
        const int16_t* x0 = pix(c, oy, ox);
        if (++ox == ow) ox = 0, ++oy;
        const size_t i = o + p - p_lo;
        if (p + 1 < p_hi) {
          const int16_t* x1 = pix(c, oy, ox);
          if (++ox == ow) ox = 0, ++oy;
          int32_t s[8];
          for (uint32_t j = 0; j < 4; ++j) {
            s[2 * j] = init(a, co + j, acc + i + j * ds);
            s[2 * j + 1] = init(a, co + j, acc + i + j * ds + 1);
          }
          k4x2(s, x0, x1, w, n, k, c->xadv);
          for (uint32_t j = 0; j < 4; ++j) {
            fin(a, s[2 * j], dst + i + j * ds, acc + i + j * ds);
            fin(a, s[2 * j + 1], dst + i + j * ds + 1, acc + i + j * ds + 1);
          }
          p += 2;
        } else {
          int32_t s[4];
          for (uint32_t j = 0; j < 4; ++j) s[j] = init(a, co + j, acc + i + j * ds);
          k4x1(s, x0, w, n, k, c->xadv);
          for (uint32_t j = 0; j < 4; ++j) fin(a, s[j], dst + i + j * ds, acc + i + j * ds);
          p += 1;
        }
      }
      co += 4;
      continue;
    }
    /* A single channel, interleaved in its block of 4 or plain after the last full block. */
    const int16_t* w = co < full ? c->w + (size_t)(co & ~3u) * c->wco + 2u * (co & 3u)
                                 : c->w + (size_t)co * c->wco;
    const uint32_t step = co < full ? 8u : 2u;
    for (uint32_t p = p_lo; p < p_hi;) {
      const int16_t* x0 = pix(c, oy, ox);
      if (++ox == ow) ox = 0, ++oy;
      const size_t i = o + p - p_lo;
      if (p + 1 < p_hi) {
        const int16_t* x1 = pix(c, oy, ox);
        if (++ox == ow) ox = 0, ++oy;
        int32_t s[2] = {init(a, co, acc + i), init(a, co, acc + i + 1)};
        k1x2(s, x0, x1, w, step, n, k, c->xadv);
        fin(a, s[0], dst + i, acc + i);
        fin(a, s[1], dst + i + 1, acc + i + 1);
        p += 2;
      } else {
        int32_t s = init(a, co, acc + i);
        k1x1(&s, x0, w, step, n, k, c->xadv);
        fin(a, s, dst + i, acc + i);
        p += 1;
      }
    }
    ++co;
  }
}

/* Feature scheme: whole blocks of 4 channels per core when there are enough of them. */
static void split_co(uint32_t cout, int id, int nc, uint32_t* lo, uint32_t* hi) {
  if (cout / 4u >= (uint32_t)nc) {
    bk_split((cout + 3u) / 4u, id, nc, lo, hi);
    *lo *= 4u;
    *hi = *hi * 4u < cout ? *hi * 4u : cout;
  } else {
    bk_split(cout, id, nc, lo, hi);
  }
}

void bk__hwc_run(const bk_conv_args_t* a, int id, int nc) {
  geom_t g;
  geom(a, &g);
  int16_t* x = (int16_t*)a->scratch;
  int16_t* wbuf = x + g.x_elems;
  const int16_t* w = a->w_packed ? a->w : wbuf;
  if (id < nc) {
    relayout_x(a, &g, x, id, nc);
    if (!a->w_packed) relayout_w(a, &g, a->w, wbuf, id, nc);
  }
  rt_team_barrier();
  if (id >= nc) return;
  ctx_t c = {a, &g, x, w, (uint32_t)a->k * g.c2 / 2u, (uint32_t)a->k * a->k * g.c2, g.wp * g.c2};
  const uint32_t hw = (uint32_t)a->out_h * a->out_w;
  /* acc is only touched when not (first && last); a dummy keeps the pointers valid. */
  int32_t* acc = a->acc;
  static int32_t dummy_acc[1];
  if (!a->pool_k) {
    uint32_t c_lo = 0, c_hi = a->cout, p_lo = 0, p_hi = hw;
    if (a->scheme == BK_SCHEME_FEATURE)
      split_co(a->cout, id, nc, &c_lo, &c_hi);
    else
      bk_split(hw, id, nc, &p_lo, &p_hi);
    if (c_lo >= c_hi || p_lo >= p_hi) return;
    const size_t off = (size_t)c_lo * hw + p_lo;
    compute(&c, c_lo, c_hi, p_lo, p_hi, a->out + off, acc ? acc + off : dummy_acc, hw);
    return;
  }
  /* Fused pooling (first && last): conv rows of one pooled row into this core's buffer. */
  const uint32_t pk = a->pool_k, ps = a->pool_stride, ow = a->out_w;
  const uint32_t ph = bk__pooled(a->out_h, pk, ps), pw = bk__pooled(ow, pk, ps);
  int16_t* buf = x + g.x_elems + (a->w_packed ? 0u : g.w_elems) + (size_t)id * POOL_CO * pk * ow;
  uint32_t c_lo = 0, c_hi = a->cout, r_lo = 0, r_hi = ph;
  if (a->scheme == BK_SCHEME_FEATURE)
    split_co(a->cout, id, nc, &c_lo, &c_hi);
  else
    bk_split(ph, id, nc, &r_lo, &r_hi);
  for (uint32_t co = c_lo; co < c_hi; co += POOL_CO) {
    const uint32_t ce = co + POOL_CO < c_hi ? co + POOL_CO : c_hi;
    for (uint32_t r = r_lo; r < r_hi; ++r) {
      compute(&c, co, ce, r * ps * ow, (r * ps + pk) * ow, buf, dummy_acc, pk * ow);
      for (uint32_t j = co; j < ce; ++j)
        bk__pool_rows(buf + (size_t)(j - co) * pk * ow, ow, pk, ps, pw,
                      a->out + ((size_t)j * ph + r) * pw);
    }
  }
}

uint32_t bk__hwc_wsize(const bk_conv_args_t* a) {
  geom_t g;
  geom(a, &g);
  return g.w_elems;
}

void bk__hwc_pack(const bk_conv_args_t* a, const int16_t* src, int16_t* dst, int id, int nc) {
  geom_t g;
  geom(a, &g);
  relayout_w(a, &g, src, dst, id, nc);
}
