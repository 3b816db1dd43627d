/* int8 softmax over the channels at each position (docs/arithmetic.md): a table of
 * exponentials of the distances to the maximum, one 64-bit division per position. */
#include <stddef.h>

#include "bk8_internal.h"

int bk8_softmax_check(const bk8_softmax_args_t* a) {
  if (!a || !a->in || !a->out || !a->e) return BK_ERR_NULL;
  if (a->c == 0 || a->c > 65535u || a->hw == 0) return BK_ERR_SHAPE;
  return BK_OK;
}

static void position(const bk8_softmax_args_t* a, uint32_t p) {
  const uint8_t* in = (const uint8_t*)a->in;
  const uint32_t hw = a->hw, c = a->c;
  int32_t m = -129;
  for (uint32_t i = 0; i < c; ++i) m = bk_max(m, bk8_ld(in, i * hw + p, a->in_unsigned));
  uint32_t sum = 0; /* at most 65535 * 65536: exact */
  for (uint32_t i = 0; i < c; ++i) sum += a->e[m - bk8_ld(in, i * hw + p, a->in_unsigned)];
  const uint64_t inv = ((uint64_t)1 << 47) / sum;
  for (uint32_t i = 0; i < c; ++i) {
    const uint64_t v =
        ((uint64_t)a->e[m - bk8_ld(in, i * hw + p, a->in_unsigned)] * inv + ((uint64_t)1 << 38)) >>
        39;
    a->out[i * hw + p] = (uint8_t)(v > 255u ? 255u : v);
  }
}

void bk8_softmax(void* args) {
  const bk8_softmax_args_t* a = (const bk8_softmax_args_t*)args;
  uint32_t lo, hi;
  bk_split(a->hw, rt_core_id(), rt_nb_cores(), &lo, &hi);
  for (uint32_t p = lo; p < hi; ++p) position(a, p);
}
