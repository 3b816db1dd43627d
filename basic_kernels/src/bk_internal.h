/* Helpers shared by the kernel files; not part of the public API. */
#ifndef BK_INTERNAL_H
#define BK_INTERNAL_H

#include <stdint.h>

#include "bk/bk.h"
#include "rt/rt.h"

/* Wrapping 32-bit arithmetic: the core wraps, and C signed overflow is undefined. */
static inline int32_t bk_wadd(int32_t a, int32_t b) {
  return (int32_t)((uint32_t)a + (uint32_t)b);
}
static inline int32_t bk_wshl(int32_t a, int n) {
  return (int32_t)((uint32_t)a << n);
}
static inline int32_t bk_wmul(int32_t a, int32_t b) {
  return (int32_t)((uint32_t)a * (uint32_t)b);
}

static inline int16_t bk_sat16(int32_t v) {
  return (int16_t)(v < -32768 ? -32768 : (v > 32767 ? 32767 : v));
}
/* (v + 2^(n-1)) >> n, arithmetic, wrapping add; plain v for n == 0. */
static inline int32_t bk_round_shift(int32_t v, int n) {
  return n == 0 ? v : (bk_wadd(v, (int32_t)1 << (n - 1)) >> n);
}

/* The share [*lo, *hi) of n items taken by core id of nc: contiguous, sizes differ by at
 * most one, the first n % nc cores take one more. */
static inline void bk_split(uint32_t n, int id, int nc, uint32_t* lo, uint32_t* hi) {
  uint32_t base = n / (uint32_t)nc, rem = n % (uint32_t)nc, i = (uint32_t)id;
  *lo = i * base + (i < rem ? i : rem);
  *hi = *lo + base + (i < rem ? 1u : 0u);
}

/* Cores that take part: the team, capped at the count the scratch was sized for. Cores
 * beyond it only join barriers. */
static inline int bk_team(uint8_t sized_for) {
  int nc = rt_nb_cores();
  if (sized_for > 0 && nc > sized_for) nc = sized_for;
  return nc;
}

/* out[i] = max(in[i], 0), i < n (in place allowed; SIMD when both are word-aligned). */
void bk__relu_span(const int16_t* in, int16_t* out, uint32_t n);

#endif /* BK_INTERNAL_H */
