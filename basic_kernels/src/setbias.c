/* Set-bias: fills every pixel of each channel with its bias (the start of an accumulation). */
#include <stddef.h>

#include "bk_internal.h"

int bk_setbias_check(const bk_setbias_args_t* a) {
  if (!a || !a->out || !a->bias) return BK_ERR_NULL;
  if (a->c == 0 || a->hw == 0) return BK_ERR_SHAPE;
  return BK_OK;
}

void bk_setbias_q16(void* args) {
  const bk_setbias_args_t* a = (const bk_setbias_args_t*)args;
  uint32_t lo, hi;
  /* Split the flat pixel range so that one channel still spreads over the team. */
  bk_split((uint32_t)a->c * a->hw, rt_core_id(), rt_nb_cores(), &lo, &hi);
  uint32_t c = lo / a->hw, i = lo - c * a->hw;
  for (uint32_t e = lo; e < hi; ++c, i = 0) {
    const int16_t b = a->bias[c];
    int16_t* o = a->out + (size_t)c * a->hw;
    uint32_t end = a->hw;
    if (end - i > hi - e) end = i + (hi - e);
    e += end - i;
    for (; i < end; ++i) o[i] = b;
  }
}
