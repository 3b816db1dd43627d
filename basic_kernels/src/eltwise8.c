/* int8 add with two input scales: out = clamp(rshift_round(a * ma + b * mb, sh), lo, hi),
 * exact in 64 bits (each product below 2^39). In place allowed. */
#include <stddef.h>

#include "bk8_internal.h"

int bk8_add_check(const bk8_add_args_t* a) {
  if (!a || !a->in || !a->in2 || !a->out) return BK_ERR_NULL;
  if (a->n == 0) return BK_ERR_SHAPE;
  if (a->sh > 62 || !bk8_clamp_ok(a->lo, a->hi)) return BK_ERR_PARAM;
  return BK_OK;
}

void bk8_add(void* args) {
  const bk8_add_args_t* a = (const bk8_add_args_t*)args;
  uint32_t lo, hi;
  bk_split(a->n, rt_core_id(), rt_nb_cores(), &lo, &hi);
  const uint8_t* p = (const uint8_t*)a->in;
  const uint8_t* q = (const uint8_t*)a->in2;
  uint8_t* o = (uint8_t*)a->out;
  const int ua = a->in_unsigned, ub = a->in2_unsigned, sh = a->sh;
  const int32_t ma = a->ma, mb = a->mb, vlo = a->lo, vhi = a->hi;
  /* With sh >= 33 and both |m| < 2^31, a 32-bit sum of two mulh loses exactness (each floor
   * drops a fraction), so the sum is formed in 64 bits. */
  for (uint32_t i = lo; i < hi; ++i) {
    const int32_t x = ua ? (int32_t)p[i] : (int32_t)(int8_t)p[i];
    const int32_t y = ub ? (int32_t)q[i] : (int32_t)(int8_t)q[i];
    o[i] = (uint8_t)bk8_round_clamp64((int64_t)x * ma + (int64_t)y * mb, sh, vlo, vhi);
  }
}
