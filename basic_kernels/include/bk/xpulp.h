/*
 * Xpulp v2 intrinsics, in one place. On GAP8 (__riscv) each is one instruction written
 * with .insn (the stock compiler does not know Xpulp; encodings in docs/kernels.md and the
 * design notes); on the host each is plain C with the same result, so that the kernels run
 * the same algorithm, bit for bit, on both.
 *
 * A "v2" is a 32-bit word holding two int16: the element at the lower address in the low
 * half, as a little-endian load gives it.
 */
#ifndef BK_XPULP_H
#define BK_XPULP_H

#include <stdint.h>

typedef uint32_t bk_v2_t;

#ifdef __riscv

/* acc + a.lo * b.lo + a.hi * b.hi (pv.sdotsp.h) */
static inline int32_t bk_sdotsp2(int32_t acc, bk_v2_t a, bk_v2_t b) {
  __asm__(".insn r 0x57, 0, 0x5C, %0, %1, %2" : "+r"(acc) : "r"(a), "r"(b));
  return acc;
}
/* A "v4" holds four bytes, the one at the lower address in the low byte.
 * acc + sum of the four s8(a) * s8(b) (pv.sdotsp.b) */
static inline int32_t bk_sdot4(int32_t acc, uint32_t a, uint32_t b) {
  __asm__(".insn r 0x57, 1, 0x5C, %0, %1, %2" : "+r"(acc) : "r"(a), "r"(b));
  return acc;
}
/* acc + sum of the four u8(a) * s8(b) (pv.sdotusp.b) */
static inline int32_t bk_sdotu4(int32_t acc, uint32_t a, uint32_t b) {
  __asm__(".insn r 0x57, 1, 0x54, %0, %1, %2" : "+r"(acc) : "r"(a), "r"(b));
  return acc;
}
/* An R-type instruction r = op(a, b) as a function: INSN is ".insn r opcode, funct3, funct7". */
#define BK_XPULP_RR(name, rtype, atype, btype, insn)         \
  static inline rtype name(atype a, btype b) {               \
    rtype r;                                                 \
    __asm__(insn ", %0, %1, %2" : "=r"(r) : "r"(a), "r"(b)); \
    return r;                                                \
  }
/* a.lo * b.lo + a.hi * b.hi (pv.dotsp.h) */
BK_XPULP_RR(bk_dotsp2, int32_t, bk_v2_t, bk_v2_t, ".insn r 0x57, 0, 0x4C")
/* {a.lo in the high half, b.lo in the low half} (pv.pack.h) */
BK_XPULP_RR(bk_pack2, bk_v2_t, bk_v2_t, bk_v2_t, ".insn r 0x57, 0, 0x68")
/* Halfword-wise signed max (pv.max.h). */
BK_XPULP_RR(bk_max2, bk_v2_t, bk_v2_t, bk_v2_t, ".insn r 0x57, 0, 0x18")
/* Signed max (p.max). */
BK_XPULP_RR(bk_max, int32_t, int32_t, int32_t, ".insn r 0x33, 6, 0x02")
/* Signed min (p.min). */
BK_XPULP_RR(bk_min, int32_t, int32_t, int32_t, ".insn r 0x33, 4, 0x02")
/* a clipped to [-(b+1), b] with b = 2^k - 1 in a register (p.clipr). */
BK_XPULP_RR(bk_clipr, int32_t, int32_t, int32_t, ".insn r 0x33, 5, 0x0A")
#undef BK_XPULP_RR
/* Clip to [-2^(n-1), 2^(n-1) - 1] (p.clip), n a compile-time constant 1..31. */
#define BK_CLIP(x, n)                                                                              \
  __extension__({                                                                                  \
    int32_t bk_clip_r_;                                                                            \
    __asm__(".insn i 0x33, 1, %0, %1, 0x140 | %2" : "=r"(bk_clip_r_) : "r"((int32_t)(x)), "i"(n)); \
    bk_clip_r_;                                                                                    \
  })

#else /* host */

static inline int32_t bk_sdotsp2(int32_t acc, bk_v2_t a, bk_v2_t b) {
  uint32_t p0 = (uint32_t)((int32_t)(int16_t)(a & 0xFFFF) * (int16_t)(b & 0xFFFF));
  uint32_t p1 = (uint32_t)((int32_t)(int16_t)(a >> 16) * (int16_t)(b >> 16));
  return (int32_t)((uint32_t)acc + p0 + p1);
}
static inline int32_t bk_dotsp2(bk_v2_t a, bk_v2_t b) {
  return bk_sdotsp2(0, a, b);
}
static inline bk_v2_t bk_pack2(bk_v2_t hi, bk_v2_t lo) {
  return (hi << 16) | (lo & 0xFFFF);
}
static inline bk_v2_t bk_max2(bk_v2_t a, bk_v2_t b) {
  int16_t al = (int16_t)(a & 0xFFFF), ah = (int16_t)(a >> 16);
  int16_t bl = (int16_t)(b & 0xFFFF), bh = (int16_t)(b >> 16);
  uint32_t lo = (uint16_t)(al > bl ? al : bl), hi = (uint16_t)(ah > bh ? ah : bh);
  return (hi << 16) | lo;
}
static inline int32_t bk_max(int32_t a, int32_t b) {
  return a > b ? a : b;
}
static inline int32_t bk_min(int32_t a, int32_t b) {
  return a < b ? a : b;
}
static inline int32_t bk_sdot4(int32_t acc, uint32_t a, uint32_t b) {
  uint32_t s = (uint32_t)acc;
  for (int i = 0; i < 4; ++i)
    s += (uint32_t)((int32_t)(int8_t)(a >> (8 * i)) * (int8_t)(b >> (8 * i)));
  return (int32_t)s;
}
static inline int32_t bk_sdotu4(int32_t acc, uint32_t a, uint32_t b) {
  uint32_t s = (uint32_t)acc;
  for (int i = 0; i < 4; ++i)
    s += (uint32_t)((int32_t)(uint8_t)(a >> (8 * i)) * (int8_t)(b >> (8 * i)));
  return (int32_t)s;
}
static inline int32_t bk_clip_c(int32_t x, int n) {
  int32_t hi = (int32_t)((1u << (n - 1)) - 1u), lo = -hi - 1;
  return x < lo ? lo : (x > hi ? hi : x);
}
#define BK_CLIP(x, n) bk_clip_c((int32_t)(x), (n))
static inline int32_t bk_clipr(int32_t x, int32_t b) {
  return x < -b - 1 ? -b - 1 : (x > b ? b : x);
}

#endif

/* Two int16 at p (4-byte aligned) as one v2; a plain word load. */
static inline bk_v2_t bk_ld2(const int16_t* p) {
  bk_v2_t v;
  __builtin_memcpy(&v, __builtin_assume_aligned(p, 4), sizeof v);
  return v;
}
static inline void bk_st2(int16_t* p, bk_v2_t v) {
  __builtin_memcpy(__builtin_assume_aligned(p, 4), &v, sizeof v);
}
/* Four bytes at p (4-byte aligned) as one word. */
static inline uint32_t bk_ld4(const void* p) {
  uint32_t v;
  __builtin_memcpy(&v, __builtin_assume_aligned(p, 4), sizeof v);
  return v;
}
static inline void bk_st4(void* p, uint32_t v) {
  __builtin_memcpy(__builtin_assume_aligned(p, 4), &v, sizeof v);
}

#endif /* BK_XPULP_H */
