/* Element-wise kernels: ReLU, saturating add, add + ReLU. In place is allowed. */
#include <stddef.h>

#include "bk_internal.h"

int bk_relu_check(const bk_eltwise_args_t* a) {
  if (!a || !a->in || !a->out) return BK_ERR_NULL;
  if (a->n == 0) return BK_ERR_SHAPE;
  return BK_OK;
}

int bk_add_check(const bk_eltwise_args_t* a) {
  if (!a || !a->in || !a->in2 || !a->out) return BK_ERR_NULL;
  if (a->n == 0) return BK_ERR_SHAPE;
  return BK_OK;
}

/* This core's elements [lo, hi): the split is over pairs so that, with word-aligned
 * buffers, every core's part starts on a word (the SIMD loops below). */
static void split_pairs(uint32_t n, uint32_t* lo, uint32_t* hi) {
  bk_split((n + 1u) / 2u, rt_core_id(), rt_nb_cores(), lo, hi);
  *lo = *lo * 2u > n ? n : *lo * 2u; /* the last pair may be a single element */
  *hi = *hi * 2u > n ? n : *hi * 2u;
}

#ifdef __riscv
static int aligned(const void* p) {
  return ((uintptr_t)p & 3u) == 0;
}
#endif

void bk__relu_span(const int16_t* in, int16_t* out, uint32_t n) {
  uint32_t i = 0;
#ifdef __riscv
  /* Both on the same half of a word: one element first puts both on a word. */
  if (n && (((uintptr_t)in ^ (uintptr_t)out) & 3u) == 0 && ((uintptr_t)in & 2u))
    out[0] = in[0] < 0 ? 0 : in[0], i = 1;
  const uint32_t quads = (n - i) / 4u;
  if (quads && aligned(in + i) && aligned(out + i)) {
    /* 2 p.lw, 2 pv.max.sci.h (x, 0), 2 p.sw: 1.5 instructions per element, no stall. */
    const int16_t* s = in + i;
    int16_t* d = out + i;
    __asm__ volatile(
        ".balign 4\n.option push\n.option norvc\n"
        ".insn i 0x7b, 4, x0, %[n], 12\n" /* lp.setup L0, quads: 6 instructions */
        ".insn i 0x0b, 2, t0, %[s], 4\n"  /* p.lw t0, 4(s!) */
        ".insn i 0x0b, 2, t1, %[s], 4\n"
        ".insn i 0x57, 6, t0, t0, 0x300\n" /* pv.max.sci.h t0, t0, 0 */
        ".insn i 0x57, 6, t1, t1, 0x300\n"
        ".insn s 0x2b, 2, t0, 4(%[d])\n" /* p.sw t0, 4(d!) */
        ".insn s 0x2b, 2, t1, 4(%[d])\n"
        ".option pop\n"
        : [s] "+r"(s), [d] "+r"(d)
        : [n] "r"(quads)
        : "t0", "t1", "memory");
    i += 4u * quads;
  }
#endif
  for (; i < n; ++i) out[i] = in[i] < 0 ? 0 : in[i];
}

void bk_relu_q16(void* args) {
  const bk_eltwise_args_t* a = (const bk_eltwise_args_t*)args;
  uint32_t lo, hi;
  split_pairs(a->n, &lo, &hi);
  bk__relu_span(a->in + lo, a->out + lo, hi - lo);
}

void bk_add_q16(void* args) {
  const bk_eltwise_args_t* a = (const bk_eltwise_args_t*)args;
  uint32_t lo, hi;
  split_pairs(a->n, &lo, &hi);
  const int32_t floor_v = a->relu ? 0 : -32768;
  uint32_t i = lo;
#ifdef __riscv
  const uint32_t pairs = (hi - lo) / 2u;
  if (pairs) {
    /* Per pair: 4 p.lh, 2 add, 2 p.clip 16, 2 p.max (the floor), 2 p.sh: 6 instructions
     * an element (no saturating SIMD add in Xpulp v2). */
    const int16_t* s0 = a->in + lo;
    const int16_t* s1 = a->in2 + lo;
    int16_t* d = a->out + lo;
    __asm__ volatile(
        ".balign 4\n.option push\n.option norvc\n"
        ".insn i 0x7b, 4, x0, %[n], 24\n" /* lp.setup L0, pairs: 12 instructions */
        ".insn i 0x0b, 1, t0, %[a], 2\n"  /* p.lh t0, 2(a!) */
        ".insn i 0x0b, 1, t1, %[b], 2\n"
        ".insn i 0x0b, 1, t2, %[a], 2\n"
        ".insn i 0x0b, 1, t3, %[b], 2\n"
        "add t0, t0, t1\n"
        "add t2, t2, t3\n"
        ".insn i 0x33, 1, t0, t0, 0x150\n" /* p.clip t0, 16 */
        ".insn i 0x33, 1, t2, t2, 0x150\n"
        ".insn r 0x33, 6, 0x02, t0, t0, %[f]\n" /* p.max t0, floor */
        ".insn r 0x33, 6, 0x02, t2, t2, %[f]\n"
        ".insn s 0x2b, 1, t0, 2(%[d])\n" /* p.sh t0, 2(d!) */
        ".insn s 0x2b, 1, t2, 2(%[d])\n"
        ".option pop\n"
        : [a] "+r"(s0), [b] "+r"(s1), [d] "+r"(d)
        : [n] "r"(pairs), [f] "r"(floor_v)
        : "t0", "t1", "t2", "t3", "memory");
    i += 2u * pairs;
  }
#endif
  for (; i < hi; ++i) {
    int32_t v = bk_sat16((int32_t)a->in[i] + a->in2[i]);
    a->out[i] = (int16_t)(v < floor_v ? floor_v : v);
  }
}
