/* Global average pool: per channel, the mean of its n values (docs/arithmetic.md):
 *   sum = sum of the n int16 values (exact in int32: n <= 65536)
 *   out = floor((sum + floor(n / 2)) / n)     (rounds halves up; always within int16)
 * The channels are split over the team. */
#include <stddef.h>

#include "bk_internal.h"

uint32_t bk_global_avgpool_buffer_size(const bk_global_avgpool_args_t* a) {
  (void)a;
  return 0; /* no scratch: one int32 sum per channel, in registers */
}

int bk_global_avgpool_check(const bk_global_avgpool_args_t* a) {
  if (!a || !a->in || !a->out) return BK_ERR_NULL;
  if (a->c == 0 || a->n == 0 || a->n > BK_GLOBAL_AVGPOOL_MAX_N) return BK_ERR_SHAPE;
  return BK_OK;
}

/* floor(num / d) for d > 0: C division truncates toward zero. */
static int32_t floor_div(int32_t num, int32_t d) {
  const int32_t q = num / d;
  return (num % d < 0) ? q - 1 : q;
}

void bk_global_avgpool_q16(void* args) {
  const bk_global_avgpool_args_t* a = (const bk_global_avgpool_args_t*)args;
  uint32_t lo, hi;
  bk_split(a->c, rt_core_id(), rt_nb_cores(), &lo, &hi);
  const uint32_t n = a->n;
  for (uint32_t c = lo; c < hi; ++c) {
    const int16_t* p = a->in + (size_t)c * n;
    int32_t sum = 0;
    uint32_t i = 0;
    for (; i + 2 <= n; i += 2) sum += (int32_t)p[i] + (int32_t)p[i + 1];
    if (i < n) sum += p[i];
    a->out[c] = (int16_t)floor_div(sum + (int32_t)(n / 2), (int32_t)n);
  }
}
