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

void bk_relu_q16(void* args) {
  const bk_eltwise_args_t* a = (const bk_eltwise_args_t*)args;
  uint32_t lo, hi;
  bk_split(a->n, rt_core_id(), rt_nb_cores(), &lo, &hi);
  for (uint32_t i = lo; i < hi; ++i) a->out[i] = a->in[i] < 0 ? 0 : a->in[i];
}

void bk_add_q16(void* args) {
  const bk_eltwise_args_t* a = (const bk_eltwise_args_t*)args;
  uint32_t lo, hi;
  bk_split(a->n, rt_core_id(), rt_nb_cores(), &lo, &hi);
  const int32_t floor_v = a->relu ? 0 : -32768;
  for (uint32_t i = lo; i < hi; ++i) {
    int32_t v = bk_sat16((int32_t)a->in[i] + a->in2[i]);
    a->out[i] = (int16_t)(v < floor_v ? floor_v : v);
  }
}
