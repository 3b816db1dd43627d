/*
 * Convolution with one input channel, 5x5, stride 2 and a fused 2x2/2 max-pool, the whole
 * sum in one call (both arithmetic modes are then the same: one accumulation from
 * (bias << N), one rounding): DroNet's first layer, 32 channels on the 200x200 frame.
 *
 * With one channel the SIMD pairs must come from the window itself. A 5-wide window row
 * fills 3 word pairs with one lane wasted (15 dot products for 25 MAC); here rows go in
 * vertical pairs instead. The tile is re-laid out (by the team, then a barrier) into words
 *   V(pr, c) = (x[2pr][c], x[2pr+1][c])      (two rows of one padded column)
 *   H(pr, c2) = (x[2pr][2c2], x[2pr][2c2+1])  (two columns of the even row)
 * With an even stride a window starts on an even row, so its k rows are k/2 V pair-rows
 * (k words each) plus, for odd k, one H row of (k+1)/2 words: 13 dot products for 25 MAC.
 * Storage: X[group][pair-row][24 int16], a group being 8 padded columns (8 V words, then
 * the 4 H words of the same columns): the rows a block reads are at constant offsets of
 * one pointer per group, so the GAP8 kernel needs only two pointers into X.
 * Weights per pair of output channels (2*nw words, nw = (k/2)*k + (k odd ? (k+1)/2 : 0)):
 * per V pair-row i the even taps of channel 0, of channel 1, then the odd taps of each;
 * then the H taps of each channel. A missing last channel (odd cout) has zero weights.
 *
 * Sums start at (bias << N) + 2^(N-1) (the rounding term added first: wrapping sums do not
 * depend on the order), so that the end of an output is a shift, a clip and the ReLU,
 * all non-decreasing: the fused max-pool takes the maximum of the 32-bit sums first.
 *
 * GAP8: hardware loops over the rows and over the blocks of 2 channels x 2 conv
 * rows x 4 pixels (2 x 2 pooled outputs): 16 sums in registers, per part of the window
 * (V pair-row 0 even taps, odd taps, pair-row 1 even, odd, H row) the part's weights of
 * both channels in registers and the input words streamed once per conv row:
 * 208 pv.sdotsp.h, 82 loads, 49 instructions of init/pooling/stores: 339 cycles for
 * 400 MAC, no load-use stall (body: basic_kernels/tools/gen_c1.py, run by the build). An odd last
 * channel or pooled column takes the C loop over the same layout (the layout and that loop
 * take any k, even stride and pooling; bk__c1_applies() keeps other shapes on conv_hwc.c's
 * kx pairs, which have an assembly kernel for them).
 */
#include <stddef.h>

#include "bk/xpulp.h"
#include "conv_internal.h"

#define C1_GROUP 8u  /* padded columns per group */
#define C1_ENTRY 24u /* int16 per (group, pair-row): 8 V words, 4 H words */

typedef struct {
  uint32_t npr; /* pair-rows */
  uint32_t ng;  /* groups */
  uint32_t gs;  /* int16 elements between groups: npr * C1_ENTRY */
  uint32_t nw;  /* weight words per channel */
  uint32_t npair;
  uint32_t x_elems, w_elems;
} geom_t;

static void geom(const bk_conv_args_t* a, geom_t* g) {
  const uint32_t k = a->k, s = a->stride;
  const uint32_t rows = (a->out_h - 1u) * s + k, cols = (a->out_w - 1u) * s + k;
  g->npr = (rows + 1u) / 2u;
  g->ng = (cols + C1_GROUP - 1u) / C1_GROUP;
  g->gs = g->npr * C1_ENTRY;
  g->nw = (k / 2u) * k + ((k & 1u) ? (k + 1u) / 2u : 0u);
  g->npair = (a->cout + 1u) / 2u;
  g->x_elems = g->ng * g->gs;
  g->w_elems = g->npair * 4u * g->nw;
}

/* The GAP8 block kernel's shape. (The layout and the C loop take any k and even stride, but
 * without a kernel of their own they are slower than the kx pairs of conv_hwc.c.) */
int bk__c1_applies(const bk_conv_args_t* a) {
  return a->cin == 1 && a->k == 5 && a->stride == 2 && a->pool_k == 2 && a->pool_stride == 2 &&
         a->first && a->last;
}

uint32_t bk__c1_scratch(const bk_conv_args_t* a) {
  geom_t g;
  geom(a, &g);
  return (g.x_elems + (a->w_packed ? 0u : g.w_elems)) * 2u;
}

uint32_t bk__c1_wsize(const bk_conv_args_t* a) {
  geom_t g;
  geom(a, &g);
  return g.w_elems;
}

/* Word index, within a channel pair's weights, of V tap (i, t) and H tap h of channel c. */
static inline uint32_t wv_idx(uint32_t k, uint32_t c, uint32_t i, uint32_t t) {
  const uint32_t ke = (k + 1u) / 2u, ko = k / 2u;
  return i * 2u * k + ((t & 1u) ? 2u * ke + c * ko + t / 2u : c * ke + t / 2u);
}
static inline uint32_t wh_idx(uint32_t k, uint32_t c, uint32_t h) {
  return (k / 2u) * 2u * k + c * ((k + 1u) / 2u) + h;
}

/* The words of one channel pair in order (w1 NULL: a zero channel). */
static void pack_pair(const int16_t* w0, const int16_t* w1, uint32_t k, int16_t* d) {
  for (uint32_t i = 0; i < k / 2u; ++i)
    for (uint32_t par = 0; par < 2; ++par)
      for (uint32_t c = 0; c < 2; ++c) {
        const int16_t* r = c ? w1 : w0;
        if (!r) {
          for (uint32_t t = par; t < k; t += 2, d += 2) bk_st2(d, 0);
          continue;
        }
        r += 2u * i * k;
        for (uint32_t t = par; t < k; t += 2, d += 2)
          bk_st2(d, bk_pack2((uint16_t)r[k + t], (uint16_t)r[t]));
      }
  if (k & 1u)
    for (uint32_t c = 0; c < 2; ++c) {
      const int16_t* r = c ? w1 : w0;
      for (uint32_t h = 0; h < k; h += 2, d += 2) {
        const uint16_t l = r ? (uint16_t)r[(k - 1u) * k + h] : 0;
        const uint16_t u = r && h + 1u < k ? (uint16_t)r[(k - 1u) * k + h + 1u] : 0;
        bk_st2(d, bk_pack2(u, l));
      }
    }
}

static void pack_w(const bk_conv_args_t* a, const geom_t* g, const int16_t* src, int16_t* dst,
                   int id, int nc) {
  uint32_t lo, hi;
  bk_split(g->npair, id, nc, &lo, &hi);
  const uint32_t k = a->k, kk = k * k;
  for (uint32_t p = lo; p < hi; ++p) {
    const int16_t* w0 = src + (size_t)(2u * p) * kk;
    pack_pair(w0, 2u * p + 1u < a->cout ? w0 + kk : NULL, k, dst + (size_t)p * 4u * g->nw);
  }
}

void bk__c1_pack(const bk_conv_args_t* a, const int16_t* src, int16_t* dst, int id, int nc) {
  geom_t g;
  geom(a, &g);
  pack_w(a, &g, src, dst, id, nc);
}

/* (a.hi, b.hi): the high halves of two words (pv.shuffle2.h, with a as the old value). */
static inline bk_v2_t hi_halves(bk_v2_t a, bk_v2_t b) {
#ifdef __riscv
  __asm__(".insn r 0x57, 0, 0x64, %0, %1, %2" : "+r"(a) : "r"(b), "r"(0x00030001u));
  return a;
#else
  return (b & 0xFFFF0000u) | (a >> 16);
#endif
}

/* One entry of X, any case: pair-row of rows r0, r1 (NULL: padding), padded columns from c0. */
static void entry(int16_t* e, const int16_t* r0, const int16_t* r1, int c0, int iw) {
  for (uint32_t i = 0; i < C1_ENTRY; i += 2) bk_st2(e + i, 0);
  const int m0 = c0 < 0 ? -c0 : 0, m1 = c0 + (int)C1_GROUP <= iw ? (int)C1_GROUP : iw - c0;
  for (int m = m0; m < m1; ++m) {
    const int16_t v0 = r0 ? r0[c0 + m] : 0;
    e[2 * m] = v0;
    e[2 * m + 1] = r1 ? r1[c0 + m] : 0;
    e[2 * (int)C1_GROUP + m] = v0;
  }
}

/* n entries inside the tile's columns, from word-aligned s0, s1 (rows 2pr, 2pr+1; zeros
 * for padding when has0 / has1 is 0): 8 word loads and 12 word stores each. */
static inline void entries_inner(int16_t* e, const int16_t* s0, const int16_t* s1, uint32_t n,
                                 uint32_t gs, int has0, int has1) {
  for (uint32_t j = 0; j < n; ++j, e += gs, s0 += C1_GROUP, s1 += C1_GROUP) {
    bk_v2_t u[4], v[4];
    for (uint32_t i = 0; i < 4; ++i) {
      u[i] = has0 ? bk_ld2(s0 + 2u * i) : 0u;
      v[i] = has1 ? bk_ld2(s1 + 2u * i) : 0u;
    }
    for (uint32_t i = 0; i < 4; ++i) bk_st2(e + 2u * C1_GROUP + 2u * i, u[i]);
    for (uint32_t i = 0; i < 4; ++i) {
      bk_st2(e + 4u * i, bk_pack2(v[i], u[i]));
      bk_st2(e + 4u * i + 2u, hi_halves(u[i], v[i]));
    }
  }
}

/* X from the tile; the team splits the (pair-row, group) entries. */
static void relayout_x(const bk_conv_args_t* a, const geom_t* g, int16_t* x, int id, int nc) {
  uint32_t lo, hi;
  bk_split(g->npr * g->ng, id, nc, &lo, &hi);
  if (lo >= hi) return;
  const int iw = a->in_w, pl = a->pad_left;
  /* Groups [g_in0, g_in1) lie inside the tile's columns. */
  const uint32_t g_in0 = ((uint32_t)pl + C1_GROUP - 1u) / C1_GROUP;
  const uint32_t g_in1 = (uint32_t)(iw + pl) >= C1_GROUP ? (uint32_t)(iw + pl) / C1_GROUP : 0u;
  uint32_t pr = lo / g->ng, gi = lo % g->ng;
  for (uint32_t u = lo; u < hi; gi = 0, ++pr) {
    const uint32_t g_end = gi + (hi - u) < g->ng ? gi + (hi - u) : g->ng;
    u += g_end - gi;
    const int y0 = (int)(2u * pr) - a->pad_top, y1 = y0 + 1;
    const int16_t* r0 = y0 >= 0 && y0 < a->in_h ? a->in + (size_t)y0 * iw : NULL;
    const int16_t* r1 = y1 >= 0 && y1 < a->in_h ? a->in + (size_t)y1 * iw : NULL;
    int16_t* e = x + (size_t)gi * g->gs + (size_t)pr * C1_ENTRY;
    /* Word-aligned rows (a missing one is zeros): the groups inside the columns in words. */
    const uintptr_t mis = ((r0 ? (uintptr_t)r0 : 0u) - 2u * (uintptr_t)pl) |
                          ((r1 ? (uintptr_t)r1 : 0u) - 2u * (uintptr_t)pl);
    if ((r0 || r1) && (mis & 3u) == 0) {
      const uint32_t ga = gi > g_in0 ? gi : g_in0, gb = g_end < g_in1 ? g_end : g_in1;
      if (ga < gb) {
        for (; gi < ga; ++gi, e += g->gs) entry(e, r0, r1, (int)(gi * C1_GROUP) - pl, iw);
        const int c0 = (int)(ga * C1_GROUP) - pl;
        if (r0 && r1)
          entries_inner(e, r0 + c0, r1 + c0, gb - ga, g->gs, 1, 1);
        else if (r0)
          entries_inner(e, r0 + c0, r0 + c0, gb - ga, g->gs, 1, 0);
        else
          entries_inner(e, r1 + c0, r1 + c0, gb - ga, g->gs, 0, 1);
        e += (size_t)(gb - ga) * g->gs;
        gi = gb;
      }
    }
    for (; gi < g_end; ++gi, e += g->gs) entry(e, r0, r1, (int)(gi * C1_GROUP) - pl, iw);
  }
}

/* ---- compute -------------------------------------------------------------------------- */
typedef struct {
  const bk_conv_args_t* a;
  const geom_t* g;
  const int16_t* x;
  const int16_t* w;
} ctx_t;

static inline int32_t start(const bk_conv_args_t* a, uint32_t co) {
  const int n = a->shift;
  const int32_t b = bk_wshl(a->bias ? a->bias[co] : 0, n);
  return n ? bk_wadd(b, (int32_t)1 << (n - 1)) : b;
}

static inline int16_t fin(const bk_conv_args_t* a, int32_t v) {
  int32_t r = BK_CLIP(v >> a->shift, 16);
  return (int16_t)(a->relu ? bk_max(r, 0) : r);
}

/* The 32-bit sum of output (co, oy, ox), from s0. */
static int32_t sum_px(const ctx_t* c, uint32_t co, uint32_t oy, uint32_t ox, int32_t s0) {
  const uint32_t k = c->a->k, gs = c->g->gs, ch = co & 1u;
  const int16_t* w = c->w + (size_t)(co >> 1) * 4u * c->g->nw;
  const uint32_t pr0 = oy * c->a->stride / 2u, col0 = ox * c->a->stride;
  int32_t s = s0;
  for (uint32_t i = 0; i < k / 2u; ++i) {
    const int16_t* row = c->x + (size_t)(pr0 + i) * C1_ENTRY;
    for (uint32_t t = 0; t < k; ++t) {
      const uint32_t col = col0 + t;
      s = bk_sdotsp2(s, bk_ld2(row + (col / C1_GROUP) * gs + 2u * (col % C1_GROUP)),
                     bk_ld2(w + 2u * wv_idx(k, ch, i, t)));
    }
  }
  if (k & 1u) {
    const int16_t* row = c->x + (size_t)(pr0 + k / 2u) * C1_ENTRY + 2u * C1_GROUP;
    for (uint32_t h = 0; h < (k + 1u) / 2u; ++h) {
      const uint32_t c2 = col0 / 2u + h;
      s = bk_sdotsp2(s, bk_ld2(row + (c2 / 4u) * gs + 2u * (c2 % 4u)),
                     bk_ld2(w + 2u * wh_idx(k, ch, h)));
    }
  }
  return s;
}

/* Final output row r of channel co, columns [q_lo, q_hi), into dst (the row's start). */
static void row_generic(const ctx_t* c, uint32_t co, uint32_t r, uint32_t q_lo, uint32_t q_hi,
                        int16_t* dst) {
  const bk_conv_args_t* a = c->a;
  const int32_t s0 = start(a, co);
  const uint32_t pk = a->pool_k, ps = a->pool_stride;
  for (uint32_t q = q_lo; q < q_hi; ++q) {
    int32_t m;
    if (!pk) {
      m = sum_px(c, co, r, q, s0);
    } else {
      m = INT32_MIN;
      for (uint32_t dy = 0; dy < pk; ++dy)
        for (uint32_t dx = 0; dx < pk; ++dx)
          m = bk_max(m, sum_px(c, co, r * ps + dy, q * ps + dx, s0));
    }
    dst[q] = fin(a, m);
  }
}

#ifdef __riscv
/* C1_BODY(CF), C1_BODY_LEN: the block body, generated at build time by tools/gen_c1.py. */
#include "conv_c1_gap8.h"
#endif

/* The block kernel's arguments (offsets fixed: the assembly reads them). */
typedef struct {
  const int16_t* x; /* 0: group 0, pair-row 2r of the first pooled row r */
  int32_t nrows;    /* 4: pooled rows (>= 1) */
  const int16_t* w; /* 8: the channel pair's weights */
  int16_t* out;     /* 12: pooled row r of the first channel */
  int32_t d;        /* 16: bytes from the first channel's outputs to the second's */
  int32_t g;        /* 20: bytes between groups */
  int32_t n;        /* 24: shift */
  int32_t b0, b1;   /* 28, 32: starting sums */
  int32_t nb;       /* 36: blocks per row (>= 1) */
  int32_t xadv;     /* 40: bytes from the group after a row's last block to the next row */
  int32_t oadv;     /* 44: bytes from the output after a row's last block to the next row */
} rows_t;

#ifdef __riscv
/* 28 registers are live in the loop: the statement takes one pointer to its arguments,
 * copies the per-block ones to its stack frame and names every register itself. Loop 1
 * runs over the pooled rows, loop 0 over the blocks of a row. */
#define C1_ROWS_ASM(t, CF)                                                                        \
  do {                                                                                            \
    register rows_t* a0_ __asm__("a0") = (t);                                                     \
    __asm__ volatile(                                                                           \
        "addi sp, sp, -32\n"                                                                    \
        "lw t0, 16(a0)\n lw t1, 20(a0)\n lw t2, 24(a0)\n lw t3, 28(a0)\n lw t4, 32(a0)\n"      \
        "sw t0, 0(sp)\n sw t1, 4(sp)\n sw t2, 8(sp)\n sw t3, 12(sp)\n sw t4, 16(sp)\n"         \
        "lw t0, 36(a0)\n lw t1, 40(a0)\n lw t2, 44(a0)\n lw a3, 12(a0)\n lw a2, 8(a0)\n"       \
        "sw t0, 20(sp)\n sw t1, 24(sp)\n sw t2, 28(sp)\n lw t0, 4(a0)\n lw a0, 0(a0)\n"        \
        ".balign 4\n.option push\n.option norvc\n"                                              \
        ".insn i 0x7b, 4, x1, t0, %[olen]\n"                                                    \
        "lw t1, 4(sp)\n"                                                                        \
        "lw t0, 20(sp)\n"                                                                       \
        "add a1, a0, t1\n"                                                                      \
        ".insn i 0x7b, 4, x0, t0, %[ilen]\n" C1_BODY(CF) "lw t1, 24(sp)\n"                      \
        "lw t2, 28(sp)\n"                                                                       \
        "add a0, a0, t1\n"                                                                      \
        "add a3, a3, t2\n"                                                                      \
        ".option pop\n"                                                                         \
        "addi sp, sp, 32\n"                                                                     \
        : "+r"(a0_)                                                                             \
        : [ilen] "i"(2 * C1_BODY_LEN), [olen] "i"(2 * (C1_BODY_LEN + 8))                       \
        : "ra", "t0", "t1", "t2", "t3", "t4", "t5", "t6", "s0", "s1", "s2", "s3", "s4", "s5",  \
          "s6", "s7", "s8", "s9", "s10", "s11", "a1", "a2", "a3", "a4", "a5", "a6", "a7",       \
          "memory"); \
  } while (0)
static void rows_k5p2_relu(rows_t* t) {
  C1_ROWS_ASM(t, "2");
}
static void rows_k5p2_plain(rows_t* t) {
  C1_ROWS_ASM(t, "1");
}
static void rows_k5p2(rows_t* t, int relu) {
  if (relu)
    rows_k5p2_relu(t);
  else
    rows_k5p2_plain(t);
}
#else
/* The same blocks in C (same layout, offsets, pointer steps and arithmetic). */
static void rows_k5p2(rows_t* t, int relu) {
  const int16_t* xa = t->x;
  const int32_t gs = t->g / 2, d = t->d / 2;
  int16_t* o = t->out;
  for (int32_t r = 0; r < t->nrows; ++r) {
    const int16_t* xb = xa + gs;
    for (int32_t b = 0; b < t->nb; ++b) {
      int32_t s[2][2][4]; /* [conv row][channel][pixel] */
      for (uint32_t rho = 0; rho < 2; ++rho)
        for (uint32_t c = 0; c < 2; ++c)
          for (uint32_t p = 0; p < 4; ++p) {
            int32_t v = c ? t->b1 : t->b0;
            for (uint32_t i = 0; i < 2; ++i)
              for (uint32_t tap = 0; tap < 5; ++tap) {
                const uint32_t m = 2u * p + tap, e = (rho + i) * C1_ENTRY;
                const int16_t* xw = m < 8 ? xa + e + 2u * m : xb + e + 2u * (m - 8u);
                v = bk_sdotsp2(v, bk_ld2(xw), bk_ld2(t->w + 2u * wv_idx(5, c, i, tap)));
              }
            for (uint32_t h = 0; h < 3; ++h) {
              const uint32_t m = p + h, e = (rho + 2u) * C1_ENTRY + 2u * C1_GROUP;
              const int16_t* xw = m < 4 ? xa + e + 2u * m : xb + e + 2u * (m - 4u);
              v = bk_sdotsp2(v, bk_ld2(xw), bk_ld2(t->w + 2u * wh_idx(5, c, h)));
            }
            s[rho][c][p] = v;
          }
      for (uint32_t c = 0; c < 2; ++c)
        for (uint32_t q = 0; q < 2; ++q) {
          int32_t m = bk_max(bk_max(s[0][c][2 * q], s[0][c][2 * q + 1]),
                             bk_max(s[1][c][2 * q], s[1][c][2 * q + 1]));
          m = BK_CLIP(m >> t->n, 16);
          o[c * d + q] = (int16_t)(relu ? bk_max(m, 0) : m);
        }
      o += 2;
      xa = xb;
      xb += gs;
    }
    xa += t->xadv / 2;
    o += t->oadv / 2;
  }
}
#endif

/* Channels 2p, 2p+1 of final output rows [r_lo, r_hi), all columns. */
static void seg(const ctx_t* c, uint32_t p, uint32_t r_lo, uint32_t r_hi, uint32_t ow_f,
                uint32_t oh_f) {
  const bk_conv_args_t* a = c->a;
  const uint32_t co = 2u * p, plane = oh_f * ow_f;
  int16_t* dst = a->out + (size_t)co * plane;
  uint32_t q0 = 0;
  if (a->k == 5 && a->stride == 2 && a->pool_k == 2 && a->pool_stride == 2 && co + 1u < a->cout &&
      ow_f >= 2) {
    rows_t t;
    const uint32_t nb = ow_f / 2u;
    t.x = c->x + (size_t)(2u * r_lo) * C1_ENTRY;
    t.nrows = (int32_t)(r_hi - r_lo);
    t.w = c->w + (size_t)p * 4u * c->g->nw;
    t.out = dst + (size_t)r_lo * ow_f;
    t.d = (int32_t)(plane * 2u);
    t.g = (int32_t)(c->g->gs * 2u);
    t.n = a->shift;
    t.b0 = start(a, co);
    t.b1 = start(a, co + 1u);
    t.nb = (int32_t)nb;
    t.xadv = (int32_t)(2u * C1_ENTRY * 2u) - (int32_t)nb * t.g;
    t.oadv = (int32_t)(ow_f * 2u) - (int32_t)nb * 4;
    rows_k5p2(&t, a->relu);
    q0 = 2u * nb;
    if (q0 == ow_f) return;
  }
  for (uint32_t r = r_lo; r < r_hi; ++r) {
    row_generic(c, co, r, q0, ow_f, dst + (size_t)r * ow_f);
    if (co + 1u < a->cout) row_generic(c, co + 1u, r, q0, ow_f, dst + plane + (size_t)r * ow_f);
  }
}

void bk__c1_run(const bk_conv_args_t* a, int id, int nc) {
  geom_t g;
  geom(a, &g);
  int16_t* x = (int16_t*)a->scratch;
  int16_t* wbuf = x + g.x_elems;
  if (id < nc) {
    relayout_x(a, &g, x, id, nc);
    if (!a->w_packed) pack_w(a, &g, a->w, wbuf, id, nc);
  }
  rt_team_barrier();
  if (id >= nc) return;
  const ctx_t c = {a, &g, x, a->w_packed ? a->w : wbuf};
  const uint32_t pk = a->pool_k, ps = a->pool_stride;
  const uint32_t oh_f = pk ? bk__pooled(a->out_h, pk, ps) : a->out_h;
  const uint32_t ow_f = pk ? bk__pooled(a->out_w, pk, ps) : a->out_w;
  uint32_t lo, hi;
  /* Feature: whole channel pairs per core when there are enough; spatial: whole rows of all
   * pairs when there are enough. Else the team splits the (pair, row) items, pair-major. */
  if (a->scheme == BK_SCHEME_FEATURE && g.npair >= (uint32_t)nc) {
    bk_split(g.npair, id, nc, &lo, &hi);
    for (uint32_t p = lo; p < hi; ++p) seg(&c, p, 0, oh_f, ow_f, oh_f);
    return;
  }
  if (a->scheme == BK_SCHEME_SPATIAL && oh_f >= (uint32_t)nc) {
    bk_split(oh_f, id, nc, &lo, &hi);
    for (uint32_t p = 0; p < g.npair; ++p) seg(&c, p, lo, hi, ow_f, oh_f);
    return;
  }
  bk_split(g.npair * oh_f, id, nc, &lo, &hi);
  if (lo >= hi) return;
  for (uint32_t p = lo / oh_f, r = lo % oh_f, it = lo; it < hi; ++p, r = 0) {
    const uint32_t r_hi = r + (hi - it) < oh_f ? r + (hi - it) : oh_f;
    seg(&c, p, r, r_hi, ow_f, oh_f);
    it += r_hi - r;
  }
}
