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
  uint32_t nch; /* channels in X: cin (1) or the depthwise channels */
  uint32_t hp;  /* rows of X per channel */
  uint32_t wpe; /* bytes per row */
  uint32_t nw;  /* words per window row and offset in W */
  uint32_t wco; /* weight bytes per output channel: 4 offsets x kh x nw words (+ 5 V words) */
  uint32_t x_bytes, w_bytes;
  int v4;           /* the first-layer V view (5x5/2 + pool 2x2/2, one input channel) */
  uint32_t vw;      /* words per V row */
  uint32_t v_bytes; /* V[out_h][vw] */
} rgeom_t;

static void rgeom(const bk8_conv_args_t* a, rgeom_t* g) {
  const uint32_t hp = (uint32_t)a->pad_top + a->in_h + a->pad_bottom;
  const uint32_t hn = (a->out_h - 1u) * a->stride_h + a->kh;
  const uint32_t wp = (uint32_t)a->pad_left + a->in_w + a->pad_right;
  /* The words of the last window end by (ow-1)*sw + 3 + kw. */
  /* 16 bytes of slack: the pooled stride-2 blocks read whole 8-column blocks. */
  const uint32_t need = (a->out_w - 1u) * a->stride_w + 3u + a->kw + 16u;
  g->nch = a->depthwise ? a->cin : 1u;
  g->hp = hp < hn ? hp : hn;
  g->wpe = ((wp > need ? wp : need) + 3u) & ~3u;
  g->nw = (3u + a->kw + 3u) / 4u;
  g->wco = 4u * a->kh * g->nw * 4u;
  g->v4 = bk8__c1v_applies(a);
  g->vw = g->v_bytes = 0;
  if (g->v4) {
    /* A block reads 19 V words from 16m; the last (partial) block is computed whole. */
    g->vw = bk8__c1v_words(a);
    g->v_bytes = (uint32_t)a->out_h * g->vw * 4u;
    g->wco += 20u;
  }
  g->x_bytes = g->nch * g->hp * g->wpe;
  g->w_bytes = (uint32_t)a->cout * g->wco;
}

/* The input channel of output channel co: depthwise with a channel multiplier cout / cin. */
static inline uint32_t in_channel(const bk8_conv_args_t* a, uint32_t co) {
  return a->depthwise ? co / (uint32_t)(a->cout / a->cin) : 0u;
}

static uint32_t pool_buf_words(const bk8_conv_args_t* a) {
  return a->pool_k ? (uint32_t)a->pool_k * a->out_w : 0u;
}

uint32_t bk8__row_scratch(const bk8_conv_args_t* a) {
  rgeom_t g;
  rgeom(a, &g);
  return g.x_bytes + (a->w_packed ? 0u : g.w_bytes) + bk8__conv_team(a) * pool_buf_words(a) * 4u +
         g.v_bytes;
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
            if (kx >= 0 && kx < (int)kw)
              v |= (uint32_t)(uint8_t)s[ky * kw + (uint32_t)kx] << (8 * j);
          }
          bk_st4(d, v);
        }
    if (g->v4) /* the V words (at BK8_C1V_WOFF), word kx: the taps of rows 0..3 in column kx */
      for (uint32_t kx = 0; kx < 5; ++kx, d += 4)
        bk_st4(d, (uint32_t)(uint8_t)s[kx] | (uint32_t)(uint8_t)s[5 + kx] << 8 |
                      (uint32_t)(uint8_t)s[10 + kx] << 16 | (uint32_t)(uint8_t)s[15 + kx] << 24);
  }
}

void bk8__row_pack(const bk8_conv_args_t* a, const int8_t* src, int8_t* dst, int id, int nc) {
  rgeom_t g;
  rgeom(a, &g);
  relayout_w(a, &g, src, dst, id, nc);
}

/* One padded row: pl zeros, the n bytes of src, zeros up to wpe (a multiple of 4); the
 * words that lie inside src are single (possibly misaligned) word loads. */
static void copy_row(uint8_t* row, const uint8_t* src, uint32_t pl, uint32_t n, uint32_t wpe) {
  const uint32_t nwords = wpe / 4u, end = pl + n;
  uint32_t i = 0;
  for (; 4u * i + 4u <= pl; ++i) bk_st4(row + 4u * i, 0);
  if (4u * i < pl) { /* padding, then the first bytes of the map */
    uint32_t v = 0;
    for (uint32_t c = pl; c < 4u * i + 4u && c < end; ++c)
      v |= (uint32_t)src[c - pl] << (8 * (c & 3u));
    bk_st4(row + 4u * i, v);
    ++i;
  }
  const uint32_t i1 = end / 4u; /* words [i, i1) lie inside the map */
  if (i < i1) {
    const uint8_t* s0 = src + 4u * i - pl;
    uint32_t* d = (uint32_t*)(void*)(row + 4u * i);
    const uint32_t nw = i1 - i;
#ifdef __riscv
    /* p.lw (misaligned: two transactions), p.sw: a hardware loop of 2 instructions. */
    __asm__ volatile(
        ".balign 4\n.option push\n.option norvc\n"
        ".insn i 0x7b, 4, x0, %[n], 4\n" /* lp.setup L0, n: 2 instructions */
        ".insn i 0x0b, 2, t0, %[s], 4\n" /* p.lw t0, 4(s!) */
        ".insn s 0x2b, 2, t0, 4(%[d])\n" /* p.sw t0, 4(d!) */
        ".option pop\n"
        : [s] "+r"(s0), [d] "+r"(d)
        : [n] "r"(nw)
        : "t0", "memory");
#else
    for (uint32_t j = 0; j < nw; ++j) {
      uint32_t v;
      __builtin_memcpy(&v, s0 + 4u * j, 4);
      d[j] = v;
    }
#endif
    i = i1;
  }
  if (i < nwords && 4u * i < end) { /* the last bytes of the map, then padding */
    uint32_t v = 0;
    for (uint32_t c = 4u * i; c < end; ++c) v |= (uint32_t)src[c - pl] << (8 * (c & 3u));
    bk_st4(row + 4u * i, v);
    ++i;
  }
  for (; i < nwords; ++i) bk_st4(row + 4u * i, 0);
}

static __attribute__((noinline)) void relayout_x(const bk8_conv_args_t* a, const rgeom_t* g,
                                                 uint8_t* x, int id, int nc) {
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
    copy_row(row, in + ((size_t)c * a->in_h + (uint32_t)iy) * iw, pl, w, g->wpe);
  }
}

typedef struct {
  const bk8_conv_args_t* a;
  const rgeom_t* g;
  const uint8_t* x;
  const int8_t* w;
  int u;
} rctx_t;

/* Stride 2, 2 <= kw <= 6 (nw >= 2), 8 pixels from an even ox: 5 input words and 4 weight words per
 * window row (the o = 0 and o = 2 sets), 16 dot products. */
static inline __attribute__((always_inline)) void block8_s2(int u, int32_t s[8], const uint8_t* x,
                                                            const uint8_t* w0, const uint8_t* w2,
                                                            uint32_t kh, uint32_t wpe,
                                                            uint32_t wrow) {
  int32_t s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3], s4 = s[4], s5 = s[5], s6 = s[6], s7 = s[7];
  for (uint32_t ky = 0; ky < kh; ++ky, x += wpe, w0 += wrow, w2 += wrow) {
    const uint32_t a0 = bk_ld4(w0), a1 = bk_ld4(w0 + 4), b0 = bk_ld4(w2), b1 = bk_ld4(w2 + 4);
    const uint32_t x0 = bk_ld4(x), x1 = bk_ld4(x + 4), x2 = bk_ld4(x + 8), x3 = bk_ld4(x + 12),
                   x4 = bk_ld4(x + 16);
    s0 = bk8_dot4(u, bk8_dot4(u, s0, x0, a0), x1, a1);
    s1 = bk8_dot4(u, bk8_dot4(u, s1, x0, b0), x1, b1);
    s2 = bk8_dot4(u, bk8_dot4(u, s2, x1, a0), x2, a1);
    s3 = bk8_dot4(u, bk8_dot4(u, s3, x1, b0), x2, b1);
    s4 = bk8_dot4(u, bk8_dot4(u, s4, x2, a0), x3, a1);
    s5 = bk8_dot4(u, bk8_dot4(u, s5, x2, b0), x3, b1);
    s6 = bk8_dot4(u, bk8_dot4(u, s6, x3, a0), x4, a1);
    s7 = bk8_dot4(u, bk8_dot4(u, s7, x3, b0), x4, b1);
  }
  s[0] = s0, s[1] = s1, s[2] = s2, s[3] = s3, s[4] = s4, s[5] = s5, s[6] = s6, s[7] = s7;
}

/* The 2x2/2-pooled block of the stride-2 path: conv rows at x0 and x1, 8 pixels each from
 * an even ox, 16 sums from 0 (the bias is added after the max, which it commutes with),
 * pooled in registers into m[4]. */
static inline __attribute__((always_inline)) void pool8_s2(int u, int32_t m[4], const uint8_t* x0,
                                                           const uint8_t* x1, const uint8_t* w0,
                                                           const uint8_t* w2, uint32_t kh,
                                                           uint32_t wpe, uint32_t wrow) {
  int32_t a[8] = {0, 0, 0, 0, 0, 0, 0, 0}, b[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (uint32_t ky = 0; ky < kh; ++ky, x0 += wpe, x1 += wpe, w0 += wrow, w2 += wrow) {
    const uint32_t e0 = bk_ld4(w0), e1 = bk_ld4(w0 + 4), o0 = bk_ld4(w2), o1 = bk_ld4(w2 + 4);
    uint32_t p = bk_ld4(x0), q = bk_ld4(x1);
    for (int j = 0; j < 4; ++j) {
      const uint32_t pn = bk_ld4(x0 + 4 * j + 4), qn = bk_ld4(x1 + 4 * j + 4);
      a[2 * j] = bk8_dot4(u, bk8_dot4(u, a[2 * j], p, e0), pn, e1);
      a[2 * j + 1] = bk8_dot4(u, bk8_dot4(u, a[2 * j + 1], p, o0), pn, o1);
      b[2 * j] = bk8_dot4(u, bk8_dot4(u, b[2 * j], q, e0), qn, e1);
      b[2 * j + 1] = bk8_dot4(u, bk8_dot4(u, b[2 * j + 1], q, o0), qn, o1);
      p = pn, q = qn;
    }
  }
  for (int j = 0; j < 4; ++j)
    m[j] = bk_max(bk_max(a[2 * j], a[2 * j + 1]), bk_max(b[2 * j], b[2 * j + 1]));
}

#ifdef __riscv
/* The pooled row of the stride-2 path in one statement (nw == 2): per block of 8 conv
 * columns x 2 conv rows, 16 sums from 0 in registers, per window row 4 weight words (the o =
 * 0 and o = 2 sets, post-increment), 5 input words of each conv row streamed through 4
 * registers, 32 dot products: 48 instructions per 80 MAC in a hardware loop over kh; then
 * 12 p.max give the block's 4 pooled sums, requantised and stored as bytes (rq.fast), else
 * stored as int32 for C. */
typedef struct {
  const uint8_t* x0; /* conv row 0, column 0 of the block (advanced by the statement) */
  const uint8_t* x1; /* conv row 1 */
  const uint8_t* w0; /* offset-0 weights [kh][2] */
  const uint8_t* w2; /* offset-2 weights */
  uint32_t kh, wpe, nblk;
  void* dst;   /* 4 bytes (rq.fast) or 4 int32 pooled sums per block */
  bk8_rq_t rq; /* at 32: m, rnd, sh, fast */
  int32_t bias, lo, hi;
} p8_t;
/* bias, mulh, rounding, shift, clamp of one pooled sum (rq fast: n >= 33) */
#define PRQ(r)                                                                          \
  "add " r ", " r ", t4\n mulh " r ", " r ", t1\n add " r ", " r ", t2\n sra " r ", " r \
  ", t3\n"                                                                              \
  ".insn r 0x33, 6, 0x02, " r ", " r ", t5\n .insn r 0x33, 4, 0x02, " r ", " r ", t6\n"
#define PDOT(d, a, b, f) ".insn r 0x57, 1, " #f ", " d ", " a ", " b "\n"
#define PJ(sa, sb, ta, tb, p, q, pn, qn, f) \
  PDOT(sa, p, "t2", f)                      \
  PDOT(sa, pn, "t3", f)                     \
  PDOT(sb, p, "t4", f)                      \
  PDOT(sb, pn, "t5", f)                     \
  PDOT(ta, q, "t2", f) PDOT(ta, qn, "t3", f) PDOT(tb, q, "t4", f) PDOT(tb, qn, "t5", f)
#define POOL8_BODY(f)                  \
  register p8_t* a0 __asm__("a0") = t; \
  __asm__ volatile(                                                                            \
      "addi sp, sp, -16\n sw a0, 12(sp)\n sw tp, 8(sp)\n lw tp, 20(a0)\n"                       \
      ".balign 4\n.option push\n.option norvc\n"                                               \
      "1:\n"                                                                                   \
      "li s0, 0\n li s1, 0\n li s2, 0\n li s3, 0\n li s4, 0\n li s5, 0\n li s6, 0\n li s7, 0\n"  \
      "li s8, 0\n li s9, 0\n li s10, 0\n li s11, 0\n li a4, 0\n li a5, 0\n li a6, 0\n li a7, 0\n" \
      "lw t0, 16(a0)\n lw a2, 8(a0)\n lw a3, 12(a0)\n lw a1, 4(a0)\n lw a0, 0(a0)\n"            \
      ".insn i 0x7b, 4, x0, t0, 96\n" /* lp.setup L0, kh: 48 instructions */                   \
      ".insn i 0x0b, 2, t2, a2, 4\n .insn i 0x0b, 2, t3, a2, 4\n"                               \
      ".insn i 0x0b, 2, t4, a3, 4\n .insn i 0x0b, 2, t5, a3, 4\n"                               \
      "lw t0, 0(a0)\n lw t1, 0(a1)\n lw t6, 4(a0)\n lw ra, 4(a1)\n"                             \
      PJ("s0", "s1", "s8", "s9", "t0", "t1", "t6", "ra", f)                                    \
      "lw t0, 8(a0)\n lw t1, 8(a1)\n"                                                          \
      PJ("s2", "s3", "s10", "s11", "t6", "ra", "t0", "t1", f)                                  \
      "lw t6, 12(a0)\n lw ra, 12(a1)\n"                                                        \
      PJ("s4", "s5", "a4", "a5", "t0", "t1", "t6", "ra", f)                                    \
      "lw t0, 16(a0)\n lw t1, 16(a1)\n"                                                        \
      PJ("s6", "s7", "a6", "a7", "t6", "ra", "t0", "t1", f)                                    \
      "add a0, a0, tp\n add a1, a1, tp\n"                                                      \
      "lw a0, 12(sp)\n"                                                                        \
      ".insn r 0x33, 6, 0x02, s0, s0, s1\n .insn r 0x33, 6, 0x02, s8, s8, s9\n"                \
      ".insn r 0x33, 6, 0x02, s0, s0, s8\n"                                                    \
      ".insn r 0x33, 6, 0x02, s2, s2, s3\n .insn r 0x33, 6, 0x02, s10, s10, s11\n"             \
      ".insn r 0x33, 6, 0x02, s2, s2, s10\n"                                                   \
      ".insn r 0x33, 6, 0x02, s4, s4, s5\n .insn r 0x33, 6, 0x02, a4, a4, a5\n"                \
      ".insn r 0x33, 6, 0x02, s4, s4, a4\n"                                                    \
      ".insn r 0x33, 6, 0x02, s6, s6, s7\n .insn r 0x33, 6, 0x02, a6, a6, a7\n"                \
      ".insn r 0x33, 6, 0x02, s6, s6, a6\n"                                                    \
      "lw t0, 28(a0)\n lw t1, 44(a0)\n bnez t1, 4f\n"                                        \
      "sw s0, 0(t0)\n sw s2, 4(t0)\n sw s4, 8(t0)\n sw s6, 12(t0)\n addi t0, t0, 16\n j 5f\n"    \
      "4:\n lw t1, 32(a0)\n lw t2, 36(a0)\n lw t3, 40(a0)\n lw t4, 48(a0)\n lw t5, 52(a0)\n"     \
      "lw t6, 56(a0)\n" PRQ("s0") PRQ("s2") PRQ("s4") PRQ("s6")                                 \
      "sb s0, 0(t0)\n sb s2, 1(t0)\n sb s4, 2(t0)\n sb s6, 3(t0)\n addi t0, t0, 4\n"            \
      "5:\n sw t0, 28(a0)\n"                                                                   \
      "lw t0, 0(a0)\n lw t1, 4(a0)\n addi t0, t0, 16\n addi t1, t1, 16\n"                      \
      "sw t0, 0(a0)\n sw t1, 4(a0)\n"                                                          \
      "lw t0, 24(a0)\n addi t0, t0, -1\n sw t0, 24(a0)\n bnez t0, 1b\n"                        \
      ".option pop\n"                                                                          \
      "lw tp, 8(sp)\n addi sp, sp, 16\n"                                                       \
      : "+r"(a0)                                                                               \
      :                                                                                        \
      : "ra", "t0", "t1", "t2", "t3", "t4", "t5", "t6", "s0", "s1", "s2", "s3", "s4", "s5", "s6", \
        "s7", "s8", "s9", "s10", "s11", "a1", "a2", "a3", "a4", "a5", "a6", "a7", "memory");
static __attribute__((noinline)) void pool8_row_s(p8_t* t) {
  POOL8_BODY(0x5C)
}
static __attribute__((noinline)) void pool8_row_u(p8_t* t) {
  POOL8_BODY(0x54)
}
#endif

#ifdef __riscv
/* 3x3 stride 1 (depthwise, or one input channel), a row of one channel in blocks of 4
 * pixels (from ox = 0 mod 4: pixel j has offset j), requantised in the statement: per
 * window row 2 input words (post-increment) and 6 weight words (offsets 0, 1: one word; 2,
 * 3: two) for 6 dot products, then per pixel mulh, add, shift, p.max, p.min, p.sb: 70
 * instructions (86 cycles with the mulh) per 36 MAC in a hardware loop over the blocks,
 * nested in one over the output rows (rq fast). */
typedef struct {
  const uint8_t* x[3]; /* window rows 0..2 of the first block */
  const uint8_t* w;    /* [o][3][2] words */
  uint8_t* dst;
  uint32_t nblk; /* blocks per row */
  int32_t bias, m, rnd, sh, lo, hi;
  uint32_t rows;        /* output rows (a hardware loop around the blocks') */
  int32_t xstep, dstep; /* bytes from a row's end to the next row's start: x rows, dst */
} dw3_t;
#define DDOT(d, a, b, f) ".insn r 0x57, 1, " #f ", " d ", " a ", " b "\n"
#define DROW(p, o, f)                                                                  \
  ".insn i 0x0b, 2, a6, " p ", 4\n lw a7, 0(" p ")\n lw t6, " #o "(a4)\n lw ra, " #o   \
  " + 24(a4)\n" DDOT("s0", "a6", "t6", f) "lw t6, " #o " + 48(a4)\n" DDOT(             \
      "s1", "a6", "ra",                                                                \
      f) "lw ra, " #o                                                                  \
         " + 52(a4)\n" DDOT("s2", "a6", "t6", f) "lw t6, " #o " + 72(a4)\n" DDOT(      \
             "s2", "a7", "ra", f) "lw ra, " #o " + 76(a4)\n" DDOT("s3", "a6", "t6", f) \
             DDOT("s3", "a7", "ra", f)
#define DRQ(r)                                                                 \
  "mulh " r ", " r ", t1\n add " r ", " r ", t2\n sra " r ", " r               \
  ", t3\n"                                                                     \
  ".insn r 0x33, 6, 0x02, " r ", " r ", t4\n .insn r 0x33, 4, 0x02, " r ", " r \
  ", t5\n"                                                                     \
  ".insn s 0x2b, 0, " r ", 1(a5)\n"
#define DW3_BODY(f) \
  __asm__ volatile(                                                                               \
      "lw a1, 0(%0)\n lw a2, 4(%0)\n lw a3, 8(%0)\n lw a4, 12(%0)\n lw a5, 16(%0)\n"              \
      "lw t6, 20(%0)\n lw t0, 24(%0)\n lw t1, 28(%0)\n lw t2, 32(%0)\n lw t3, 36(%0)\n"           \
      "lw t4, 40(%0)\n lw t5, 44(%0)\n lw s4, 48(%0)\n lw s5, 20(%0)\n lw s6, 52(%0)\n"         \
      "lw s7, 56(%0)\n"                                                                           \
      ".balign 4\n.option push\n.option norvc\n"                                                  \
      ".insn i 0x7b, 4, x1, s4, 150\n" /* lp.setup L1, rows: 75 instructions */                   \
      ".insn i 0x7b, 4, x0, s5, 140\n" /* lp.setup L0, nblk: 70 instructions */                   \
      "mv s0, t0\n mv s1, t0\n mv s2, t0\n mv s3, t0\n" DROW("a1", 0, f) DROW("a2", 8, f)         \
          DROW("a3", 16, f) DRQ("s0") DRQ("s1") DRQ("s2") DRQ("s3")                               \
      "add a1, a1, s6\n add a2, a2, s6\n add a3, a3, s6\n add a5, a5, s7\n"                       \
      ".option pop\n"                                                                             \
      :                                                                                           \
      : "r"(t)                                                                                    \
      : "ra", "t0", "t1", "t2", "t3", "t4", "t5", "t6", "s0", "s1", "s2", "s3", "s4", "s5", "s6", \
        "s7", "a1", "a2", "a3", "a4", "a5", "a6", "a7", "memory");
static __attribute__((noinline)) void dw3_row_s(const dw3_t* t) {
  DW3_BODY(0x5C)
}
static __attribute__((noinline)) void dw3_row_u(const dw3_t* t) {
  DW3_BODY(0x54)
}
#endif

/* Stride 1, 2 <= kw <= 5, 4 pixels from ox = 0 mod 4: pixel j has offset j; 2 input words. */
static inline __attribute__((always_inline)) void block4_s1(int u, int32_t s[4], const uint8_t* x,
                                                            const uint8_t* w, uint32_t kh,
                                                            uint32_t wpe, uint32_t nw) {
  const uint32_t wrow = 4u * nw, wo = kh * wrow; /* bytes between offsets' sets */
  int32_t s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3];
  for (uint32_t ky = 0; ky < kh; ++ky, x += wpe, w += wrow) {
    const uint32_t x0 = bk_ld4(x), x1 = bk_ld4(x + 4);
    s0 = bk8_dot4(u, bk8_dot4(u, s0, x0, bk_ld4(w)), x1, bk_ld4(w + 4));
    s1 = bk8_dot4(u, bk8_dot4(u, s1, x0, bk_ld4(w + wo)), x1, bk_ld4(w + wo + 4));
    s2 = bk8_dot4(u, bk8_dot4(u, s2, x0, bk_ld4(w + 2 * wo)), x1, bk_ld4(w + 2 * wo + 4));
    s3 = bk8_dot4(u, bk8_dot4(u, s3, x0, bk_ld4(w + 3 * wo)), x1, bk_ld4(w + 3 * wo + 4));
  }
  s[0] = s0, s[1] = s1, s[2] = s2, s[3] = s3;
}

/* One pixel, any stride and kw: nwo(o) words per window row. */
static inline __attribute__((always_inline)) int32_t pixel1(int u, int32_t s, const uint8_t* x,
                                                            const uint8_t* w, uint32_t kh,
                                                            uint32_t wpe, uint32_t nw,
                                                            uint32_t nwo) {
  for (uint32_t ky = 0; ky < kh; ++ky, x += wpe, w += 4u * nw)
    for (uint32_t i = 0; i < nwo; ++i) s = bk8_dot4(u, s, bk_ld4(x + 4 * i), bk_ld4(w + 4 * i));
  return s;
}

/* The sums of output channel co, conv row oy, pixels [x0, x0 + nx) (x0 a multiple of 4),
 * into s (which holds the starting sums). */
static inline __attribute__((always_inline)) void row_sums_u(int u, const rctx_t* c, uint32_t co,
                                                             uint32_t oy, uint32_t x0, uint32_t nx,
                                                             int32_t* s) {
  const bk8_conv_args_t* a = c->a;
  const rgeom_t* g = c->g;
  const uint32_t kh = a->kh, kw = a->kw, sw = a->stride_w, nw = g->nw, wpe = g->wpe;
  const uint32_t ci = in_channel(a, co);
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

/* Pooled row r of channel co (pool 2x2/2, stride 2, 2 <= kw <= 6): blocks of 4 pooled
 * outputs in registers, the rest through pixel1. */
static inline __attribute__((always_inline)) void pool_row_s2_u(int u, const rctx_t* c, uint32_t co,
                                                                uint32_t r, int32_t b,
                                                                const bk8_rq_t* rq, uint8_t* o,
                                                                uint32_t pw) {
  const bk8_conv_args_t* a = c->a;
  const rgeom_t* g = c->g;
  const uint32_t kh = a->kh, kw = a->kw, nw = g->nw, wpe = g->wpe, wrow = 4u * nw;
  const uint32_t ci = in_channel(a, co), sh = a->stride_h;
  const uint8_t* x0 = c->x + ((size_t)ci * g->hp + 2u * r * sh) * wpe;
  const uint8_t* x1 = x0 + sh * wpe;
  const uint8_t* w = (const uint8_t*)c->w + (size_t)co * g->wco;
  const uint32_t wo = kh * nw * 4u;
  uint32_t q = 0;
#ifdef __riscv
  /* Whole blocks, the last one past pw (the rows have 16 bytes of slack, bk8__row_scratch):
   * its extra pooled outputs are dropped. */
  if (nw == 2) {
    uint8_t ob[4];
    int32_t m[4 * 2]; /* worker stacks are 1 KB */
    for (; q < pw;) {
      /* The full blocks write their bytes straight to o; a last partial one goes via ob. */
      const uint32_t full = (pw - q) / 4u,
                     nb = full ? (rq->fast ? full : (full < 2u ? full : 2u)) : 1u;
      const uint32_t no = full ? 4u * nb : pw - q;
      p8_t t = {x0 + 4u * q, x1 + 4u * q, w,   w + 2u * wo, kh,      wpe,
                nb,          NULL,        *rq, b,           a->q.lo, a->q.hi};
      t.dst = rq->fast ? (full ? (void*)(o + q) : (void*)ob) : (void*)m;
      if (u)
        pool8_row_u(&t);
      else
        pool8_row_s(&t);
      if (!rq->fast)
        for (uint32_t j = 0; j < no; ++j)
          o[q + j] = (uint8_t)bk8_rq(rq, bk_wadd(m[j], b), a->q.lo, a->q.hi);
      else if (!full)
        for (uint32_t j = 0; j < no; ++j) o[q + j] = ob[j];
      q += no;
    }
  }
#endif
  for (; q + 4 <= pw; q += 4) {
    int32_t m[4];
    pool8_s2(u, m, x0 + 4u * q, x1 + 4u * q, w, w + 2u * wo, kh, wpe, wrow);
    for (int j = 0; j < 4; ++j)
      o[q + (uint32_t)j] = (uint8_t)bk8_rq(rq, bk_wadd(m[j], b), a->q.lo, a->q.hi);
  }
  for (; q < pw; ++q) {
    int32_t m = INT32_MIN;
    for (uint32_t j = 0; j < 4; ++j) {
      const uint32_t c0 = (2u * q + (j & 1u)) * 2u, off = c0 & 3u;
      const uint8_t* xr = (j < 2 ? x0 : x1) + (c0 & ~3u);
      m = bk_max(m, pixel1(u, 0, xr, w + off * wo, kh, wpe, nw, (off + kw + 3u) / 4u));
    }
    o[q] = (uint8_t)bk8_rq(rq, bk_wadd(m, b), a->q.lo, a->q.hi);
  }
}

static __attribute__((noinline)) void pool_row_s2(const rctx_t* c, uint32_t co, uint32_t r,
                                                  int32_t b, const bk8_rq_t* rq, uint8_t* o,
                                                  uint32_t pw) {
  if (c->u)
    pool_row_s2_u(1, c, co, r, b, rq, o, pw);
  else
    pool_row_s2_u(0, c, co, r, b, rq, o, pw);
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
  uint32_t* vbuf = (uint32_t*)(void*)(x + g.x_bytes + (a->w_packed ? 0u : g.w_bytes) +
                                      bk8__conv_team(a) * pool_buf_words(a) * 4u);
  if (g.v4) {
    if (id < nc) bk8__c1v_relayout(x, g.wpe, vbuf, g.vw, a->out_h, id, nc);
    rt_team_barrier();
  }
  if (id >= nc) return;
  const rctx_t c = {a, &g, x, a->w_packed ? a->w : wbuf, a->in_unsigned};
  const uint32_t pk = a->pool_k, ps = a->pool_stride, ow = a->out_w;
  const uint32_t rows = pk ? bk8__pooled(a->out_h, pk, ps) : a->out_h;
  const uint32_t pw = pk ? bk8__pooled(ow, pk, ps) : ow;
  int32_t* buf =
      (int32_t*)(x + g.x_bytes + (a->w_packed ? 0u : g.w_bytes)) + (size_t)id * pool_buf_words(a);
  uint8_t* out = (uint8_t*)a->out;
  uint32_t lo, hi;
  if (a->scheme == BK_SCHEME_FEATURE) {
    bk_split(a->cout, id, nc, &lo, &hi);
    lo *= rows, hi *= rows;
  } else {
    bk_split((uint32_t)a->cout * rows, id, nc, &lo, &hi);
  }
  uint32_t co = lo / rows, r = lo - co * rows; /* item it = (co, r), stepped along */
  for (uint32_t it = lo; it < hi; ++it, r = r + 1u == rows ? 0u : r + 1u, co += r == 0u) {
    const int32_t b = a->first ? (a->bias ? a->bias[co] : 0) : 0;
    const bk8_rq_t rq = a->last ? bk8_rq_prep(a->q.m[co], a->q.n[co]) : bk8_rq_prep(0, 0);
    if (!pk) {
      /* The sums: in acc when the call does not finish them, else in tmp, a chunk at a time. */
      size_t off = ((size_t)co * a->out_h + r) * ow;
      int32_t* s = a->last && a->first ? NULL : a->acc + off;
      int32_t tmp[16]; /* worker stacks are 1 KB */
      uint32_t x0 = 0;
#ifdef __riscv
      if (a->first && a->last && rq.fast && a->kh == 3 && a->kw == 3 && a->stride_h == 1 &&
          a->stride_w == 1) {
        /* This core's further rows of the channel: all but the last in one statement, each
         * row's last block whole (the rows have 16 bytes of slack), its up to 3 extra bytes
         * landing on the next row's first ones, which that row then writes (so ow >= 2). */
        const uint32_t run = hi - it < rows - r ? hi - it : rows - r;
        if (run > 1 && ow >= 2) {
          const uint8_t* xb = c.x + ((size_t)in_channel(a, co) * g.hp + r) * g.wpe;
          const uint32_t nb = (ow + 3u) / 4u;
          const dw3_t tb = {{xb, xb + g.wpe, xb + 2u * g.wpe},
                            (const uint8_t*)c.w + (size_t)co * g.wco,
                            out + off,
                            nb,
                            b,
                            rq.m,
                            rq.rnd,
                            rq.sh,
                            a->q.lo,
                            a->q.hi,
                            run - 1u,
                            (int32_t)(g.wpe - 4u * nb),
                            (int32_t)ow - (int32_t)(4u * nb)};
          if (c.u)
            dw3_row_u(&tb);
          else
            dw3_row_s(&tb);
          it += run - 1u, r += run - 1u, off += (size_t)(run - 1u) * ow;
        }
        /* The last row: whole blocks; a last partial one goes via ob. */
        const uint8_t* xr = c.x + ((size_t)in_channel(a, co) * g.hp + r) * g.wpe;
        const uint8_t* wc = (const uint8_t*)c.w + (size_t)co * g.wco;
        dw3_t t = {{xr, xr + g.wpe, xr + 2u * g.wpe},
                   wc,
                   out + off,
                   ow / 4u,
                   b,
                   rq.m,
                   rq.rnd,
                   rq.sh,
                   a->q.lo,
                   a->q.hi,
                   1,
                   0,
                   0};
        if (t.nblk) {
          if (c.u)
            dw3_row_u(&t);
          else
            dw3_row_s(&t);
        }
        x0 = ow & ~3u;
        if (x0 < ow) {
          uint8_t ob[4];
          dw3_t tl = {{xr + x0, xr + g.wpe + x0, xr + 2u * g.wpe + x0},
                      wc,
                      ob,
                      1,
                      b,
                      rq.m,
                      rq.rnd,
                      rq.sh,
                      a->q.lo,
                      a->q.hi,
                      1,
                      0,
                      0};
          if (c.u)
            dw3_row_u(&tl);
          else
            dw3_row_s(&tl);
          for (; x0 < ow; ++x0) out[off + x0] = ob[x0 & 3u];
        }
      }
#endif
      for (; x0 < ow; x0 += 16) {
        const uint32_t n = ow - x0 < 16 ? ow - x0 : 16;
        int32_t* t = s ? s + x0 : tmp;
        if (a->first)
          for (uint32_t i = 0; i < n; ++i) t[i] = b;
        row_sums(&c, co, r, x0, n, t);
        if (a->last)
          for (uint32_t i = 0; i < n; ++i)
            out[off + x0 + i] = (uint8_t)bk8_rq(&rq, t[i], a->q.lo, a->q.hi);
      }
      continue;
    }
    if (g.v4 && rq.fast) {
      /* The next item's outputs follow this one's and are this core's, computed next. */
      bk8__c1v_pool_row(vbuf, g.vw, c.x, g.wpe, (const uint8_t*)c.w + (size_t)co * g.wco, r, b, &rq,
                        a->q.lo, a->q.hi, c.u, out + ((size_t)co * rows + r) * pw, pw,
                        it + 1u < hi && pw >= 2u);
      continue;
    }
    if (pk == 2 && ps == 2 && a->stride_w == 2 && a->kw >= 2 && a->kw <= 6) {
      pool_row_s2(&c, co, r, b, &rq, out + ((size_t)co * rows + r) * pw, pw);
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
