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
  /* Exact in 32 bits for 17 <= sh <= 47: with m = mh * 2^16 + ml, a * ma + b * mb = H * 2^16 +
   * L, H = a * mah + b * mbh and L = a * mal + b * mbl (both below 2^25 in magnitude), so
   * floor((H * 2^16 + L + 2^(sh-1)) / 2^sh) = (H + (L >> 16) + 2^(sh-17)) >> (sh - 16); for sh
   * >= 48 the sum is below 2^40 < 2^(sh-1) in magnitude and the result is 0. Other shifts take
   * the 64-bit form. */
  if (sh >= 17 && sh <= 47) {
    const int32_t mah = ma >> 16, mal = ma & 0xFFFF, mbh = mb >> 16, mbl = mb & 0xFFFF;
    const int32_t rnd = (int32_t)1 << (sh - 17), s2 = sh - 16;
    /* in2's element j, stepped along (broadcast: j advances every hw elements). */
    uint32_t j = a->hw ? lo / a->hw : lo, k = a->hw ? lo - j * a->hw : 0;
    for (uint32_t i = lo; i < hi; ++i) {
      const int32_t x = ua ? (int32_t)p[i] : (int32_t)(int8_t)p[i];
      const int32_t y = ub ? (int32_t)q[j] : (int32_t)(int8_t)q[j];
      if (!a->hw)
        ++j;
      else if (++k == a->hw)
        k = 0, ++j;
      const int32_t h = x * mah + y * mbh, l = x * mal + y * mbl;
      o[i] = (uint8_t)bk_min(bk_max((h + (l >> 16) + rnd) >> s2, vlo), vhi);
    }
    return;
  }
  for (uint32_t i = lo; i < hi; ++i) {
    const int32_t x = ua ? (int32_t)p[i] : (int32_t)(int8_t)p[i];
    const uint32_t j = a->hw ? i / a->hw : i;
    const int32_t y = ub ? (int32_t)q[j] : (int32_t)(int8_t)q[j];
    o[i] = (uint8_t)(sh >= 48 ? bk_min(bk_max(0, vlo), vhi)
                              : bk8_round_clamp64((int64_t)x * ma + (int64_t)y * mb, sh, vlo, vhi));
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
