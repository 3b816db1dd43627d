/*
 * int8 convolution with several input channels: the tile is re-laid out (by the team, then
 * a barrier) into scratch as HWC bytes, X[hp][wp][c4] (channels innermost, c4 = cin rounded
 * up to 4 with zero channels, padding rows and columns zero), so that one window row of an
 * output pixel is n = kw*c4/4 contiguous words; the weights of a block of 4 output channels
 * are interleaved word by word, W[co/4][kh][kw][c4/4][4 channels] (channels after the last
 * full block plain, [co][kh][kw][c4/4]). 1x1 (SUB): X holds only the pixels the outputs read,
 * X[out_h][out_w][c4], one row (1x1/2 reads a quarter of its tile).
 *
 * Inner step: 4 output channels x 4 output pixels, per word 4 pixel loads, 4 weight loads
 * and 16 pv.sdotsp.b (pv.sdotusp.b for uint8 inputs) = 64 MAC in 24 cycles, in a hardware
 * loop over the n words nested in one over the kh window rows; the step requantises its 16
 * sums itself (mulh, add, shift, p.max / p.min with the clamp, sb) when every channel of
 * the block has n >= 33 (bk8_rq_prep), else leaves them to C. Pixels left at a share's end
 * take 4x2 / 4x1 steps (asm), channels beyond the last block of 4 take 1x2 / 1x1 (C). 1x1
 * without pooling, in a tile's first and last call with such shifts: a share's steps in one
 * asm run (k4run), the pixels left in tail4.
 *
 * Team work: as the Fixed16 HWC path (conv_hwc.c): the re-layout in (row, channel quad)
 * units, the weights by output channel, the compute in equal shares of the (block of 4
 * output channels, pixel) plane; fused pooling in (block of 4 channels, pooled row) items,
 * the conv sums of a chunk of pooled columns in a per-core int32 buffer, max-pooled, then
 * requantised once per pooled output.
 */
#include <stddef.h>

#include "conv8_internal.h"

typedef struct {
  int sub;
  uint32_t hp, wp;       /* rows and pixels per row of X */
  uint32_t c4;           /* bytes per pixel */
  uint32_t n;            /* words per window row */
  uint32_t rstep, cstep; /* bytes of X between output rows / output columns */
  uint32_t xadv;         /* bytes between window rows */
  uint32_t wco;          /* weight bytes per output channel */
  uint32_t x_bytes, w_bytes;
} geom_t;

static void geom(const bk8_conv_args_t* a, geom_t* g) {
  g->sub = a->kh == 1 && a->kw == 1;
  g->c4 = (a->cin + 3u) & ~3u;
  if (g->sub) {
    g->hp = a->out_h;
    g->wp = a->out_w;
    g->n = g->c4 / 4u;
    g->rstep = g->wp * g->c4;
    g->cstep = g->c4;
    g->wco = g->c4;
  } else {
    /* Only the rows and columns the outputs read. */
    const uint32_t hp = (uint32_t)a->pad_top + a->in_h + a->pad_bottom;
    const uint32_t wp = (uint32_t)a->pad_left + a->in_w + a->pad_right;
    const uint32_t hn = (a->out_h - 1u) * a->stride_h + a->kh;
    const uint32_t wn = (a->out_w - 1u) * a->stride_w + a->kw;
    g->hp = hp < hn ? hp : hn;
    g->wp = wp < wn ? wp : wn;
    g->n = a->kw * g->c4 / 4u;
    g->rstep = a->stride_h * g->wp * g->c4;
    g->cstep = a->stride_w * g->c4;
    g->wco = (uint32_t)a->kh * a->kw * g->c4;
  }
  g->xadv = g->wp * g->c4;
  g->x_bytes = g->hp * g->wp * g->c4;
  g->w_bytes = (uint32_t)a->cout * g->wco;
}

#define POOL_CO 4u
#define POOL_QC 16u

static uint32_t pool_chunk_w(const bk8_conv_args_t* a) {
  const uint32_t w = (POOL_QC - 1u) * a->pool_stride + a->pool_k;
  return w < a->out_w ? w : a->out_w;
}

uint32_t bk8__hwc_scratch(const bk8_conv_args_t* a) {
  geom_t g;
  geom(a, &g);
  uint32_t bytes = g.x_bytes + (a->w_packed ? 0u : g.w_bytes);
  if (a->pool_k) bytes += bk8__conv_team(a) * POOL_CO * a->pool_k * pool_chunk_w(a) * 4u;
  return bytes;
}

uint32_t bk8__hwc_wsize(const bk8_conv_args_t* a) {
  geom_t g;
  geom(a, &g);
  return g.w_bytes;
}

/* ---- the 4x4 step ----------------------------------------------------------------------
 * Four pixels of the share, anywhere (their windows may lie on two output rows), each with
 * its own pointer: a share's pixels run 4 at a time across row ends (a 7-wide map is 49
 * pixels = 12 steps and 1 pixel, not 7 x (4 + 2 + 1)). */
typedef struct {
  const uint8_t* x[4]; /* first window row of each pixel */
  const int8_t* w;     /* the block's interleaved weights */
  uint32_t n, k;
  int32_t adv; /* bytes added after a window row */
  int32_t c[16];
  const int32_t* ci; /* start sums, 4 words per channel, rows cis bytes apart */
  int32_t cis;
  int32_t* co; /* end sums (dst == NULL), rows cos bytes apart */
  int32_t cos;
  const bk8_rq_t* qp; /* dst != NULL: the 4 channels' fast requantisations */
  int32_t lo, hi;
  uint8_t* dst; /* output bytes, channel rows dsb bytes apart */
  int32_t dsb;
} k4x4_t;

#ifdef __riscv
#define LW4(d, p) ".insn i 0x0b, 2, " d ", " p ", 4\n"        /* p.lw d, 4(p!) */
#define LWI(d, p, i) ".insn i 0x0b, 2, " d ", " p ", " i "\n" /* p.lw d, i(p!) */
#define PMAX(d, r) ".insn r 0x33, 6, 0x02, " d ", " d ", " r "\n"
#define PMIN(d, r) ".insn r 0x33, 4, 0x02, " d ", " d ", " r "\n"
#define CLIPUR(d, r) ".insn r 0x33, 6, 0x0A, " d ", " d ", " r "\n" /* p.clipur: [0, r] */
/* One output channel's 4 sums: requantise with the bk8_rq_t {m, rnd, sh} at t0 (post-increment
 * loads: then t0 += 16), the clamp CL (to [t1, t2]), 4 bytes at t3, then t3 += t4 (the next
 * channel's row). */
#define RQ4(a, b, c, d) RQ4_IN(a, b, c, d, "t5", "t6", "a1")
/* RQ4 with {m, rnd, sh} loaded into the registers M, R, S. */
#define RQ4_IN(a, b, c, d, M, R, S) \
  LWI(M, "t0", "4")                 \
  LWI(R, "t0", "4")                 \
  LWI(S, "t0", "8") OP4("mulh", a, b, c, d, M) OP4("add", a, b, c, d, R) OP4("sra", a, b, c, d, S)
/* "op x, x, r" for each of the 4 registers x. */
#define OP4(op, a, b, c, d, r)                                                                    \
  op " " a ", " a ", " r "\n " op " " b ", " b ", " r "\n " op " " c ", " c ", " r "\n " op " " d \
     ", " d ", " r "\n"
#define ST4(a, b, c, d) \
  "sb " a ", 0(t3)\n sb " b ", 1(t3)\n sb " c ", 2(t3)\n sb " d ", 3(t3)\n add t3, t3, t4\n"
#define FIN4(a, b, c, d) \
  RQ4(a, b, c, d)        \
  PMAX(a, "t1")          \
  PMAX(b, "t1")          \
  PMAX(c, "t1")          \
  PMAX(d, "t1") PMIN(a, "t2") PMIN(b, "t2") PMIN(c, "t2") PMIN(d, "t2") ST4(a, b, c, d)
#define FIN4U(a, b, c, d) \
  RQ4(a, b, c, d) CLIPUR(a, "t2") CLIPUR(b, "t2") CLIPUR(c, "t2") CLIPUR(d, "t2") ST4(a, b, c, d)
/* One word of a 4x4 step: 4 pixel loads (a0, a2, a3, t6: t0, t1), 4 weight loads (a1: t2..t5),
 * 16 dot products into s0..s11, a4..a7, every load at least one instruction before its use;
 * END goes before the last instruction (a hardware loop's end label, or ""). */
/* clang-format off */
#define WORD4X4(DOTF, END)                                                                  \
  LW4("t0", "a0") LW4("t2", "a1") LW4("t3", "a1") LW4("t1", "a2")                          \
  DOT("s0", "t0", "t2", DOTF) DOT("s4", "t0", "t3", DOTF) LW4("t4", "a1")                  \
  DOT("s1", "t1", "t2", DOTF) LW4("t5", "a1") DOT("s5", "t1", "t3", DOTF)                  \
  DOT("s8", "t0", "t4", DOTF) DOT("s9", "t1", "t4", DOTF) DOT("a4", "t0", "t5", DOTF)      \
  LW4("t0", "a3") DOT("a5", "t1", "t5", DOTF) LW4("t1", "t6")                              \
  DOT("s2", "t0", "t2", DOTF) DOT("s6", "t0", "t3", DOTF) DOT("s3", "t1", "t2", DOTF)      \
  DOT("s7", "t1", "t3", DOTF) DOT("s10", "t0", "t4", DOTF) DOT("s11", "t1", "t4", DOTF)    \
  DOT("a6", "t0", "t5", DOTF) END DOT("a7", "t1", "t5", DOTF)
/* clang-format on */
/* 28 live registers in the loop (16 sums, 6 temporaries, 4 pixel pointers, the weight
 * pointer, the row advance): the statement takes one pointer to its arguments, saves it on
 * the stack and names every register itself (as conv_hwc.c); the inner loop's count, set up
 * again in every window row, lives in tp (saved and restored: no interrupt runs on the
 * cluster cores). DOTF is the funct7 of the dot
 * product: 0x5C pv.sdotsp.b, 0x54 pv.sdotusp.b (pixel unsigned). Per word: 4 pixel loads,
 * 4 weight loads, 16 dot products, every load at least one instruction before its use. */
#define K4X4_BODY(DOTF)                  \
  register k4x4_t* a0 __asm__("a0") = t; \
  __asm__ volatile(                                                                              \
      "addi sp, sp, -16\n"                                                                       \
      "sw a0, 12(sp)\n sw tp, 8(sp)\n"                                                          \
      "lw t0, 96(a0)\n lw t1, 100(a0)\n"                                                         \
      "lw s0, 0(t0)\n lw s1, 4(t0)\n lw s2, 8(t0)\n lw s3, 12(t0)\n add t0, t0, t1\n"            \
      "lw s4, 0(t0)\n lw s5, 4(t0)\n lw s6, 8(t0)\n lw s7, 12(t0)\n add t0, t0, t1\n"            \
      "lw s8, 0(t0)\n lw s9, 4(t0)\n lw s10, 8(t0)\n lw s11, 12(t0)\n add t0, t0, t1\n"          \
      "lw a4, 0(t0)\n lw a5, 4(t0)\n lw a6, 8(t0)\n lw a7, 12(t0)\n"                             \
      "lw t0, 24(a0)\n lw tp, 20(a0)\n lw a1, 16(a0)\n lw ra, 28(a0)\n"                          \
      "lw a2, 4(a0)\n lw a3, 8(a0)\n lw t6, 12(a0)\n lw a0, 0(a0)\n"                             \
      ".balign 4\n.option push\n.option norvc\n"                                                 \
      ".insn i 0x7b, 4, x1, t0, 58\n" /* lp.setup L1, k: 29 instructions */                     \
      ".insn i 0x7b, 4, x0, tp, 48\n" /* lp.setup L0, n: 24 instructions */                     \
      WORD4X4(DOTF, "") \
      "add a0, a0, ra\n add a2, a2, ra\n add a3, a3, ra\n add t6, t6, ra\n"                      \
      ".option pop\n"                                                                            \
      "lw a0, 12(sp)\n lw tp, 8(sp)\n"                                                           \
      "addi sp, sp, 16\n"                                                                        \
      "lw t3, 124(a0)\n"                                                                         \
      "beqz t3, 1f\n"                                                                            \
      "lw t0, 112(a0)\n lw t1, 116(a0)\n lw t2, 120(a0)\n lw t4, 128(a0)\n"                      \
      "bnez t1, 3f\n" FIN4U("s0", "s1", "s2", "s3") FIN4U("s4", "s5", "s6", "s7")                \
          FIN4U("s8", "s9", "s10", "s11") FIN4U("a4", "a5", "a6", "a7") "j 2f\n"                 \
                                                                        "3:\n" FIN4(             \
                                                                            "s0", "s1", "s2",    \
                                                                            "s3")                \
              FIN4("s4", "s5", "s6", "s7") FIN4("s8", "s9", "s10", "s11")                        \
                  FIN4("a4", "a5", "a6", "a7") "j 2f\n"                                          \
                                               "1:\n"                                            \
                                               "lw t0, 104(a0)\n lw t1, 108(a0)\n"               \
                                               "sw s0, 0(t0)\n sw s1, 4(t0)\n sw s2, 8(t0)\n "   \
                                               "sw s3, 12(t0)\n add t0, t0, t1\n"                \
                                               "sw s4, 0(t0)\n sw s5, 4(t0)\n sw s6, 8(t0)\n "   \
                                               "sw s7, 12(t0)\n add t0, t0, t1\n"                \
                                               "sw s8, 0(t0)\n sw s9, 4(t0)\n sw s10, 8(t0)\n "  \
                                               "sw s11, 12(t0)\n add t0, t0, t1\n"               \
                                               "sw a4, 0(t0)\n sw a5, 4(t0)\n sw a6, 8(t0)\n "   \
                                               "sw a7, 12(t0)\n"                                 \
                                               "2:\n"                                            \
      : "+r"(a0)                                                                                 \
      :                                                                                          \
      : "ra", "t0", "t1", "t2", "t3", "t4", "t5", "t6", "s0", "s1", "s2", "s3", "s4", "s5", "s6", \
        "s7", "s8", "s9", "s10", "s11", "a1", "a2", "a3", "a4", "a5", "a6", "a7", "memory");
#define DOT(d, a, b, f) ".insn r 0x57, 1, " #f ", " d ", " a ", " b "\n"
static void k4x4_s(k4x4_t* t) {
  K4X4_BODY(0x5C)
}
static void k4x4_u(k4x4_t* t) {
  K4X4_BODY(0x54)
}
#undef DOT
#else
static void k4x4_gen(k4x4_t* t, int u) {
  const int8_t* w = t->w;
  /* The sums in a local array, as the GAP8 step keeps them in registers (t->c may be its
   * start block). */
  int32_t c[16];
  for (uint32_t j = 0; j < 16; ++j) c[j] = t->ci[(j / 4) * (uint32_t)(t->cis / 4) + j % 4];
  const uint32_t row = (uint32_t)t->adv + 4u * t->n;
  for (uint32_t ky = 0; ky < t->k; ++ky)
    for (uint32_t i = 0; i < t->n; ++i, w += 16)
      for (uint32_t j = 0; j < 4; ++j) {
        const uint32_t xj = bk_ld4(t->x[j] + ky * row + 4 * i);
        for (uint32_t ch = 0; ch < 4; ++ch)
          c[4 * ch + j] = u ? bk_sdotu4(c[4 * ch + j], xj, bk_ld4(w + 4 * ch))
                            : bk_sdot4(c[4 * ch + j], xj, bk_ld4(w + 4 * ch));
      }
  for (uint32_t j = 0; j < 16; ++j) {
    if (t->dst) {
      const bk8_rq_t* q = t->qp + j / 4;
      const int32_t v = (bk8_mulh(c[j], q->m) + q->rnd) >> q->sh;
      t->dst[(j / 4) * (uint32_t)t->dsb + j % 4] = (uint8_t)bk_min(bk_max(v, t->lo), t->hi);
    } else {
      t->co[(j / 4) * (uint32_t)(t->cos / 4) + j % 4] = c[j];
    }
  }
}
static void k4x4_s(k4x4_t* t) {
  k4x4_gen(t, 0);
}
static void k4x4_u(k4x4_t* t) {
  k4x4_gen(t, 1);
}
#endif

/* ---- the 1x1 run -----------------------------------------------------------------------
 * 1x1 steps whose pixels are consecutive in X (SUB without pooling: a share's pixels, c4
 * bytes apart), sums from the bias, requantised fast: a hardware loop over the steps around
 * the word loop, so a step's set-up is 16 loads of the bias and 14 other instructions
 * instead of a call, the struct and the saved registers. Four pixel pointers each advance
 * c4 bytes in the word loop, then 3 * c4 to their pixel of the next step. */
typedef struct {
  int32_t c[16];      /* the bias, 4 words per channel */
  const uint8_t* x;   /* 64: the first step's first pixel */
  const int8_t* w;    /* 68: the block's interleaved weights */
  uint32_t n;         /* 72: words per pixel */
  int32_t adv;        /* 76: 3 * c4 */
  uint32_t steps;     /* 80: >= 1 */
  const bk8_rq_t* qp; /* 84: the 4 channels' fast requantisations */
  int32_t lo, hi;     /* 88, 92 */
  uint8_t* dst;       /* 96: the first step's outputs, advanced by the run */
  int32_t dsb;        /* 100: bytes between channel rows of dst */
  uint32_t c4;        /* 104: bytes per pixel */
} k4run_t;

#ifdef __riscv
/* RQ4 with {m, rnd, sh} in t5, a1, ra: t6 holds a pixel pointer here. */
#define RQ4R(a, b, c, d) RQ4_IN(a, b, c, d, "t5", "a1", "ra")
#define SB4(a, b, c, d) "sb " a ", 0(t3)\n sb " b ", 1(t3)\n sb " c ", 2(t3)\n sb " d ", 3(t3)\n"
#define CLAMP4(a, b, c, d) \
  PMAX(a, "t1")            \
  PMAX(b, "t1")            \
  PMAX(c, "t1")            \
  PMAX(d, "t1")            \
  PMIN(a, "t2")            \
  PMIN(b, "t2")            \
  PMIN(c, "t2")            \
  PMIN(d,                  \
       "t"                 \
       "2")
#define CLIP4(a, b, c, d) CLIPUR(a, "t2") CLIPUR(b, "t2") CLIPUR(c, "t2") CLIPUR(d, "t2")
/* lp.setup L, rs1 (x number RS), ending at the label E (norvc, norelax between the two):
 * the offset from the assembler, so the bodies need not be counted. */
#define LPSETUP(L, RS, S, E) \
  S ": .word 0x407b | (" #L " << 7) | (" #RS " << 15) | (((" E " - " S ") / 2) << 20)\n"
/* CL: CLAMP4 or CLIP4; LO: the load of lo for CLAMP4. Per step: 16 bias loads, 2 loads and
 * the word loop's set-up, its 24 instructions per word, 5 loads (6 with lo), 4 pointer adds,
 * 2 for dst, per channel 16 (requantisation) + 4 (p.clipur) or 8 (p.max / p.min) + 4
 * stores, 3 adds between the channels: 153 + 24 (n - 1) or 170 + 24 (n - 1) instructions. */
#define K4RUN_BODY(DOTF, CL, LO)          \
  register k4run_t* a0 __asm__("a0") = t; \
  __asm__ volatile(                                                                      \
      "addi sp, sp, -16\n sw tp, 12(sp)\n mv tp, a0\n"                                   \
      "lw t0, 104(tp)\n lw a0, 64(tp)\n lw t1, 80(tp)\n"                                 \
      "add a2, a0, t0\n add a3, a2, t0\n add t6, a3, t0\n"                               \
      ".balign 4\n.option push\n.option norvc\n.option norelax\n"                        \
      LPSETUP(1, 6, ".Lrs%=", ".Lre%=") /* lp.setup L1, t1 (steps) */                    \
      "lw s0, 0(tp)\n lw s1, 4(tp)\n lw s2, 8(tp)\n lw s3, 12(tp)\n"                     \
      "lw s4, 16(tp)\n lw s5, 20(tp)\n lw s6, 24(tp)\n lw s7, 28(tp)\n"                  \
      "lw s8, 32(tp)\n lw s9, 36(tp)\n lw s10, 40(tp)\n lw s11, 44(tp)\n"                \
      "lw a4, 48(tp)\n lw a5, 52(tp)\n lw a6, 56(tp)\n lw a7, 60(tp)\n"                  \
      "lw t0, 72(tp)\n lw a1, 68(tp)\n"                                                  \
      LPSETUP(0, 5, ".Lws%=", ".Lwe%=") /* lp.setup L0, t0 (n) */                        \
      WORD4X4(DOTF, ".Lwe%=: ") \
      "lw ra, 76(tp)\n lw t0, 84(tp)\n lw t2, 92(tp)\n" LO "lw t3, 96(tp)\n lw t4, 100(tp)\n" \
      "add a0, a0, ra\n add a2, a2, ra\n add a3, a3, ra\n add t6, t6, ra\n"              \
      "addi ra, t3, 4\n sw ra, 96(tp)\n"                                                 \
      RQ4R("s0", "s1", "s2", "s3") CL("s0", "s1", "s2", "s3") SB4("s0", "s1", "s2", "s3") \
      "add t3, t3, t4\n"                                                                 \
      RQ4R("s4", "s5", "s6", "s7") CL("s4", "s5", "s6", "s7") SB4("s4", "s5", "s6", "s7") \
      "add t3, t3, t4\n"                                                                 \
      RQ4R("s8", "s9", "s10", "s11") CL("s8", "s9", "s10", "s11")                        \
      SB4("s8", "s9", "s10", "s11") "add t3, t3, t4\n"                                   \
      RQ4R("a4", "a5", "a6", "a7") CL("a4", "a5", "a6", "a7")                            \
      "sb a4, 0(t3)\n sb a5, 1(t3)\n sb a6, 2(t3)\n .Lre%=: sb a7, 3(t3)\n"              \
      ".option pop\n"                                                                    \
      "lw tp, 12(sp)\n addi sp, sp, 16\n"                                                \
      : "+r"(a0)                                                                         \
      :                                                                                  \
      : "ra", "t0", "t1", "t2", "t3", "t4", "t5", "t6", "s0", "s1", "s2", "s3", "s4", "s5", \
        "s6", "s7", "s8", "s9", "s10", "s11", "a1", "a2", "a3", "a4", "a5", "a6", "a7", "memory");
#define DOT(d, a, b, f) ".insn r 0x57, 1, " #f ", " d ", " a ", " b "\n"
static __attribute__((noinline)) void k4run_uc(k4run_t* t) {
  K4RUN_BODY(0x54, CLIP4, "")
}
static __attribute__((noinline)) void k4run_ug(k4run_t* t) {
  K4RUN_BODY(0x54, CLAMP4, "lw t1, 88(tp)\n")
}
static __attribute__((noinline)) void k4run_sc(k4run_t* t) {
  K4RUN_BODY(0x5C, CLIP4, "")
}
static __attribute__((noinline)) void k4run_sg(k4run_t* t) {
  K4RUN_BODY(0x5C, CLAMP4, "lw t1, 88(tp)\n")
}
#undef DOT
static void k4run(k4run_t* t, int u) {
  if (t->lo == 0)
    u ? k4run_uc(t) : k4run_sc(t);
  else
    u ? k4run_ug(t) : k4run_sg(t);
}
#else
static void k4run(k4run_t* t, int u) {
  k4x4_t s;
  s.w = t->w, s.n = t->n, s.k = 1, s.adv = 0;
  s.ci = t->c, s.cis = 16, s.qp = t->qp, s.lo = t->lo, s.hi = t->hi, s.dsb = t->dsb;
  for (uint32_t i = 0; i < t->steps; ++i) {
    for (uint32_t j = 0; j < 4; ++j) s.x[j] = t->x + (4u * i + j) * t->c4;
    s.dst = t->dst + 4u * i;
    k4x4_gen(&s, u);
  }
}
#endif

/* Remainder steps, plain C with the dot-product intrinsics (u: unsigned pixels, a constant
 * after inlining). np pixels (1 or 2) of nch channels (4: interleaved block; 1: words wstep
 * bytes apart). */

static inline __attribute__((always_inline)) void kstep(int u, int nch, int np, int32_t* c,
                                                        const uint8_t* x0, const uint8_t* x1,
                                                        const int8_t* w, uint32_t wstep, uint32_t n,
                                                        uint32_t k, uint32_t xadv) {
  for (uint32_t ky = 0; ky < k; ++ky, x0 += xadv, x1 += xadv)
    for (uint32_t i = 0; i < n; ++i, w += wstep) {
      const uint32_t xa = bk_ld4(x0 + 4 * i), xb = np > 1 ? bk_ld4(x1 + 4 * i) : 0;
      for (int j = 0; j < nch; ++j) {
        const uint32_t wj = bk_ld4(w + 4 * j);
        c[np * j] = bk8_dot4(u, c[np * j], xa, wj);
        if (np > 1) c[np * j + 1] = bk8_dot4(u, c[np * j + 1], xb, wj);
      }
    }
}

static void kstep_any(int u, int nch, int np, int32_t* c, const uint8_t* x0, const uint8_t* x1,
                      const int8_t* w, uint32_t wstep, uint32_t n, uint32_t k, uint32_t xadv) {
  if (u) {
    if (nch == 4 && np == 2)
      kstep(1, 4, 2, c, x0, x1, w, wstep, n, k, xadv);
    else if (nch == 4)
      kstep(1, 4, 1, c, x0, x1, w, wstep, n, k, xadv);
    else if (np == 2)
      kstep(1, 1, 2, c, x0, x1, w, wstep, n, k, xadv);
    else
      kstep(1, 1, 1, c, x0, x1, w, wstep, n, k, xadv);
  } else {
    if (nch == 4 && np == 2)
      kstep(0, 4, 2, c, x0, x1, w, wstep, n, k, xadv);
    else if (nch == 4)
      kstep(0, 4, 1, c, x0, x1, w, wstep, n, k, xadv);
    else if (np == 2)
      kstep(0, 1, 2, c, x0, x1, w, wstep, n, k, xadv);
    else
      kstep(0, 1, 1, c, x0, x1, w, wstep, n, k, xadv);
  }
}

#ifdef __riscv
/* 4 channels x 2 pixels (the two may lie on two rows), for the 1-3 pixels at a share's end:
 * per word 2 pixel loads, 4 weight loads, 8 dot products (32 MAC in 14 cycles). Temporaries
 * are fixed registers (clobbers); the loop bodies are written without compressed
 * instructions so that the hardware-loop end offsets are the constants below. */
#define K4X2_BODY(DOTF)                                                                       \
  int32_t c00 = c[0], c01 = c[1], c10 = c[2], c11 = c[3], c20 = c[4], c21 = c[5], c30 = c[6], \
          c31 = c[7];                                                                         \
  const uint32_t adv = xadv - n * 4u;                                                         \
  __asm__ volatile(                                                                           \
      ".balign 4\n.option push\n.option norelax\n.option norvc\n"                             \
      ".insn i 0x7b, 4, x1, %[k], 34\n" /* lp.setup L1, k: 17 instructions */                 \
      ".insn i 0x7b, 4, x0, %[n], 28\n" /* lp.setup L0, n: 14 instructions */                 \
      ".insn i 0x0b, 2, t0, %[p0], 4\n .insn i 0x0b, 2, t1, %[p1], 4\n"                       \
      ".insn i 0x0b, 2, t2, %[q], 4\n .insn i 0x0b, 2, t3, %[q], 4\n"                         \
      ".insn r 0x57, 1, " DOTF ", %[c00], t0, t2\n .insn r 0x57, 1, " DOTF                    \
      ", %[c01], t1, t2\n"                                                                    \
      ".insn i 0x0b, 2, t4, %[q], 4\n"                                                        \
      ".insn r 0x57, 1, " DOTF ", %[c10], t0, t3\n .insn r 0x57, 1, " DOTF                    \
      ", %[c11], t1, t3\n"                                                                    \
      ".insn i 0x0b, 2, t5, %[q], 4\n"                                                        \
      ".insn r 0x57, 1, " DOTF ", %[c20], t0, t4\n .insn r 0x57, 1, " DOTF                    \
      ", %[c21], t1, t4\n"                                                                    \
      ".insn r 0x57, 1, " DOTF ", %[c30], t0, t5\n .insn r 0x57, 1, " DOTF                    \
      ", %[c31], t1, t5\n"                                                                    \
      "add %[p0], %[p0], %[adv]\n add %[p1], %[p1], %[adv]\n"                                 \
      ".option pop\n"                                                                         \
      : [c00] "+r"(c00), [c01] "+r"(c01), [c10] "+r"(c10), [c11] "+r"(c11), [c20] "+r"(c20),  \
        [c21] "+r"(c21), [c30] "+r"(c30), [c31] "+r"(c31), [p0] "+r"(x0), [p1] "+r"(x1),      \
        [q] "+r"(w)                                                                           \
      : [k] "r"(k), [n] "r"(n), [adv] "r"(adv)                                                \
      : "t0", "t1", "t2", "t3", "t4", "t5", "memory");                                        \
  c[0] = c00, c[1] = c01, c[2] = c10, c[3] = c11, c[4] = c20, c[5] = c21, c[6] = c30, c[7] = c31;
static void k4x2_s(int32_t c[8], const uint8_t* x0, const uint8_t* x1, const int8_t* w, uint32_t n,
                   uint32_t k, uint32_t xadv) {
  K4X2_BODY("0x5C")
}
static void k4x2_u(int32_t c[8], const uint8_t* x0, const uint8_t* x1, const int8_t* w, uint32_t n,
                   uint32_t k, uint32_t xadv) {
  K4X2_BODY("0x54")
}
/* 4 channels x 1 pixel: per word 1 pixel load, 4 weight loads, 4 dot products. */
#define K4X1_BODY(DOTF)                                                                        \
  int32_t c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3];                                          \
  const uint32_t adv = xadv - n * 4u;                                                          \
  __asm__ volatile(                                                                            \
      ".balign 4\n.option push\n.option norelax\n.option norvc\n"                              \
      ".insn i 0x7b, 4, x1, %[k], 24\n" /* lp.setup L1, k: 12 instructions */                  \
      ".insn i 0x7b, 4, x0, %[n], 18\n" /* lp.setup L0, n: 9 instructions */                   \
      ".insn i 0x0b, 2, t0, %[p0], 4\n .insn i 0x0b, 2, t2, %[q], 4\n"                         \
      ".insn i 0x0b, 2, t3, %[q], 4\n .insn r 0x57, 1, " DOTF                                  \
      ", %[c0], t0, t2\n"                                                                      \
      ".insn i 0x0b, 2, t4, %[q], 4\n .insn r 0x57, 1, " DOTF                                  \
      ", %[c1], t0, t3\n"                                                                      \
      ".insn i 0x0b, 2, t5, %[q], 4\n .insn r 0x57, 1, " DOTF                                  \
      ", %[c2], t0, t4\n"                                                                      \
      ".insn r 0x57, 1, " DOTF                                                                 \
      ", %[c3], t0, t5\n"                                                                      \
      "nop\n add %[p0], %[p0], %[adv]\n"                                                       \
      ".option pop\n"                                                                          \
      : [c0] "+r"(c0), [c1] "+r"(c1), [c2] "+r"(c2), [c3] "+r"(c3), [p0] "+r"(x0), [q] "+r"(w) \
      : [k] "r"(k), [n] "r"(n), [adv] "r"(adv)                                                 \
      : "t0", "t2", "t3", "t4", "t5", "memory");                                               \
  c[0] = c0, c[1] = c1, c[2] = c2, c[3] = c3;
static void k4x1_s(int32_t c[4], const uint8_t* x0, const int8_t* w, uint32_t n, uint32_t k,
                   uint32_t xadv) {
  K4X1_BODY("0x5C")
}
static void k4x1_u(int32_t c[4], const uint8_t* x0, const int8_t* w, uint32_t n, uint32_t k,
                   uint32_t xadv) {
  K4X1_BODY("0x54")
}
#endif

/* ---- re-layout of the tile and the weights --------------------------------------------- */
/* n pixels of channels s[0..3] (NULL: a zero byte), sstep bytes apart, into the words
 * d[0], d[dstep], ... */
void bk8__pack4(uint8_t* d, const uint8_t* const s[4], uint32_t n, uint32_t dstep, uint32_t sstep) {
  if (s[1] && s[2] && s[3]) {
    const uint8_t *p0 = s[0], *p1 = s[1], *p2 = s[2], *p3 = s[3];
#ifdef __riscv
    const uint32_t quads = sstep == 1 ? n / 4u : 0u;
    if (quads) {
      /* Contiguous sources: a 4x4 byte transpose per 4 pixels, 4 (possibly misaligned)
       * p.lw, 4 pv.shuffle2.b pairing the channels, 2 pv.pack.h and 2 pv.shuffle2.h forming
       * the pixels' words, 4 p.sw: 22 instructions per 4 pixels. */
      const uint32_t m1 = 0x05010400u, m2 = 0x07030602u, m3 = 0x00030001u;
      __asm__ volatile(
          ".balign 4\n.option push\n.option norvc\n"
          ".insn i 0x7b, 4, x0, %[q], 44\n" /* lp.setup L0, quads: 22 instructions */
          ".insn i 0x0b, 2, t0, %[a], 4\n"  /* p.lw t0, 4(a!) */
          ".insn i 0x0b, 2, t1, %[b], 4\n"
          ".insn i 0x0b, 2, t2, %[c], 4\n"
          ".insn i 0x0b, 2, t3, %[e], 4\n"
          "mv t4, t0\n .insn r 0x57, 1, 0x64, t4, t1, %[m1]\n" /* c0 c1 of pixels 0, 1 */
          "mv t5, t0\n .insn r 0x57, 1, 0x64, t5, t1, %[m2]\n" /* c0 c1 of pixels 2, 3 */
          "mv t6, t2\n .insn r 0x57, 1, 0x64, t6, t3, %[m1]\n" /* c2 c3 of pixels 0, 1 */
          "mv t0, t2\n .insn r 0x57, 1, 0x64, t0, t3, %[m2]\n" /* c2 c3 of pixels 2, 3 */
          ".insn r 0x57, 0, 0x68, t1, t6, t4\n"                /* pixel 0 (pv.pack.h) */
          ".insn r 0x2b, 6, 0, %[ds], %[d], t1\n"              /* p.sw t1, ds(d!) */
          "mv t2, t4\n .insn r 0x57, 0, 0x64, t2, t6, %[m3]\n" /* pixel 1 (pv.shuffle2.h) */
          ".insn r 0x2b, 6, 0, %[ds], %[d], t2\n"
          ".insn r 0x57, 0, 0x68, t3, t0, t5\n" /* pixel 2 */
          ".insn r 0x2b, 6, 0, %[ds], %[d], t3\n"
          "mv t1, t5\n .insn r 0x57, 0, 0x64, t1, t0, %[m3]\n" /* pixel 3 */
          ".insn r 0x2b, 6, 0, %[ds], %[d], t1\n"
          ".option pop\n"
          : [a] "+r"(p0), [b] "+r"(p1), [c] "+r"(p2), [e] "+r"(p3), [d] "+r"(d)
          : [q] "r"(quads), [ds] "r"(dstep), [m1] "r"(m1), [m2] "r"(m2), [m3] "r"(m3)
          : "t0", "t1", "t2", "t3", "t4", "t5", "t6", "memory");
      n -= 4u * quads;
    }
    if (n) {
      /* p.lbu x4 (post-increment), p.insert x3, p.sw: 8 instructions a pixel. */
      __asm__ volatile(
          ".balign 4\n.option push\n.option norvc\n"
          ".insn i 0x7b, 4, x0, %[n], 16\n"          /* lp.setup L0, n: 8 instructions */
          ".insn r 0x0b, 7, 0x20, t0, %[a], %[ss]\n" /* p.lbu t0, ss(a!) */
          ".insn r 0x0b, 7, 0x20, t1, %[b], %[ss]\n"
          ".insn r 0x0b, 7, 0x20, t2, %[c], %[ss]\n"
          ".insn r 0x0b, 7, 0x20, t3, %[e], %[ss]\n"
          ".insn i 0x33, 2, t0, t1, -792\n"       /* p.insert t0, t1, 7, 8 (0xCE8) */
          ".insn i 0x33, 2, t0, t2, -784\n"       /* p.insert t0, t2, 7, 16 */
          ".insn i 0x33, 2, t0, t3, -776\n"       /* p.insert t0, t3, 7, 24 */
          ".insn r 0x2b, 6, 0, %[ds], %[d], t0\n" /* p.sw t0, ds(d!) */
          ".option pop\n"
          : [a] "+r"(p0), [b] "+r"(p1), [c] "+r"(p2), [e] "+r"(p3), [d] "+r"(d)
          : [n] "r"(n), [ds] "r"(dstep), [ss] "r"(sstep)
          : "t0", "t1", "t2", "t3", "memory");
    }
#else
    for (uint32_t i = 0; i < n; ++i, d += dstep)
      bk_st4(d, (uint32_t)p0[i * sstep] | (uint32_t)p1[i * sstep] << 8 |
                    (uint32_t)p2[i * sstep] << 16 | (uint32_t)p3[i * sstep] << 24);
#endif
    return;
  }
  for (uint32_t i = 0; i < n; ++i, d += dstep) {
    uint32_t v = 0;
    for (int j = 0; j < 4; ++j)
      if (s[j]) v |= (uint32_t)s[j][i * sstep] << (8 * j);
    bk_st4(d, v);
  }
}

static void zero_quads(uint8_t* d, uint32_t n, uint32_t c4, uint32_t q0, uint32_t q1) {
  if (q0 == 0 && 4u * q1 == c4) {
    for (uint32_t i = 0; i < n * c4; i += 4) bk_st4(d + i, 0);
    return;
  }
  for (uint32_t i = 0; i < n; ++i, d += c4)
    for (uint32_t q = q0; q < q1; ++q) bk_st4(d + 4u * q, 0);
}

static __attribute__((noinline)) void relayout_x(const bk8_conv_args_t* a, const geom_t* g,
                                                 uint8_t* x, int id, int nc) {
  const uint32_t c4 = g->c4, nq = c4 / 4u, plane = (uint32_t)a->in_h * a->in_w;
  const uint8_t* in = (const uint8_t*)a->in;
  uint32_t lo, hi;
  /* Units of (row, channel quad), row-major. */
  bk_split(g->hp * nq, id, nc, &lo, &hi);
  if (lo >= hi) return;
  uint32_t y = lo / nq, q0 = lo - y * nq;
  for (uint32_t u = lo; u < hi; ++y, q0 = 0) {
    const uint32_t q1 = hi - u < nq - q0 ? q0 + hi - u : nq;
    u += q1 - q0;
    uint8_t* row = x + (size_t)y * g->wp * c4;
    uint32_t w = g->wp, sstep = a->stride_w, iy = y * a->stride_h, pl = 0;
    if (!g->sub) {
      const int iys = (int)y - a->pad_top;
      if (iys < 0 || iys >= a->in_h) {
        zero_quads(row, g->wp, c4, q0, q1);
        continue;
      }
      iy = (uint32_t)iys;
      pl = a->pad_left;
      w = g->wp - pl < a->in_w ? g->wp - pl : a->in_w;
      sstep = 1;
      zero_quads(row, pl, c4, q0, q1);
      zero_quads(row + (pl + w) * c4, g->wp - pl - w, c4, q0, q1);
    }
    const uint8_t* src = in + (size_t)iy * a->in_w;
    for (uint32_t q = q0; q < q1; ++q) {
      const uint32_t c = 4u * q;
      const uint8_t* s[4];
      for (uint32_t j = 0; j < 4; ++j) s[j] = c + j < a->cin ? src + (c + j) * plane : NULL;
      bk8__pack4(row + pl * c4 + c, s, w, c4, sstep);
    }
  }
}

/* W: full blocks of 4 channels interleaved word by word ([co/4][wco/4][4] words), the
 * others plain ([co][wco/4] words); word (tap t, quad q) = w[co][4q..4q+3][t]. */
static void relayout_w(const bk8_conv_args_t* a, const geom_t* g, const int8_t* src, int8_t* w,
                       int id, int nc) {
  uint32_t lo, hi;
  bk_split(a->cout, id, nc, &lo, &hi);
  const uint32_t kk = (uint32_t)a->kh * a->kw, full = a->cout & ~3u, nq = g->c4 / 4u;
  for (uint32_t co = lo; co < hi; ++co) {
    const int8_t* s = src + (size_t)co * a->cin * kk;
    uint8_t* dst;
    uint32_t step;
    if (co < full) {
      dst = (uint8_t*)w + (size_t)(co & ~3u) * g->wco + 4u * (co & 3u);
      step = 16;
    } else {
      dst = (uint8_t*)w + (size_t)co * g->wco;
      step = 4;
    }
    for (uint32_t q = 0; q < nq; ++q) {
      const uint8_t* p[4];
      for (uint32_t j = 0; j < 4; ++j)
        p[j] = 4u * q + j < a->cin ? (const uint8_t*)s + (4u * q + j) * kk : NULL;
      bk8__pack4(dst + q * step, p, kk, nq * step, 1);
    }
  }
}

void bk8__hwc_pack(const bk8_conv_args_t* a, const int8_t* src, int8_t* dst, int id, int nc) {
  geom_t g;
  geom(a, &g);
  relayout_w(a, &g, src, dst, id, nc);
}

/* ---- compute --------------------------------------------------------------------------- */
typedef struct {
  const bk8_conv_args_t* a;
  const geom_t* g;
  const uint8_t* x;
  const int8_t* w;
  uint32_t ow; /* pixels per row of the steps */
  int u;
} ctx_t;

static inline const uint8_t* pix(const ctx_t* c, uint32_t oy, uint32_t ox) {
  return c->x + (size_t)oy * c->g->rstep + (size_t)ox * c->g->cstep;
}

/* Value v of channel co: to dst (requantised, fin) or acc. */
static inline void put(const bk8_conv_args_t* a, int fin, const bk8_rq_t* r, int32_t v,
                       uint8_t* dst, int32_t* acc) {
  if (fin)
    *dst = (uint8_t)bk8_rq(r, v, a->q.lo, a->q.hi);
  else
    *acc = v;
}

/* 1 or 2 pixels (np) of channels co..co+3 at a share's end: a 4x2 or 4x1 step, then each
 * value to dst or acc (as compute4). Out of line and not unrolled: it runs once per block,
 * and its code would otherwise crowd the instruction cache beside the steps. */
static __attribute__((noinline)) void tail4(const ctx_t* c, uint32_t co, const uint8_t* x0,
                                            const uint8_t* x1, uint32_t np, int fin,
                                            const int32_t* b, const bk8_rq_t* r, uint8_t* dst,
                                            int32_t* acc, uint32_t ds) {
  const bk8_conv_args_t* a = c->a;
  const geom_t* g = c->g;
  const uint32_t n = g->n, k = g->sub ? 1u : a->kh;
  const int8_t* w = c->w + (size_t)co * g->wco;
  int32_t v[8];
#pragma GCC unroll 1
  for (uint32_t ch = 0; ch < 4; ++ch)
#pragma GCC unroll 1
    for (uint32_t q = 0; q < np; ++q) v[np * ch + q] = a->first ? b[ch] : acc[ch * ds + q];
#ifdef __riscv
  if (np == 2) {
    /* k4x2 wants v[2 * channel + pixel], as kstep_any's np = 2 order */
    if (c->u)
      k4x2_u(v, x0, x1, w, n, k, g->xadv);
    else
      k4x2_s(v, x0, x1, w, n, k, g->xadv);
  } else if (c->u) {
    k4x1_u(v, x0, w, n, k, g->xadv);
  } else {
    k4x1_s(v, x0, w, n, k, g->xadv);
  }
#else
  kstep_any(c->u, 4, (int)np, v, x0, x1, w, 16, n, k, g->xadv);
#endif
#pragma GCC unroll 1
  for (uint32_t ch = 0; ch < 4; ++ch)
#pragma GCC unroll 1
    for (uint32_t q = 0; q < np; ++q)
      put(a, fin, &r[ch], v[np * ch + q], dst + ch * ds + q, acc + ch * ds + q);
}

/* Channels co..co+3 (a block of 4), pixels [p_lo, p_hi). fin: requantise into dst, else
 * the sums go to acc (channel rows ds apart in both). */
/* Not inlined: worker stacks are 1 KB. */
static __attribute__((noinline)) void compute4(const ctx_t* c, uint32_t co, uint32_t p_lo,
                                               uint32_t p_hi, uint32_t oy0, int fin, uint8_t* dst,
                                               int32_t* acc, uint32_t ds) {
  const bk8_conv_args_t* a = c->a;
  const geom_t* g = c->g;
  const uint32_t ow = c->ow, n = g->n, k = g->sub ? 1u : a->kh;
  const int8_t* w = c->w + (size_t)co * g->wco;
  int32_t b[4];
  bk8_rq_t r[4];
  int fast = fin;
  for (uint32_t j = 0; j < 4; ++j) {
    b[j] = a->bias ? a->bias[co + j] : 0;
    if (fin) {
      r[j] = bk8_rq_prep(a->q.m[co + j], a->q.n[co + j]);
      fast &= r[j].fast;
    }
  }
  void (*step)(k4x4_t*) = c->u ? k4x4_u : k4x4_s;
  uint32_t oy = oy0, ox = p_lo - oy * ow;
  /* The current pixel's window, stepped along (one multiply per output row). */
  const uint8_t* cur = pix(c, oy, ox);
#define NEXT_PIXEL()                                    \
  do {                                                  \
    if (++ox == ow)                                     \
      ox = 0, ++oy, cur = c->x + (size_t)oy * g->rstep; \
    else                                                \
      cur += g->cstep;                                  \
  } while (0)
  uint32_t p = p_lo;
  k4x4_t t;
  t.w = w;
  t.n = n;
  t.k = k;
  t.adv = (int32_t)(g->xadv - n * 4u);
  t.qp = r, t.lo = a->q.lo, t.hi = a->q.hi, t.dsb = (int32_t)ds;
  if (a->first && fast) {
    /* The common case in a tight loop: sums from the bias, requantised by the step. */
    /* The bias block in t.c (4 words per channel): with dst set the step never writes t.c. */
    for (uint32_t j = 0; j < 16; ++j) t.c[j] = b[j / 4];
    t.ci = t.c, t.cis = 16;
    for (; p + 4 <= p_hi; p += 4) {
      t.dst = dst + (p - p_lo);
      t.x[0] = cur;
      NEXT_PIXEL();
      t.x[1] = cur;
      NEXT_PIXEL();
      t.x[2] = cur;
      NEXT_PIXEL();
      t.x[3] = cur;
      NEXT_PIXEL();
      step(&t);
    }
  }
  while (p < p_hi) {
    const size_t i = p - p_lo;
    if (p + 4 <= p_hi) {
      if (a->first) {
        /* The bias block in t.c (the step reads all its start sums before it writes). */
        for (uint32_t j = 0; j < 16; ++j) t.c[j] = b[j / 4];
        t.ci = t.c, t.cis = 16;
      } else
        t.ci = acc + i, t.cis = (int32_t)ds * 4;
      if (fast) {
        t.dst = dst + i;
      } else {
        t.dst = NULL;
        if (fin)
          t.co = t.c, t.cos = 16;
        else
          t.co = acc + i, t.cos = (int32_t)ds * 4;
      }
      for (uint32_t j = 0; j < 4; ++j) {
        t.x[j] = cur;
        NEXT_PIXEL();
      }
      step(&t);
      if (fin && !fast)
        for (uint32_t j = 0; j < 16; ++j)
          dst[i + (j / 4) * ds + j % 4] = (uint8_t)bk8_rq(&r[j / 4], t.c[j], a->q.lo, a->q.hi);
      p += 4;
      continue;
    }
    const uint32_t np = p + 2 <= p_hi ? 2u : 1u;
    const uint8_t* x0 = cur;
    NEXT_PIXEL();
    const uint8_t* x1 = x0;
    if (np == 2) {
      x1 = cur;
      NEXT_PIXEL();
    }
    tail4(c, co, x0, x1, np, fin, b, r, dst + i, acc + i, ds);
    p += np;
  }
#undef NEXT_PIXEL
}

/* Channels co..co+3 of a 1x1 tile's first and last call, pixels [p_lo, p_hi) (consecutive
 * in X), when every channel takes the fast requantisation: the 4x4 steps in one run, the
 * 1-3 pixels left in tail4. 0 (nothing done) otherwise. */
static __attribute__((noinline)) int run4(const ctx_t* c, uint32_t co, uint32_t p_lo, uint32_t p_hi,
                                          uint8_t* dst, uint32_t ds) {
  const bk8_conv_args_t* a = c->a;
  const geom_t* g = c->g;
  bk8_rq_t r[4];
  int32_t b[4];
  k4run_t t;
#pragma GCC unroll 1
  for (uint32_t j = 0; j < 4; ++j) {
    r[j] = bk8_rq_prep(a->q.m[co + j], a->q.n[co + j]);
    if (!r[j].fast) return 0;
    b[j] = a->bias ? a->bias[co + j] : 0;
  }
#pragma GCC unroll 1
  for (uint32_t j = 0; j < 16; ++j) t.c[j] = b[j / 4];
  const uint32_t steps = (p_hi - p_lo) / 4u;
  const uint8_t* x = c->x + (size_t)p_lo * g->cstep;
  if (steps) {
    t.x = x, t.w = c->w + (size_t)co * g->wco, t.n = g->n, t.adv = (int32_t)(3u * g->cstep);
    t.steps = steps, t.qp = r, t.lo = a->q.lo, t.hi = a->q.hi, t.dst = dst, t.dsb = (int32_t)ds;
    t.c4 = g->cstep;
    k4run(&t, c->u);
  }
  for (uint32_t p = p_lo + 4u * steps; p < p_hi;) {
    const uint32_t np = p + 2 <= p_hi ? 2u : 1u;
    const uint8_t* x0 = c->x + (size_t)p * g->cstep;
    tail4(c, co, x0, x0 + g->cstep, np, 1, b, r, dst + (p - p_lo), NULL, ds);
    p += np;
  }
  return 1;
}

/* Channels [co_lo, co_hi), pixels [p_lo, p_hi); (co, p) at (co - co_lo) * ds + p - p_lo. */
static __attribute__((noinline)) void compute(const ctx_t* c, uint32_t co_lo, uint32_t co_hi,
                                              uint32_t p_lo, uint32_t p_hi, uint32_t oy0, int fin,
                                              uint8_t* dst, int32_t* acc, uint32_t ds) {
  const bk8_conv_args_t* a = c->a;
  const geom_t* g = c->g;
  const uint32_t ow = c->ow, n = g->n, k = g->sub ? 1u : a->kh, full = a->cout & ~3u;
  for (uint32_t co = co_lo; co < co_hi;) {
    const size_t o = (size_t)(co - co_lo) * ds;
    if ((co & 3u) == 0 && co + 4 <= co_hi) {
      /* 1x1 without pooling: the pixels of the share are consecutive in X. */
      if (!(g->sub && fin && a->first && c->ow >= p_hi && run4(c, co, p_lo, p_hi, dst + o, ds)))
        compute4(c, co, p_lo, p_hi, oy0, fin, dst + o, acc + o, ds);
      co += 4;
      continue;
    }
    const int8_t* w = co < full ? c->w + (size_t)(co & ~3u) * g->wco + 4u * (co & 3u)
                                : c->w + (size_t)co * g->wco;
    const uint32_t wstep = co < full ? 16u : 4u;
    const int32_t b = a->bias ? a->bias[co] : 0;
    bk8_rq_t r = {0, 0, 0, 0};
    if (fin) r = bk8_rq_prep(a->q.m[co], a->q.n[co]);
    uint32_t oy = oy0, ox = p_lo - oy * ow;
    for (uint32_t p = p_lo; p < p_hi;) {
      const uint32_t np = p + 2 <= p_hi ? 2u : 1u;
      const uint8_t* x0 = pix(c, oy, ox);
      if (++ox == ow) ox = 0, ++oy;
      const uint8_t* x1 = x0;
      if (np == 2) {
        x1 = pix(c, oy, ox);
        if (++ox == ow) ox = 0, ++oy;
      }
      const size_t i = o + p - p_lo;
      int32_t s[2];
      for (uint32_t q = 0; q < np; ++q) s[q] = a->first ? b : acc[i + q];
      kstep_any(c->u, 1, (int)np, s, x0, x1, w, wstep, n, k, g->xadv);
      for (uint32_t q = 0; q < np; ++q) put(a, fin, &r, s[q], dst + i + q, acc + i + q);
      p += np;
    }
    ++co;
  }
}

typedef struct {
  uint32_t b, p, y;
} ppos_t;

/* Start of core id's share of the nb x hw (block, pixel) plane, block-major. */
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

static void split_co(uint32_t cout, int id, int nc, uint32_t* lo, uint32_t* hi) {
  if (cout / 4u >= (uint32_t)nc) {
    bk_split((cout + 3u) / 4u, id, nc, lo, hi);
    *lo *= 4u;
    *hi = *hi * 4u < cout ? *hi * 4u : cout;
  } else {
    bk_split(cout, id, nc, lo, hi);
  }
}

void bk8__hwc_run(const bk8_conv_args_t* a, int id, int nc) {
  geom_t g;
  geom(a, &g);
  uint8_t* x = (uint8_t*)a->scratch;
  int8_t* wbuf = (int8_t*)(x + g.x_bytes);
  const int8_t* w = a->w_packed ? a->w : wbuf;
  if (id < nc) {
    relayout_x(a, &g, x, id, nc);
    if (!a->w_packed) relayout_w(a, &g, a->w, wbuf, id, nc);
  }
  rt_team_barrier();
  if (id >= nc) return;
  const uint32_t hw = (uint32_t)a->out_h * a->out_w;
  ctx_t c = {a, &g, x, w, g.sub && !a->pool_k ? hw : a->out_w, a->in_unsigned};
  uint8_t* out = (uint8_t*)a->out;
  int32_t* acc = a->acc;
  static int32_t dummy_acc[1];
  static uint8_t dummy_out[1];
  const int fin = a->last;
  const uint32_t nb = (a->cout + 3u) / 4u, nbq = nb / (uint32_t)nc;
  if (!a->pool_k && a->scheme == BK_SCHEME_FEATURE && nbq * (uint32_t)nc == nb) {
    const uint32_t c_lo = 4u * nbq * (uint32_t)id;
    const uint32_t c_hi = c_lo + 4u * nbq < a->cout ? c_lo + 4u * nbq : a->cout;
    if (c_lo >= c_hi) return;
    const size_t off = (size_t)c_lo * hw;
    compute(&c, c_lo, c_hi, 0, hw, 0, fin, out + off, acc ? acc + off : dummy_acc, hw);
    return;
  }
  if (!a->pool_k) {
    const ppos_t lo = spatial_bound(nb, hw, c.ow, id, nc);
    const ppos_t hi = spatial_bound(nb, hw, c.ow, id + 1, nc);
    for (uint32_t b = lo.b; b < hi.b || (b == hi.b && hi.p);) {
      const uint32_t p_lo = b == lo.b ? lo.p : 0u, p_hi = b == hi.b ? hi.p : hw;
      uint32_t be = b + 1u;
      if (p_lo == 0 && p_hi == hw) be = hi.b;
      const uint32_t co = 4u * b, ce = 4u * be < a->cout ? 4u * be : a->cout;
      const size_t off = (size_t)co * hw + p_lo;
      if (p_lo < p_hi)
        compute(&c, co, ce, p_lo, p_hi, b == lo.b ? lo.y : 0u, fin, out + off,
                acc ? acc + off : dummy_acc, hw);
      b = be;
    }
    return;
  }
  /* Fused pooling: the int32 sums of a chunk's conv rows, max-pooled, then requantised. */
  const uint32_t pk = a->pool_k, ps = a->pool_stride, ow = a->out_w;
  const uint32_t ph = bk8__pooled(a->out_h, pk, ps), pw = bk8__pooled(ow, pk, ps);
  int32_t* buf = (int32_t*)(x + g.x_bytes + (a->w_packed ? 0u : g.w_bytes)) +
                 (size_t)id * POOL_CO * pk * pool_chunk_w(a);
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
      const uint32_t x0 = q0 * ps, cw = (q1 - 1u) * ps + pk - x0;
      for (uint32_t j = 0; j < pk; ++j) {
        const uint32_t y = r * ps + j;
        compute(&c, co, ce, y * ow + x0, y * ow + x0 + cw, y, 0, dummy_out, buf + j * cw, pk * cw);
      }
      for (uint32_t j = co; j < ce; ++j) {
        const int32_t* rows = buf + (size_t)(j - co) * pk * cw;
        const bk8_rq_t rq = bk8_rq_prep(a->q.m[j], a->q.n[j]);
        uint8_t* o = out + ((size_t)j * ph + r) * pw + q0;
        for (uint32_t px = 0; px < q1 - q0; ++px) {
          int32_t m = rows[px * ps];
          for (uint32_t ky = 0; ky < pk; ++ky)
            for (uint32_t kx = 0; kx < pk; ++kx) m = bk_max(m, rows[ky * cw + px * ps + kx]);
          o[px] = (uint8_t)bk8_rq(&rq, m, a->q.lo, a->q.hi);
        }
      }
    }
  }
}
