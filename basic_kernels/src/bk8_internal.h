/* Helpers of the int8 kernels; not part of the public API. */
#ifndef BK8_INTERNAL_H
#define BK8_INTERNAL_H

#include <stdint.h>

#include "bk/bk8.h"
#include "bk/xpulp.h"
#include "bk_internal.h"

/* clamp(rshift_round(p, n), lo, hi) for a 64-bit product p: the definition. */
static inline int32_t bk8_round_clamp64(int64_t p, int n, int32_t lo, int32_t hi) {
  if (n > 0) p = (p + ((int64_t)1 << (n - 1))) >> n;
  return p < lo ? lo : (p > hi ? hi : (int32_t)p);
}

/* One channel's requantisation, prepared once: for n >= 33 the rounding term lies in the
 * high word of the product, so out = (mulh(acc, m) + 2^(n-33)) >> (n-32) exactly (the low
 * word only adds a fraction below one to the floored quotient): one mulh, add, shift. */
typedef struct {
  int32_t m, rnd, sh; /* fast: sh = n - 32 >= 1, rnd = 2^(n-33); else sh = n, rnd unused */
  int32_t fast;
} bk8_rq_t;

static inline bk8_rq_t bk8_rq_prep(int32_t m, int n) {
  bk8_rq_t r;
  r.m = m;
  r.fast = n >= 33;
  r.sh = r.fast ? n - 32 : n;
  r.rnd = r.fast ? (int32_t)1 << (n - 33) : 0;
  return r;
}

static inline int32_t bk8_mulh(int32_t a, int32_t b) {
  return (int32_t)(((int64_t)a * b) >> 32);
}

static inline int32_t bk8_rq(const bk8_rq_t* r, int32_t acc, int32_t lo, int32_t hi) {
  if (r->fast) return bk_min(bk_max((bk8_mulh(acc, r->m) + r->rnd) >> r->sh, lo), hi);
  return bk8_round_clamp64((int64_t)acc * r->m, r->sh, lo, hi);
}

/* acc + the 4-way dot product of pixel word x (uint8 when u, else int8) and weight word w. */
static inline __attribute__((always_inline)) int32_t bk8_dot4(int u, int32_t acc, uint32_t x,
                                                              uint32_t w) {
  return u ? bk_sdotu4(acc, x, w) : bk_sdot4(acc, x, w);
}

/* Element i of an int8 or uint8 buffer. */
static inline int32_t bk8_ld(const void* p, uint32_t i, int is_unsigned) {
  return is_unsigned ? (int32_t)((const uint8_t*)p)[i] : (int32_t)((const int8_t*)p)[i];
}

/* The requantisation parameters are valid: m >= 0, n <= 62, [lo, hi] in int8 or uint8. */
static inline int bk8_requant_ok(const bk8_requant_t* q, uint32_t channels) {
  if (!q->m || !q->n) return 0;
  if (q->lo > q->hi || q->lo < -128 || q->hi > 255 || (q->lo < 0 && q->hi > 127)) return 0;
  for (uint32_t c = 0; c < channels; ++c)
    if (q->m[c] < 0 || q->n[c] > 62) return 0;
  return 1;
}

static inline int bk8_clamp_ok(int32_t lo, int32_t hi) {
  return lo <= hi && lo >= -128 && hi <= 255 && !(lo < 0 && hi > 127);
}

#endif /* BK8_INTERNAL_H */
