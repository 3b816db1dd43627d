/*
 * int32-mode convolution (and per_input_channel with one input channel, where both modes
 * are the same arithmetic), SIMD dot products over contiguous pairs.
 *
 * The tile is first re-laid out (by the whole team, then a barrier) into scratch so that
 * one window row of an output pixel is n contiguous words, matched by n contiguous weight
 * words: a run of n pv.sdotsp.h whatever k and the stride. Three layouts:
 *  - HWC: X[hp][wp][c2], padded rows and columns (zeros), input channels innermost, rounded
 *    up to an even count c2 with a zero channel; weights W[cout][k][k][c2]; n = k*c2/2.
 *  - SUB (k == 1): only the input pixels the outputs read, X[out_h][out_w][c2] (a 1x1
 *    stride-2 conv reads a quarter of its tile: no time is spent re-laying out the rest).
 *  - KXP (one input channel, even stride): X[hp][wpe], padded rows of even length; a window
 *    row is ceil(k/2) words from an even column, weights paired along kx (w0,w1)(w2,w3)..
 *    (w_{k-1},0). With one channel the HWC form would waste half of every dot product.
 *    (5x5/2 with a fused 2x2/2 pool, DroNet's first layer, goes to conv_c1.c instead.)
 * The inner step computes 4 output channels x 4 output pixels of one output row: 8 word
 * loads and 16 pv.sdotsp.h, 32 MAC in 24 cycles with no load-use stall, in a hardware loop
 * nested in a hardware loop over the k window rows. Pixels left at a row end take the
 * 4 x 2 step (14 cycles for 16 MAC, the two pixels may lie on two rows) or 4 x 1; with SUB
 * the tile is one row (its pixels are evenly spaced), so 4 x 4 steps run across row ends.
 * The 4 x 4 step reads its sums from the bias block or the accumulators and writes the
 * accumulators or the quantized outputs itself.
 *
 * Team work: the tile re-layout in (row, channel pair) units, the weights by output channel
 * (every call: the generated code does not pack them ahead); the compute in equal shares of the
 * (block of 4 output channels, pixel) plane, block-major (spatial scheme, and feature when
 * the blocks do not divide evenly over the cores; otherwise feature gives each core whole
 * blocks), so that a small tile still gives every core long runs of 4 x 4 steps.
 */
#include <stddef.h>

#include "bk/xpulp.h"
#include "conv_internal.h"

typedef enum { LAY_HWC = 0, LAY_SUB = 1, LAY_KXP = 2 } layout_t;

typedef struct {
  layout_t lay;
  uint32_t hp, wp;       /* rows of X; pixels per row (HWC, SUB) or elements per row (KXP) */
  uint32_t c2;           /* int16 per pixel: even channel count (HWC, SUB), 1 (KXP) */
  uint32_t n;            /* words per window row */
  uint32_t rstep, cstep; /* elements of X between output rows / output columns */
  uint32_t xadv;         /* elements of X between window rows */
  uint32_t wco;          /* weight elements per output channel */
  uint32_t x_elems, w_elems;
} geom_t;

static layout_t layout(const bk_conv_args_t* a) {
  if (a->k == 1) return LAY_SUB;
  if (a->cin == 1 && (a->stride & 1u) == 0) return LAY_KXP;
  return LAY_HWC;
}

static void geom(const bk_conv_args_t* a, geom_t* g) {
  const uint32_t k = a->k, s = a->stride;
  g->lay = layout(a);
  g->hp = (uint32_t)a->pad_top + a->in_h + a->pad_bottom;
  g->wp = (uint32_t)a->pad_left + a->in_w + a->pad_right;
  g->c2 = (a->cin + 1u) & ~1u;
  switch (g->lay) {
    case LAY_SUB:
      g->hp = a->out_h;
      g->wp = a->out_w;
      g->n = g->c2 / 2u;
      g->rstep = g->wp * g->c2;
      g->cstep = g->c2;
      g->xadv = g->wp * g->c2;
      g->wco = g->c2;
      break;
    case LAY_KXP: {
      const uint32_t ne = (k + 1u) / 2u, need = (a->out_w - 1u) * s + 2u * ne;
      g->c2 = 1;
      g->wp = ((g->wp > need ? g->wp : need) + 1u) & ~1u;
      g->n = ne;
      g->rstep = s * g->wp;
      g->cstep = s;
      g->xadv = g->wp;
      g->wco = k * ne * 2u;
      break;
    }
    default:
      g->n = k * g->c2 / 2u;
      g->rstep = s * g->wp * g->c2;
      g->cstep = s * g->c2;
      g->xadv = g->wp * g->c2;
      g->wco = k * k * g->c2;
      break;
  }
  g->x_elems = g->hp * g->wp * g->c2;
  g->w_elems = (uint32_t)a->cout * g->wco;
}

/* Fused pooling works on chunks of POOL_QC pooled columns of POOL_CO channels: the conv
 * rows of a chunk go to a small per-core buffer (a whole row of 4 channels on 8 cores would
 * take 12.8 KB of L1 for DroNet's conv1). */
#define POOL_CO 4u
#define POOL_QC 16u

/* Conv columns of one chunk (at most). */
static uint32_t pool_chunk_w(const bk_conv_args_t* a) {
  const uint32_t w = (POOL_QC - 1u) * a->pool_stride + a->pool_k;
  return w < a->out_w ? w : a->out_w;
}

int bk__hwc_applies(const bk_conv_args_t* a) {
  if (a->mode == BK_MODE_INT32) return 1;
  /* One input channel, whole sum in one call: per_input_channel is int32 arithmetic. */
  return a->cin == 1 && a->first && a->last && layout(a) != LAY_HWC;
}

uint32_t bk__hwc_scratch(const bk_conv_args_t* a) {
  geom_t g;
  geom(a, &g);
  uint32_t bytes = (g.x_elems + (a->w_packed ? 0u : g.w_elems)) * 2u;
  if (a->pool_k) bytes += bk__conv_team(a) * POOL_CO * a->pool_k * pool_chunk_w(a) * 2u;
  return bytes;
}

/* ---- inner kernels: acc += window . weights, over k rows of n words --------------------
 * x0/x1: first window row of two pixels; xadv: int16 elements between window rows.
 * 4-channel kernels read w interleaved (word i of the 4 channels side by side); 1-channel
 * kernels read one channel's k*n words. */

/* 4 channels x 4 pixels: pixel j's window starts at x + j*cstep; c[4*ch + j]. */
typedef struct {
  const int16_t* x;
  const int16_t* w;
  int32_t s, back; /* bytes: pixel spacing; 4 - 3*spacing */
  uint32_t n, k;
  int32_t adv; /* bytes added after a window row */
  int32_t c[16];
  /* The sums start from ci and end in co, 4 words per channel, channel rows cis / cos bytes
   * apart: the bias block or the accumulators, the accumulators or c. Copying them
   * through c cost 32 to 64 memory accesses per 4x4 block. */
  const int32_t* ci;
  int32_t cis;
  int32_t* co;
  int32_t cos;
  /* dst != NULL (last call): the sums are rounded, shifted by sh, clipped to int16, floored
   * and stored there instead (channel rows dsb bytes apart). */
  int32_t rnd, sh, floor_v;
  int16_t* dst;
  int32_t dsb;
} k4x4_t;

#ifdef __riscv
#define SDOT(d, a, b) ".insn r 0x57, 0, 0x5C, " d ", " a ", " b "\n"
#define LW4(d, p) ".insn i 0x0b, 2, " d ", " p ", 4\n"              /* p.lw d, 4(p!) */
#define LWR(d, p, r) ".insn r 0x0b, 7, 0x10, " d ", " p ", " r "\n" /* p.lw d, r(p!) */
#define CLIP16(d) ".insn i 0x33, 1, " d ", " d ", 0x150\n"          /* p.clip d, d, 16 */
#define MAXF(d) ".insn r 0x33, 6, 0x02, " d ", " d ", t2\n"         /* p.max d, d, t2 */
/* The end of one output channel's 4 sums (a, b, c, d): round (t0), shift (t1), clip, floor,
 * stores at t3, which then moves to the next channel (t4). */
#define FIN4(a, b, c, d)                                                               \
  "add " a ", " a ", t0\n add " b ", " b ", t0\n add " c ", " c ", t0\n add " d ", " d \
  ", t0\n"                                                                             \
  "sra " a ", " a ", t1\n sra " b ", " b ", t1\n sra " c ", " c ", t1\n sra " d ", " d \
  ", t1\n" CLIP16(a) CLIP16(b) CLIP16(c) CLIP16(d) MAXF(a) MAXF(b) MAXF(c)             \
      MAXF(d) "sh " a ", 0(t3)\n sh " b ", 2(t3)\n sh " c ", 4(t3)\n sh " d            \
              ", 6(t3)\n add t3, t3, t4\n"
/* 28 registers are live in the loop (16 sums, 6 temporaries, 6 pointers and counts), more
 * than GCC can allocate around an asm statement: the statement takes one pointer to its
 * arguments, saves it on the stack and names every register itself. */
static void k4x4(k4x4_t* t) {
  register k4x4_t* a0 __asm__("a0") = t;
  __asm__ volatile(
      "addi sp, sp, -16\n"
      "sw a0, 12(sp)\n"
      "lw t0, 92(a0)\n lw t1, 96(a0)\n"
      "lw s0, 0(t0)\n lw s1, 4(t0)\n lw s2, 8(t0)\n lw s3, 12(t0)\n add t0, t0, t1\n"
      "lw s4, 0(t0)\n lw s5, 4(t0)\n lw s6, 8(t0)\n lw s7, 12(t0)\n add t0, t0, t1\n"
      "lw s8, 0(t0)\n lw s9, 4(t0)\n lw s10, 8(t0)\n lw s11, 12(t0)\n add t0, t0, t1\n"
      "lw a4, 0(t0)\n lw a5, 4(t0)\n lw a6, 8(t0)\n lw a7, 12(t0)\n"
      "lw a1, 4(a0)\n lw a2, 8(a0)\n lw a3, 12(a0)\n lw t6, 16(a0)\n"
      "lw t0, 20(a0)\n lw ra, 24(a0)\n lw a0, 0(a0)\n"
      ".balign 4\n.option push\n.option norvc\n"
      ".insn i 0x7b, 4, x1, t0, 52\n" /* lp.setup L1, k: 26 instructions */
      ".insn i 0x7b, 4, x0, t6, 48\n" /* lp.setup L0, n: 24 instructions */
      LWR("t0", "a0", "a2") LW4("t2", "a1") LW4("t3", "a1") LWR("t1", "a0", "a2")
      SDOT("s0", "t0", "t2") SDOT("s4", "t0", "t3") LW4("t4", "a1") SDOT("s1", "t1", "t2")
      LW4("t5", "a1") SDOT("s5", "t1", "t3") SDOT("s8", "t0", "t4") SDOT("s9", "t1", "t4")
      SDOT("a4", "t0", "t5") LWR("t0", "a0", "a2") SDOT("a5", "t1", "t5") LWR("t1", "a0", "a3")
      SDOT("s2", "t0", "t2") SDOT("s6", "t0", "t3") SDOT("s3", "t1", "t2") SDOT("s7", "t1", "t3")
      SDOT("s10", "t0", "t4") SDOT("s11", "t1", "t4") SDOT("a6", "t0", "t5")
      SDOT("a7", "t1", "t5")
      "add a0, a0, ra\n"
      ".option pop\n"
      "lw a0, 12(sp)\n"
      "addi sp, sp, 16\n"
      "lw t3, 120(a0)\n"
      "beqz t3, 1f\n"
      "lw t0, 108(a0)\n lw t1, 112(a0)\n lw t2, 116(a0)\n lw t4, 124(a0)\n"
      FIN4("s0", "s1", "s2", "s3")
      FIN4("s4", "s5", "s6", "s7")
      FIN4("s8", "s9", "s10", "s11")
      FIN4("a4", "a5", "a6", "a7")
      "j 2f\n"
      "1:\n"
      "lw t0, 100(a0)\n lw t1, 104(a0)\n"
      "sw s0, 0(t0)\n sw s1, 4(t0)\n sw s2, 8(t0)\n sw s3, 12(t0)\n add t0, t0, t1\n"
      "sw s4, 0(t0)\n sw s5, 4(t0)\n sw s6, 8(t0)\n sw s7, 12(t0)\n add t0, t0, t1\n"
      "sw s8, 0(t0)\n sw s9, 4(t0)\n sw s10, 8(t0)\n sw s11, 12(t0)\n add t0, t0, t1\n"
      "sw a4, 0(t0)\n sw a5, 4(t0)\n sw a6, 8(t0)\n sw a7, 12(t0)\n"
      "2:\n"
      : "+r"(a0)
      :
      : "ra", "t0", "t1", "t2", "t3", "t4", "t5", "t6", "s0", "s1", "s2", "s3", "s4", "s5", "s6",
        "s7", "s8", "s9", "s10", "s11", "a1", "a2", "a3", "a4", "a5", "a6", "a7", "memory");
}

/* Temporaries are fixed registers (clobbers): GCC allows only 30 asm operands. The loop
 * bodies are written without compressed instructions so that the hardware-loop end offsets
 * (in half-words from the lp.setup) are the constants below. */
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
      ".insn i 0x7b, 4, x1, %[k], 16\n"          /* 8 instructions */
      ".insn i 0x7b, 4, x0, %[n], 10\n"          /* 5 instructions */
      ".insn r 0x0b, 7, 0x10, t2, %[q], %[wb]\n" /* p.lw t2, wb(q!) */
      LW4("t0", "%[p0]") LW4("t1", "%[p1]") SDOT("%[c0]", "t0", "t2") SDOT("%[c1]", "t1", "t2")
      "add %[p0], %[p0], %[adv]\n"
      "add %[p1], %[p1], %[adv]\n"
      ".option pop\n"
      : [c0] "+r"(c0), [c1] "+r"(c1), [p0] "+r"(x0), [p1] "+r"(x1), [q] "+r"(w)
      : [k] "r"(k), [n] "r"(n), [adv] "r"(adv), [wb] "r"(wb)
      : "t0", "t1", "t2", "memory");
  c[0] = c0, c[1] = c1;
}
#else
static void k4x4(k4x4_t* t) {
  const int16_t* x = t->x;
  const int16_t* w = t->w;
  const int32_t sp = t->s / 2; /* elements */
  for (uint32_t j = 0; j < 16; ++j) t->c[j] = t->ci[(j / 4) * (uint32_t)(t->cis / 4) + j % 4];
  for (uint32_t ky = 0; ky < t->k; ++ky, x += (t->adv + 4 * (int32_t)t->n) / 2)
    for (uint32_t i = 0; i < t->n; ++i, w += 8)
      for (uint32_t j = 0; j < 4; ++j) {
        bk_v2_t xj = bk_ld2(x + j * sp + 2 * i);
        for (uint32_t ch = 0; ch < 4; ++ch)
          t->c[4 * ch + j] = bk_sdotsp2(t->c[4 * ch + j], xj, bk_ld2(w + 2 * ch));
      }
  for (uint32_t j = 0; j < 16; ++j) {
    if (t->dst)
      t->dst[(j / 4) * (uint32_t)(t->dsb / 2) + j % 4] =
          (int16_t)bk_max(BK_CLIP(bk_wadd(t->c[j], t->rnd) >> t->sh, 16), t->floor_v);
    else
      t->co[(j / 4) * (uint32_t)(t->cos / 4) + j % 4] = t->c[j];
  }
}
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
/* n pixels of channels (s0, s1), sstep elements apart, into words d[0], d[step], ...:
 * (s1[i] << 16) | s0[i]; s1 == NULL gives a zero high half (odd channel count). */
static void pack_pixels(int16_t* d, const int16_t* s0, const int16_t* s1, uint32_t n, uint32_t step,
                        uint32_t sstep) {
#ifdef __riscv
  uint32_t sb = step * 2u, ss = sstep * 2u, pairs = n / 2u;
  if (pairs && s1) {
    __asm__ volatile(
        ".balign 4\n.option push\n.option norvc\n"
        ".insn i 0x7b, 4, x0, %[n], 16\n"          /* 8 instructions */
        ".insn r 0x0b, 7, 0x08, t0, %[a], %[ss]\n" /* p.lh t0, ss(a!) */
        ".insn r 0x0b, 7, 0x08, t1, %[b], %[ss]\n"
        ".insn r 0x0b, 7, 0x08, t2, %[a], %[ss]\n"
        ".insn r 0x0b, 7, 0x08, t3, %[b], %[ss]\n"
        ".insn r 0x57, 0, 0x68, t4, t1, t0\n" /* pv.pack.h */
        ".insn r 0x57, 0, 0x68, t5, t3, t2\n"
        ".insn r 0x2b, 6, 0, %[sb], %[d], t4\n" /* p.sw t4, sb(d!) */
        ".insn r 0x2b, 6, 0, %[sb], %[d], t5\n"
        ".option pop\n"
        : [a] "+r"(s0), [b] "+r"(s1), [d] "+r"(d)
        : [n] "r"(pairs), [sb] "r"(sb), [ss] "r"(ss)
        : "t0", "t1", "t2", "t3", "t4", "t5", "memory");
  } else if (pairs) {
    __asm__ volatile(
        ".balign 4\n.option push\n.option norvc\n"
        ".insn i 0x7b, 4, x0, %[n], 12\n" /* 6 instructions */
        ".insn r 0x0b, 7, 0x08, t0, %[a], %[ss]\n"
        ".insn r 0x0b, 7, 0x08, t2, %[a], %[ss]\n"
        ".insn r 0x57, 0, 0x68, t4, x0, t0\n"
        ".insn r 0x57, 0, 0x68, t5, x0, t2\n"
        ".insn r 0x2b, 6, 0, %[sb], %[d], t4\n"
        ".insn r 0x2b, 6, 0, %[sb], %[d], t5\n"
        ".option pop\n"
        : [a] "+r"(s0), [d] "+r"(d)
        : [n] "r"(pairs), [sb] "r"(sb), [ss] "r"(ss)
        : "t0", "t2", "t4", "t5", "memory");
  }
  n -= 2u * pairs;
#endif
  for (uint32_t i = 0; i < n; ++i, d += step)
    bk_st2(d, bk_pack2(s1 ? (uint16_t)s1[i * sstep] : 0u, (uint16_t)s0[i * sstep]));
}

static void zero_words(int16_t* d, uint32_t elems) {
  for (uint32_t i = 0; i < elems; i += 2) bk_st2(d + i, 0);
}

/* Zeros channel pairs [q0, q1) of n pixels (c2 elements apart). */
static void zero_pairs(int16_t* d, uint32_t n, uint32_t c2, uint32_t q0, uint32_t q1) {
  if (q0 == 0 && 2u * q1 == c2) {
    zero_words(d, n * c2);
    return;
  }
  for (uint32_t i = 0; i < n; ++i, d += c2)
    for (uint32_t q = q0; q < q1; ++q) bk_st2(d + 2u * q, 0);
}

static void relayout_x(const bk_conv_args_t* a, const geom_t* g, int16_t* x, int id, int nc) {
  uint32_t lo, hi;
  const uint32_t c2 = g->c2;
  if (g->lay != LAY_KXP) {
    /* Units of (row, channel pair), row-major: a tile has few rows (5 for 2 output rows of
     * a 3x3/2 conv), rows alone left cores idle or took two rows against one. */
    const uint32_t np = c2 / 2u, plane = (uint32_t)a->in_h * a->in_w, pl = a->pad_left;
    const uint32_t w = g->lay == LAY_SUB ? g->wp : a->in_w,
                   sstep = g->lay == LAY_SUB ? a->stride : 1u;
    bk_split(g->hp * np, id, nc, &lo, &hi);
    if (lo >= hi) return;
    uint32_t y = lo / np, q0 = lo - y * np;
    for (uint32_t u = lo; u < hi; ++y, q0 = 0) {
      const uint32_t q1 = hi - u < np - q0 ? q0 + hi - u : np; /* pairs [q0, q1) of row y */
      u += q1 - q0;
      int16_t* row = x + (size_t)y * g->wp * c2;
      int iy = (int)(y * sstep);
      if (g->lay == LAY_HWC) {
        iy = (int)y - a->pad_top;
        if (iy < 0 || iy >= a->in_h) {
          zero_pairs(row, g->wp, c2, q0, q1);
          continue;
        }
        zero_pairs(row, pl, c2, q0, q1);
        zero_pairs(row + (pl + w) * c2, g->wp - pl - w, c2, q0, q1);
        row += pl * c2;
      }
      const int16_t* src = a->in + (size_t)iy * a->in_w;
      for (uint32_t q = q0; q < q1; ++q) {
        const uint32_t c = 2u * q;
        pack_pixels(row + c, src + c * plane, c + 1u < a->cin ? src + (c + 1u) * plane : NULL, w,
                    c2, sstep);
      }
    }
    return;
  }
  bk_split(g->hp, id, nc, &lo, &hi);
  for (uint32_t y = lo; y < hi; ++y) {
    int16_t* row = x + (size_t)y * g->wp * c2;
    const int iy = (int)y - a->pad_top;
    if (iy < 0 || iy >= a->in_h) {
      zero_words(row, g->wp * c2);
      continue;
    }
    /* One channel: a padded copy of the row (lead may be odd). */
    const uint32_t lead = a->pad_left * c2, body = (uint32_t)a->in_w * c2;
    const int16_t* src = a->in + (size_t)iy * a->in_w;
    for (uint32_t i = 0; i < lead; ++i) row[i] = 0;
    for (uint32_t i = 0; i < body; ++i) row[lead + i] = src[i];
    for (uint32_t i = lead + body; i < g->wp; ++i) row[i] = 0;
  }
}

/* W: channels in full blocks of 4 are interleaved word by word ([co/4][wco/2][4] words),
 * the remaining ones plain ([co][wco]); both take wco elements per channel. Word order per
 * channel: HWC/SUB [ky][kx][c2/2] channel pairs, KXP [ky][ne] kx pairs. */
static void relayout_w(const bk_conv_args_t* a, const geom_t* g, const int16_t* wsrc, int16_t* w,
                       int id, int nc) {
  uint32_t lo, hi;
  bk_split(a->cout, id, nc, &lo, &hi);
  const uint32_t k = a->k, kk = k * k, full = a->cout & ~3u;
  for (uint32_t co = lo; co < hi; ++co) {
    const int16_t* src = wsrc + (size_t)co * a->cin * kk;
    int16_t* dst;
    uint32_t step; /* elements between consecutive words of this channel */
    if (co < full) {
      dst = w + (size_t)(co & ~3u) * g->wco + 2u * (co & 3u);
      step = 8;
    } else {
      dst = w + (size_t)co * g->wco;
      step = 2;
    }
    if (g->lay == LAY_KXP) {
      for (uint32_t ky = 0; ky < k; ++ky)
        for (uint32_t j = 0; j < 2u * g->n; j += 2, dst += step) {
          uint16_t lo16 = j < k ? (uint16_t)src[ky * k + j] : 0;
          uint16_t hi16 = j + 1 < k ? (uint16_t)src[ky * k + j + 1] : 0;
          bk_st2(dst, bk_pack2(hi16, lo16));
        }
      continue;
    }
    /* Word (t, c/2) = (src[(c+1) kk + t], src[c kk + t]): the longer of the two runs (taps
     * of a channel pair, or the pairs of a tap) in one pack_pixels (it runs every call: the
     * generated code does not pack the weights ahead). */
    const uint32_t np = g->c2 / 2u, full_pairs = a->cin / 2u, row = np * step;
    if (kk >= np) {
      for (uint32_t q = 0; q < np; ++q) {
        const int16_t* s0 = src + (size_t)2u * q * kk;
        pack_pixels(dst + q * step, s0, q < full_pairs ? s0 + kk : NULL, kk, row, 1);
      }
    } else {
      for (uint32_t t = 0; t < kk; ++t) {
        pack_pixels(dst + t * row, src + t, src + kk + t, full_pairs, step, 2u * kk);
        if (full_pairs < np)
          pack_pixels(dst + t * row + full_pairs * step, src + (size_t)2u * full_pairs * kk + t,
                      NULL, 1, step, 0);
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
  uint32_t ow; /* pixels per row of the steps */
} ctx_t;

/* First window element of output pixel (oy, ox). */
static inline const int16_t* pix(const ctx_t* c, uint32_t oy, uint32_t ox) {
  return c->x + (size_t)oy * c->g->rstep + (size_t)ox * c->g->cstep;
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

/* The np (1 or 2, a constant after inlining) pixels of 4 channels of a remainder step,
 * v[np * channel + pixel], to dst (last) or acc. */
static inline void put(const bk_conv_args_t* a, const int32_t* v, uint32_t np, int16_t* dst,
                       int32_t* acc, uint32_t ds, int32_t rnd, int sh, int32_t floor_v) {
  for (uint32_t j = 0; j < 4; ++j)
    for (uint32_t q = 0; q < np; ++q) {
      if (a->last)
        dst[j * ds + q] = (int16_t)bk_max(BK_CLIP(bk_wadd(v[np * j + q], rnd) >> sh, 16), floor_v);
      else
        acc[j * ds + q] = v[np * j + q];
    }
}

/* Output channels co..co+3 (a block of 4 in the weight layout), pixels [p_lo, p_hi). */
static void compute4(const ctx_t* c, uint32_t co, uint32_t p_lo, uint32_t p_hi, uint32_t oy0,
                     int16_t* dst, int32_t* acc, uint32_t ds) {
  const bk_conv_args_t* a = c->a;
  const geom_t* g = c->g;
  const uint32_t ow = c->ow, n = g->n, k = a->k;
  const int16_t* w = c->w + (size_t)co * g->wco;
  const int sh = a->shift;
  const int32_t rnd = sh ? (int32_t)1 << (sh - 1) : 0, floor_v = a->relu ? 0 : -32768;
  int32_t b[4], b16[16]; /* b16: the bias block, 4 words per channel */
  for (uint32_t j = 0; j < 4; ++j) b[j] = bk_wshl(a->bias ? a->bias[co + j] : 0, sh);
  for (uint32_t j = 0; j < 16; ++j) b16[j] = b[j / 4];
  k4x4_t t;
  t.w = w;
  t.s = (int32_t)g->cstep * 2;
  t.back = 4 - 3 * t.s;
  t.n = n;
  t.k = k;
  t.adv = (int32_t)(g->xadv * 2u - n * 4u);
  t.rnd = rnd, t.sh = sh, t.floor_v = floor_v, t.dst = NULL, t.dsb = (int32_t)ds * 2;
  t.co = t.c, t.cos = 16;
  uint32_t oy = oy0, ox = p_lo - oy * ow;
  for (uint32_t p = p_lo; p < p_hi;) {
    const size_t i = p - p_lo;
    if (ox + 4 <= ow && p + 4 <= p_hi) {
      /* The common step, with constant loops (unrolled) and no copies. */
      if (a->first)
        t.ci = b16, t.cis = 16;
      else
        t.ci = acc + i, t.cis = (int32_t)ds * 4;
      if (a->last)
        t.dst = dst + i;
      else
        t.co = acc + i, t.cos = (int32_t)ds * 4;
      t.x = pix(c, oy, ox);
      k4x4(&t);
      ox += 4;
      if (ox == ow) ox = 0, ++oy;
      p += 4;
      continue;
    }
    if (p + 2 <= p_hi) {
      const int16_t* x0 = pix(c, oy, ox);
      if (++ox == ow) ox = 0, ++oy;
      const int16_t* x1 = pix(c, oy, ox);
      int32_t v[8]; /* v[2 * channel + pixel] */
      for (uint32_t j = 0; j < 4; ++j)
        for (uint32_t q = 0; q < 2; ++q) v[2 * j + q] = a->first ? b[j] : acc[i + j * ds + q];
      k4x2(v, x0, x1, w, n, k, g->xadv);
      put(a, v, 2, dst + i, acc + i, ds, rnd, sh, floor_v);
      p += 2;
    } else {
      int32_t v[4];
      for (uint32_t j = 0; j < 4; ++j) v[j] = a->first ? b[j] : acc[i + j * ds];
      k4x1(v, pix(c, oy, ox), w, n, k, g->xadv);
      put(a, v, 1, dst + i, acc + i, ds, rnd, sh, floor_v);
      p += 1;
    }
    if (++ox == ow) ox = 0, ++oy;
  }
}

/* Conv outputs for channels [co_lo, co_hi) and pixels [p_lo, p_hi); value (co, p) goes to
 * dst[(co - co_lo) * ds + p - p_lo] (int16, when last) or acc[...] (int32, when not). */
/* oy0 = p_lo / out_w, from the caller (no division here: it costs up to 35 cycles). */
static void compute(const ctx_t* c, uint32_t co_lo, uint32_t co_hi, uint32_t p_lo, uint32_t p_hi,
                    uint32_t oy0, int16_t* dst, int32_t* acc, uint32_t ds) {
  const bk_conv_args_t* a = c->a;
  const geom_t* g = c->g;
  const uint32_t ow = c->ow, n = g->n, k = a->k;
  const uint32_t full = a->cout & ~3u;
  for (uint32_t co = co_lo; co < co_hi;) {
    const size_t o = (size_t)(co - co_lo) * ds;
    if ((co & 3u) == 0 && co + 4 <= co_hi) {
      compute4(c, co, p_lo, p_hi, oy0, dst + o, acc + o, ds);
      co += 4;
      continue;
    }
    /* A single channel, interleaved in its block of 4 or plain after the last full block. */
    const int16_t* w = co < full ? c->w + (size_t)(co & ~3u) * g->wco + 2u * (co & 3u)
                                 : c->w + (size_t)co * g->wco;
    const uint32_t step = co < full ? 8u : 2u;
    uint32_t oy = oy0, ox = p_lo - oy * ow;
    for (uint32_t p = p_lo; p < p_hi;) {
      const int16_t* x0 = pix(c, oy, ox);
      if (++ox == ow) ox = 0, ++oy;
      const size_t i = o + p - p_lo;
      if (p + 1 < p_hi) {
        const int16_t* x1 = pix(c, oy, ox);
        if (++ox == ow) ox = 0, ++oy;
        int32_t s[2] = {init(a, co, acc + i), init(a, co, acc + i + 1)};
        k1x2(s, x0, x1, w, step, n, k, g->xadv);
        fin(a, s[0], dst + i, acc + i);
        fin(a, s[1], dst + i + 1, acc + i + 1);
        p += 2;
      } else {
        int32_t s = init(a, co, acc + i);
        k1x1(&s, x0, w, step, n, k, g->xadv);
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

/* A point of the nb x hw (block of 4 channels, pixel) plane: block, pixel, its row. */
typedef struct {
  uint32_t b, p, y;
} ppos_t;

/* Start of core id's share of the plane, block-major, exact to the pixel: rounding the
 * shares to whole 4x4 steps (4 columns) unbalanced them by up to 14 % (13-pixel rows), more
 * than the 4x2 / 4x1 steps at the share ends cost. */
static ppos_t spatial_bound(uint32_t nb, uint32_t hw, uint32_t ow, int id, int nc) {
  ppos_t r = {0, 0, 0};
  if (id == 0) return r;
  if (id >= nc) {
    r.b = nb;
    return r;
  }
  const uint32_t f = nb * hw * (uint32_t)id / (uint32_t)nc;
  r.b = f / hw;
  r.p = f - r.b * hw;
  r.y = r.p / ow;
  return r;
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
  const uint32_t hw = (uint32_t)a->out_h * a->out_w;
  /* SUB without pooling: the output pixels are evenly spaced in X, so its rows are one:
   * 4x4 steps run across the row ends (no 4x2 / 4x1 there). */
  ctx_t c = {a, &g, x, w, g.lay == LAY_SUB && !a->pool_k ? hw : a->out_w};
  /* acc is only touched when not (first && last); a dummy keeps the pointers valid. */
  int32_t* acc = a->acc;
  static int32_t dummy_acc[1];
  /* Feature: whole blocks of 4 channels per core when they divide evenly; otherwise (e.g.
   * 9 blocks, or 2 blocks split by channel over 8 cores: 1-channel steps) the plane split
   * below, which keeps the blocks and balances the team. */
  const uint32_t nb = (a->cout + 3u) / 4u, nbq = nb / (uint32_t)nc;
  if (!a->pool_k && a->scheme == BK_SCHEME_FEATURE && nbq * (uint32_t)nc == nb) {
    const uint32_t c_lo = 4u * nbq * (uint32_t)id;
    const uint32_t c_hi = c_lo + 4u * nbq < a->cout ? c_lo + 4u * nbq : a->cout;
    if (c_lo >= c_hi) return;
    const size_t off = (size_t)c_lo * hw;
    compute(&c, c_lo, c_hi, 0, hw, 0, a->out + off, acc ? acc + off : dummy_acc, hw);
    return;
  }
  if (!a->pool_k) {
    /* The team splits the (block of 4 channels, pixel) plane, block-major, in equal
     * shares (spatial, and feature with uneven blocks). Splitting the pixels alone left a small
     * tile (50 pixels) ~6 pixels per core for every block: mostly 4x2 / 4x1 steps and per-block
     * overhead. */
    const ppos_t lo = spatial_bound(nb, hw, c.ow, id, nc);
    const ppos_t hi = spatial_bound(nb, hw, c.ow, id + 1, nc);
    /* At most three calls: the end of lo's block, whole blocks, the start of hi's block. */
    for (uint32_t b = lo.b; b < hi.b || (b == hi.b && hi.p);) {
      const uint32_t p_lo = b == lo.b ? lo.p : 0u, p_hi = b == hi.b ? hi.p : hw;
      uint32_t be = b + 1u; /* end of the blocks of this call */
      if (p_lo == 0 && p_hi == hw) be = hi.b;
      const uint32_t co = 4u * b, ce = 4u * be < a->cout ? 4u * be : a->cout;
      const size_t off = (size_t)co * hw + p_lo;
      if (p_lo < p_hi)
        compute(&c, co, ce, p_lo, p_hi, b == lo.b ? lo.y : 0u, a->out + off,
                acc ? acc + off : dummy_acc, hw);
      b = be;
    }
    return;
  }
  /* Fused pooling (first && last): conv rows of one pooled row into this core's buffer. */
  const uint32_t pk = a->pool_k, ps = a->pool_stride, ow = a->out_w;
  const uint32_t ph = bk__pooled(a->out_h, pk, ps), pw = bk__pooled(ow, pk, ps);
  int16_t* buf =
      x + g.x_elems + (a->w_packed ? 0u : g.w_elems) + (size_t)id * POOL_CO * pk * pool_chunk_w(a);
  /* Work items: (block of POOL_CO channels, pooled row). Feature: each core takes its
   * channels' items; spatial: the team splits all items, so that a tile with fewer pooled
   * rows than cores still keeps every core busy. */
  uint32_t c_lo = 0, c_hi = a->cout;
  if (a->scheme == BK_SCHEME_FEATURE) split_co(a->cout, id, nc, &c_lo, &c_hi);
  if (c_lo >= c_hi) return;
  const uint32_t nblk = (c_hi - c_lo + POOL_CO - 1u) / POOL_CO;
  uint32_t it_lo = 0, it_hi = nblk * ph;
  if (a->scheme == BK_SCHEME_SPATIAL) bk_split(nblk * ph, id, nc, &it_lo, &it_hi);
  for (uint32_t it = it_lo; it < it_hi; ++it) {
    const uint32_t co = c_lo + (it / ph) * POOL_CO, r = it % ph;
    const uint32_t ce = co + POOL_CO < c_hi ? co + POOL_CO : c_hi;
    for (uint32_t q0 = 0; q0 < pw; q0 += POOL_QC) {
      const uint32_t q1 = q0 + POOL_QC < pw ? q0 + POOL_QC : pw;
      const uint32_t x0 = q0 * ps, cw = (q1 - 1u) * ps + pk - x0; /* conv columns */
      for (uint32_t j = 0; j < pk; ++j) {
        const uint32_t y = r * ps + j;
        compute(&c, co, ce, y * ow + x0, y * ow + x0 + cw, y, buf + j * cw, dummy_acc, pk * cw);
      }
      for (uint32_t j = co; j < ce; ++j)
        bk__pool_rows(buf + (size_t)(j - co) * pk * cw, cw, pk, ps, q1 - q0,
                      a->out + ((size_t)j * ph + r) * pw + q0);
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
