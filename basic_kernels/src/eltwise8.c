/* int8 element-wise kernels: add with two input scales (out = clamp(rshift_round(a * ma +
 * b * mb, sh), lo, hi), exact in 64 bits), the unfused activations (requantise and clamp,
 * LeakyRelu) and sigmoid (a table). In place allowed. */
#include <stddef.h>

#include "bk8_internal.h"

int bk8_add_check(const bk8_add_args_t* a) {
  if (!a || !a->in || !a->in2 || !a->out) return BK_ERR_NULL;
  if (a->n == 0) return BK_ERR_SHAPE;
  if (a->hw && a->n % a->hw) return BK_ERR_SHAPE;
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
    const uint32_t j = a->hw ? i / a->hw : i;
    const int32_t y = ub ? (int32_t)q[j] : (int32_t)(int8_t)q[j];
    o[i] = (uint8_t)bk8_round_clamp64((int64_t)x * ma + (int64_t)y * mb, sh, vlo, vhi);
  }
}

int bk8_act_check(const bk8_act_args_t* a) {
  if (!a || !a->in || !a->out) return BK_ERR_NULL;
  if (a->n == 0) return BK_ERR_SHAPE;
  if (a->kind > BK8_ACT_LEAKY || a->m < 0 || a->mn < 0 || a->sh > 62 || a->shn > 62 ||
      !bk8_clamp_ok(a->lo, a->hi))
    return BK_ERR_PARAM;
  return BK_OK;
}

void bk8_act(void* args) {
  const bk8_act_args_t* a = (const bk8_act_args_t*)args;
  uint32_t lo, hi;
  bk_split(a->n, rt_core_id(), rt_nb_cores(), &lo, &hi);
  const uint8_t* p = (const uint8_t*)a->in;
  uint8_t* o = (uint8_t*)a->out;
  const bk8_rq_t rp = bk8_rq_prep(a->m, a->sh);
  const int32_t vlo = a->lo, vhi = a->hi;
  for (uint32_t i = lo; i < hi; ++i) {
    const int32_t x = a->in_unsigned ? (int32_t)p[i] : (int32_t)(int8_t)p[i];
    int32_t v;
    if (a->kind == BK8_ACT_LEAKY && x < 0) {
      /* The negative side in 64 bits: negated (alpha < 0) before the clamp. */
      int64_t p64 = (int64_t)x * a->mn;
      if (a->shn > 0) p64 = (p64 + ((int64_t)1 << (a->shn - 1))) >> a->shn;
      v = bk8_round_clamp64(a->neg_negate ? -p64 : p64, 0, vlo, vhi);
    } else {
      v = bk8_rq(&rp, x, vlo, vhi);
    }
    o[i] = (uint8_t)v;
  }
}

int bk8_sigmoid_check(const bk8_sigmoid_args_t* a) {
  if (!a || !a->in || !a->out || !a->table) return BK_ERR_NULL;
  if (a->n == 0) return BK_ERR_SHAPE;
  return BK_OK;
}

void bk8_sigmoid(void* args) {
  const bk8_sigmoid_args_t* a = (const bk8_sigmoid_args_t*)args;
  uint32_t lo, hi;
  bk_split(a->n, rt_core_id(), rt_nb_cores(), &lo, &hi);
  const uint8_t* p = (const uint8_t*)a->in;
  const uint32_t bias = a->in_unsigned ? 0u : 128u; /* int8 q indexes q + 128 */
  for (uint32_t i = lo; i < hi; ++i) a->out[i] = a->table[(uint8_t)(p[i] + bias)];
}
