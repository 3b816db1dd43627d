/*
 * The int8 first layer's V view (5x5/2 + pool 2x2/2, one input channel; part of the ROW
 * path of conv8_row.c): besides the padded rows X of the tile, V[oy][c] = X[2oy .. 2oy+3][c],
 * the 4 rows of a column in one word, so a window is 5 V words (rows 0-3, one weight word
 * per column) and 2 words of row 4 (the offset-0 / offset-2 weight sets of the row path):
 * 7 dot products per 25 MAC instead of 10. A block of 8 conv columns x 2 conv rows (4 pooled
 * outputs) is one iteration of a hardware loop over a pooled row, written by
 * tools/gen_c1v8.py (conv_c1v8_gap8.h in the build tree): 9 weight words in registers, per
 * conv row 19 V words and 5 row words streamed for 56 dot products, then pooled, biased,
 * requantised (mulh), clamped and stored in registers. V is built by the team from X.
 */
#include <stddef.h>

#include "conv8_internal.h"

int bk8__c1v_applies(const bk8_conv_args_t* a) {
  return !a->depthwise && a->cin == 1 && a->kh == 5 && a->kw == 5 && a->stride_h == 2 &&
         a->stride_w == 2 && a->pool_k == 2 && a->pool_stride == 2;
}

uint32_t bk8__c1v_words(const bk8_conv_args_t* a) {
  /* A block reads 19 V words from 16m; the last (partial) block is computed whole. */
  return 16u * ((bk8__pooled(a->out_w, 2, 2) + 3u) / 4u) + 4u;
}

void bk8__c1v_relayout(const uint8_t* x, uint32_t wpe, uint32_t* v, uint32_t vw, uint32_t rows,
                       int id, int nc) {
  uint32_t lo, hi;
  bk_split(rows, id, nc, &lo, &hi);
  const uint32_t nw = vw < wpe ? vw : wpe;
  for (uint32_t oy = lo; oy < hi; ++oy) {
    const uint8_t* r = x + (size_t)2u * oy * wpe;
    const uint8_t* const s[4] = {r, r + wpe, r + 2u * wpe, r + 3u * wpe};
    uint32_t* d = v + (size_t)oy * vw;
    bk8__pack4((uint8_t*)d, s, nw, 4, 1);
    for (uint32_t c = nw; c < vw; ++c) d[c] = 0;
  }
}

/* One pooled row of the V view: nblk blocks of 4 pooled outputs (8 conv columns x 2 conv
 * rows), requantised (rq fast) into dst. */
typedef struct {
  const uint32_t* v0; /* V row of conv row 0, at the block */
  const uint32_t* v1;
  const uint8_t* h0; /* X row 2oy + 4 of conv row 0, at the block */
  const uint8_t* h1;
  const uint8_t* w; /* the channel's packed weights */
  uint8_t* dst;
  uint32_t nblk;
  int32_t bias, m, rnd, sh, lo, hi;
} c1v_t;

#ifdef __riscv
#include "conv_c1v8_gap8.h"
#define C1V8_STR2(x) #x
#define C1V8_STR(x) C1V8_STR2(x)
#define C1V8_BODY(DOTF)                 \
  register c1v_t* a0 __asm__("a0") = t; \
  __asm__ volatile(                                                                              \
      "addi sp, sp, -16\n sw a0, 12(sp)\n sw tp, 8(sp)\n"                                        \
      "lw a1, 16(a0)\n"                                                                          \
      "lw s0, 160(a1)\n lw s1, 164(a1)\n lw s2, 168(a1)\n lw s3, 172(a1)\n lw s4, 176(a1)\n"     \
      "lw s5, 32(a1)\n lw s6, 36(a1)\n lw s7, 112(a1)\n lw s8, 116(a1)\n"                        \
      "lw t4, 0(a0)\n lw t5, 4(a0)\n lw t6, 8(a0)\n lw ra, 12(a0)\n lw tp, 20(a0)\n"             \
      "lw t0, 24(a0)\n"                                                                          \
      ".balign 4\n.option push\n.option norvc\n"                                                 \
      ".insn i 0x7b, 4, x0, t0, 2 * " C1V8_STR(C1V8_N) "\n" /* lp.setup L0, nblk */             \
      C1V8_LOOP(DOTF)                                                                            \
      ".option pop\n"                                                                            \
      "lw tp, 8(sp)\n addi sp, sp, 16\n"                                                         \
      : "+r"(a0)                                                                                 \
      :                                                                                          \
      : "ra", "t0", "t1", "t2", "t3", "t4", "t5", "t6", "s0", "s1", "s2", "s3", "s4", "s5", "s6", \
        "s7", "s8", "s9", "s10", "s11", "a1", "a2", "a3", "a4", "a5", "a6", "a7", "memory");
static __attribute__((noinline)) void c1v_row(c1v_t* t, int u) {
  if (u) {
    C1V8_BODY("0x54")
  } else {
    C1V8_BODY("0x5C")
  }
}
#else
static void c1v_row(c1v_t* t, int u) {
  const uint8_t* w = t->w;
  const uint32_t e0 = bk_ld4(w + 32), e1 = bk_ld4(w + 36), o0 = bk_ld4(w + 112),
                 o1 = bk_ld4(w + 116);
  for (uint32_t b = 0; b < t->nblk; ++b) {
    int32_t m[4] = {INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN};
    for (int r = 0; r < 2; ++r) {
      const uint32_t* v = (r ? t->v1 : t->v0) + 16u * b;
      const uint8_t* h = (r ? t->h1 : t->h0) + 16u * b;
      int32_t s[8];
      for (int j = 0; j < 8; ++j) {
        s[j] = 0;
        for (int k = 0; k < 5; ++k)
          s[j] = bk8_dot4(u, s[j], v[2 * j + k], bk_ld4(w + BK8_C1V_WOFF + 4 * k));
      }
      for (int q = 0; q < 4; ++q) {
        const uint32_t q0 = bk_ld4(h + 4 * q), q1 = bk_ld4(h + 4 * q + 4);
        s[2 * q] = bk8_dot4(u, bk8_dot4(u, s[2 * q], q0, e0), q1, e1);
        s[2 * q + 1] = bk8_dot4(u, bk8_dot4(u, s[2 * q + 1], q0, o0), q1, o1);
      }
      for (int q = 0; q < 4; ++q) {
        const int32_t pm = bk_max(s[2 * q], s[2 * q + 1]);
        m[q] = bk_max(m[q], pm);
      }
    }
    for (int q = 0; q < 4; ++q) {
      const int32_t v = (bk8_mulh(bk_wadd(m[q], t->bias), t->m) + t->rnd) >> t->sh;
      *t->dst++ = (uint8_t)bk_min(bk_max(v, t->lo), t->hi);
    }
  }
}
#endif

void bk8__c1v_pool_row(const uint32_t* v, uint32_t vw, const uint8_t* x, uint32_t wpe,
                       const uint8_t* w, uint32_t r, int32_t b, const bk8_rq_t* rq, int32_t lo,
                       int32_t hi, int u, uint8_t* o, uint32_t pw, int spill) {
  /* spill: the up to 3 bytes after o[pw) are the caller's to overwrite later, so the last
   * block may store all of its outputs. */
  const uint32_t full = spill ? (pw + 3u) / 4u : pw / 4u;
  c1v_t t = {v + (size_t)2u * r * vw,
             v + (size_t)(2u * r + 1u) * vw,
             x + (size_t)(4u * r + 4u) * wpe,
             x + (size_t)(4u * r + 6u) * wpe,
             w,
             o,
             full,
             b,
             rq->m,
             rq->rnd,
             rq->sh,
             lo,
             hi};
  if (full) c1v_row(&t, u);
  if (4u * full < pw) {
    /* The last partial block whole (V and X rows have the slack), its extra outputs dropped. */
    uint8_t ob[4];
    c1v_t tl = t;
    tl.v0 = t.v0 + 16u * full, tl.v1 = t.v1 + 16u * full;
    tl.h0 = t.h0 + 16u * full, tl.h1 = t.h1 + 16u * full;
    tl.dst = ob, tl.nblk = 1;
    c1v_row(&tl, u);
    for (uint32_t q = 4u * full; q < pw; ++q) o[q] = ob[q & 3u];
  }
}
