/*
 * per_input_channel-mode 1x1 convolution, straight from the input tile (no re-layout, no
 * scratch). Each product is followed by the mode's rounding and saturation, so SIMD dot
 * products would only waste a lane: the inner step is, per input channel, 4 pixel loads,
 * 2 weight loads, 8 p.mac and the 2-instruction state update of conv_chw2.c (p.clipr,
 * p.insertr) on 8 values (2 output channels x 4 pixels, anywhere in the tile), in a hardware
 * loop over the input channels with post-increment loads: 30 cycles for 8 MAC. The state
 * update bounds the mode at 0.33 MAC/cycle for 1x1 (3 instructions per MAC at best).
 */
#include <stddef.h>

#include "bk/xpulp.h"
#include "conv_internal.h"

typedef struct {
  int32_t bound, nmask, rnd; /* 2^(15+N) - 1, ~(2^N - 1), 2^(N-1) */
  int32_t plane;             /* bytes between input channels */
  int32_t ins;               /* p.insertr control: N bits at bit 0, (N - 1) << 5 */
} consts_t;

/* Arguments of k2x4, read by its asm through one pointer (GCC allows only 30 operands). */
typedef struct {
  const int16_t* x[4]; /* first input element of each pixel */
  const int16_t* w[2]; /* first weight of each channel */
  uint32_t cin;
  consts_t c;
  int32_t t[8]; /* t[4*ch + j]: state of channel ch, pixel j */
} k2x4_t;
#ifdef __riscv
/* The asm below reads the fields at fixed offsets. */
typedef char k2x4_layout_ok[(offsetof(k2x4_t, c) == 28 && offsetof(k2x4_t, t) == 48) ? 1 : -1];
#endif

/* For every input channel: t += x_j * w_ch, then the state update. */
static void k2x4(k2x4_t* k) {
#ifdef __riscv
  register k2x4_t* a0 __asm__("a0") = k;
#define UPD(v) ".insn r 0x33, 5, 0x0A, " v ", " v ", s9\n.insn r 0x33, 2, 0x40, " v ", s11, s10\n"
  __asm__ volatile(
      "addi sp, sp, -16\n"
      "sw a0, 12(sp)\n"
      "lw a1, 0(a0)\n lw a2, 4(a0)\n lw a3, 8(a0)\n lw a4, 12(a0)\n"
      "lw a5, 16(a0)\n lw a6, 20(a0)\n lw a7, 24(a0)\n"
      "lw s9, 28(a0)\n lw s10, 44(a0)\n lw s11, 36(a0)\n lw s8, 40(a0)\n"
      "lw s0, 48(a0)\n lw s1, 52(a0)\n lw s2, 56(a0)\n lw s3, 60(a0)\n"
      "lw s4, 64(a0)\n lw s5, 68(a0)\n lw s6, 72(a0)\n lw s7, 76(a0)\n"
      ".balign 4\n.option push\n.option norvc\n"
      ".insn i 0x7b, 4, x0, a7, 60\n"         /* lp.setup L0, cin: 30 instructions */
      ".insn r 0x0b, 7, 0x08, t0, a1, s8\n" /* p.lh t0, plane(x0!) */
      ".insn r 0x0b, 7, 0x08, t1, a2, s8\n"
      ".insn r 0x0b, 7, 0x08, t2, a3, s8\n"
      ".insn r 0x0b, 7, 0x08, t3, a4, s8\n"
      ".insn i 0x0b, 1, t4, a5, 2\n" /* p.lh t4, 2(wa!) */
      ".insn i 0x0b, 1, t5, a6, 2\n"
      ".insn r 0x33, 0, 0x21, s0, t0, t4\n" /* p.mac */
      ".insn r 0x33, 0, 0x21, s1, t1, t4\n"
      ".insn r 0x33, 0, 0x21, s2, t2, t4\n"
      ".insn r 0x33, 0, 0x21, s3, t3, t4\n"
      ".insn r 0x33, 0, 0x21, s4, t0, t5\n"
      ".insn r 0x33, 0, 0x21, s5, t1, t5\n"
      ".insn r 0x33, 0, 0x21, s6, t2, t5\n"
      ".insn r 0x33, 0, 0x21, s7, t3, t5\n" UPD("s0") UPD("s1") UPD("s2") UPD("s3") UPD("s4")
          UPD("s5") UPD("s6") UPD("s7") ".option pop\n"
      "lw a0, 12(sp)\n"
      "addi sp, sp, 16\n"
      "sw s0, 48(a0)\n sw s1, 52(a0)\n sw s2, 56(a0)\n sw s3, 60(a0)\n"
      "sw s4, 64(a0)\n sw s5, 68(a0)\n sw s6, 72(a0)\n sw s7, 76(a0)\n"
      : "+r"(a0)
      :
      : "t0", "t1", "t2", "t3", "t4", "t5", "s0", "s1", "s2", "s3", "s4", "s5", "s6", "s7", "s8",
        "s9", "s10", "s11", "a1", "a2", "a3", "a4", "a5", "a6", "a7", "memory");
#undef UPD
#else
  const uint32_t pl = (uint32_t)k->c.plane / 2u;
  for (uint32_t ci = 0; ci < k->cin; ++ci)
    for (uint32_t ch = 0; ch < 2; ++ch) {
      const int32_t w = k->w[ch][ci];
      for (uint32_t j = 0; j < 4; ++j) {
        int32_t v = bk_wadd(k->t[4 * ch + j], bk_wmul(k->x[j][ci * pl], w));
        k->t[4 * ch + j] = (bk_clipr(v, k->c.bound) & k->c.nmask) | k->c.rnd;
      }
    }
#endif
}

/* One pixel, two channels (the tail of a pixel range); plain C. */
static void k2x1(int32_t t[2], const int16_t* x, const int16_t* wa, const int16_t* wb, uint32_t cin,
                 const consts_t* c) {
  const uint32_t pl = (uint32_t)c->plane / 2u;
  int32_t v0 = t[0], v1 = t[1];
  for (uint32_t ci = 0; ci < cin; ++ci, x += pl) {
    const int32_t xv = *x;
    v0 = (bk_clipr(bk_wadd(v0, bk_wmul(xv, wa[ci])), c->bound) & c->nmask) | c->rnd;
    v1 = (bk_clipr(bk_wadd(v1, bk_wmul(xv, wb[ci])), c->bound) & c->nmask) | c->rnd;
  }
  t[0] = v0, t[1] = v1;
}

/* Channels co and co + 1 (co + 1 < cout, else co alone), pixels [p_lo, p_hi). */
static void compute(const bk_conv_args_t* a, const consts_t* c, uint32_t co, uint32_t p_lo,
                    uint32_t p_hi) {
  const uint32_t ow = a->out_w, hw = (uint32_t)a->out_h * ow, n = a->shift;
  const int two = co + 1 < a->cout;
  const int16_t* wa = a->w + (size_t)co * a->cin;
  const int16_t* wb = two ? wa + a->cin : wa; /* one channel: computed twice, kept once */
  int16_t* d0 = a->out + (size_t)co * hw;
  int16_t* d1 = two ? d0 + hw : d0;
  const int32_t b0 = a->bias ? a->bias[co] : 0, b1 = a->bias && two ? a->bias[co + 1] : b0;
  const int floor_v = a->last && a->relu ? 0 : -32768;
  uint32_t oy = p_lo / ow, ox = p_lo - oy * ow;
  k2x4_t k;
  k.w[0] = wa, k.w[1] = wb;
  k.cin = a->cin;
  k.c = *c;
  for (uint32_t p = p_lo; p < p_hi;) {
    const uint32_t np = p + 4 <= p_hi ? 4u : 1u;
    for (uint32_t j = 0; j < np; ++j) {
      k.x[j] = a->in + ((size_t)oy * a->in_w + ox) * a->stride;
      k.t[j] = bk_wshl(a->first ? b0 : d0[p + j], (int)n) | c->rnd;
      k.t[4 + j] = bk_wshl(a->first ? b1 : d1[p + j], (int)n) | c->rnd;
      if (++ox == ow) ox = 0, ++oy;
    }
    if (np == 4) {
      k2x4(&k);
    } else {
      int32_t u[2] = {k.t[0], k.t[4]};
      k2x1(u, k.x[0], wa, wb, a->cin, c);
      k.t[0] = u[0], k.t[4] = u[1];
    }
    for (uint32_t j = 0; j < np; ++j) {
      d1[p + j] = (int16_t)bk_max(k.t[4 + j] >> n, floor_v);
      d0[p + j] = (int16_t)bk_max(k.t[j] >> n, floor_v);
    }
    p += np;
  }
}

void bk__p1x1_run(const bk_conv_args_t* a, int id, int nc) {
  if (id >= nc) return;
  const consts_t c = {(int32_t)((1u << (15u + a->shift)) - 1u), (int32_t) ~((1u << a->shift) - 1u),
                      a->shift ? (int32_t)1 << (a->shift - 1) : 0,
                      (int32_t)((uint32_t)a->in_h * a->in_w * 2u), (int32_t)((a->shift - 1u) << 5)};
  const uint32_t hw = (uint32_t)a->out_h * a->out_w, pairs = (a->cout + 1u) / 2u;
  if (a->scheme == BK_SCHEME_FEATURE) {
    uint32_t c_lo, c_hi;
    bk_split(pairs, id, nc, &c_lo, &c_hi);
    for (uint32_t q = c_lo; q < c_hi; ++q) compute(a, &c, 2u * q, 0, hw);
    return;
  }
  /* Spatial: units of (channel pair, 4 pixels) over the cores, so that a small tile still
   * gives every core whole 2x4 steps and the same count to within one. */
  const uint32_t quads = (hw + 3u) / 4u;
  uint32_t u_lo, u_hi;
  bk_split(pairs * quads, id, nc, &u_lo, &u_hi);
  while (u_lo < u_hi) {
    const uint32_t q = u_lo / quads, k0 = u_lo - q * quads;
    const uint32_t k1 = u_hi - q * quads < quads ? u_hi - q * quads : quads;
    compute(a, &c, 2u * q, 4u * k0, 4u * k1 < hw ? 4u * k1 : hw);
    u_lo += k1 - k0;
  }
}
