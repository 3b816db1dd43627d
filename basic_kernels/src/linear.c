/* Linear (fully connected), parallel over outputs or over inputs with a reduction. */
#include <stddef.h>

#include "bk_internal.h"

static uint32_t team_size(const bk_linear_args_t* a) {
  return a->nb_cores ? a->nb_cores : RT_MAX_CORES;
}

uint32_t bk_linear_buffer_size(const bk_linear_args_t* a) {
  if (!a || a->scheme != BK_LINEAR_OVER_INPUTS) return 0;
  return team_size(a) * a->nout * (uint32_t)sizeof(int32_t);
}

int bk_linear_check(const bk_linear_args_t* a) {
  if (!a || !a->in || !a->w || !a->out) return BK_ERR_NULL;
  if (a->scheme > BK_LINEAR_OVER_INPUTS || a->shift > 31 || a->nb_cores > RT_MAX_CORES)
    return BK_ERR_PARAM;
  if (a->nin == 0 || a->nout == 0 || a->w_stride < a->nin) return BK_ERR_SHAPE;
  if (!(a->first && a->last) && !a->acc) return BK_ERR_NULL;
  if (bk_linear_buffer_size(a) > 0 && !a->scratch) return BK_ERR_SCRATCH;
  return BK_OK;
}

static int32_t dot(const int16_t* x, const int16_t* w, uint32_t n) {
  int32_t s = 0;
  for (uint32_t i = 0; i < n; ++i) s = bk_wadd(s, (int32_t)x[i] * w[i]);
  return s;
}

/* Output o gets partial sum s of this call: start, add, finish as first/last say. */
static void finish(const bk_linear_args_t* a, uint32_t o, int32_t s) {
  int32_t acc = a->first ? bk_wshl(a->bias ? a->bias[o] : 0, a->shift) : a->acc[o];
  acc = bk_wadd(acc, s);
  if (!a->last) {
    a->acc[o] = acc;
    return;
  }
  int32_t v = bk_sat16(bk_round_shift(acc, a->shift));
  if (a->relu && v < 0) v = 0;
  a->out[o] = (int16_t)v;
}

void bk_linear_q16(void* args) {
  const bk_linear_args_t* a = (const bk_linear_args_t*)args;
  const int id = rt_core_id();
  const int nc = bk_team(a->nb_cores);
  uint32_t lo, hi;
  if (a->scheme == BK_LINEAR_OVER_OUTPUTS) {
    if (id >= nc) return;
    bk_split(a->nout, id, nc, &lo, &hi);
    for (uint32_t o = lo; o < hi; ++o)
      finish(a, o, dot(a->in, a->w + (size_t)o * a->w_stride, a->nin));
    return;
  }
  /* Over inputs: partial sums per core, then the outputs split over the cores add them up.
   * Wrapping addition is associative, so the order of the reduction does not change bits. */
  int32_t* part = (int32_t*)a->scratch;
  if (id < nc) {
    bk_split(a->nin, id, nc, &lo, &hi);
    int32_t* mine = part + (size_t)id * a->nout;
    for (uint32_t o = 0; o < a->nout; ++o)
      mine[o] = dot(a->in + lo, a->w + (size_t)o * a->w_stride + lo, hi - lo);
  }
  rt_team_barrier();
  if (id >= nc) return;
  bk_split(a->nout, id, nc, &lo, &hi);
  for (uint32_t o = lo; o < hi; ++o) {
    int32_t s = 0;
    for (int c = 0; c < nc; ++c) s = bk_wadd(s, part[(size_t)c * a->nout + o]);
    finish(a, o, s);
  }
}
