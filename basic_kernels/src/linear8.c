/* int8 linear, parallel over outputs or over inputs with a reduction after a barrier. */
#include <stddef.h>

#include "bk8_internal.h"

static uint32_t team_size(const bk8_linear_args_t* a) {
  return a->nb_cores ? a->nb_cores : RT_MAX_CORES;
}

uint32_t bk8_linear_buffer_size(const bk8_linear_args_t* a) {
  if (!a || a->scheme != BK_LINEAR_OVER_INPUTS) return 0;
  return team_size(a) * a->nout * (uint32_t)sizeof(int32_t);
}

int bk8_linear_check(const bk8_linear_args_t* a) {
  if (!a || !a->in || !a->w || !a->out) return BK_ERR_NULL;
  if (a->scheme > BK_LINEAR_OVER_INPUTS || a->nb_cores > RT_MAX_CORES) return BK_ERR_PARAM;
  if (a->nin == 0 || a->nout == 0 || a->w_stride < a->nin) return BK_ERR_SHAPE;
  if (!(a->first && a->last) && !a->acc) return BK_ERR_NULL;
  if (a->last && !bk8_requant_ok(&a->q, a->nout)) return BK_ERR_PARAM;
  if (bk8_linear_buffer_size(a) > 0 && (!a->scratch || ((uintptr_t)a->scratch & 3u)))
    return BK_ERR_SCRATCH;
  return BK_OK;
}

/* sum x[i] * w[i], i < n: words where both are aligned alike, bytes for the rest. */
static int32_t dot(const uint8_t* x, const int8_t* w, uint32_t n, int u) {
  int32_t s = 0;
  uint32_t i = 0;
  if ((((uintptr_t)x ^ (uintptr_t)w) & 3u) == 0) {
    for (; i < n && (((uintptr_t)(x + i)) & 3u); ++i)
      s += (u ? (int32_t)x[i] : (int32_t)(int8_t)x[i]) * w[i];
    if (u)
      for (; i + 4 <= n; i += 4) s = bk_sdotu4(s, bk_ld4(x + i), bk_ld4(w + i));
    else
      for (; i + 4 <= n; i += 4) s = bk_sdot4(s, bk_ld4(x + i), bk_ld4(w + i));
  }
  for (; i < n; ++i)
    s = (int32_t)((uint32_t)s + (uint32_t)((u ? (int32_t)x[i] : (int32_t)(int8_t)x[i]) * w[i]));
  return s;
}

static void finish(const bk8_linear_args_t* a, uint32_t o, int32_t s) {
  int32_t acc = a->first ? (a->bias ? a->bias[o] : 0) : a->acc[o];
  acc = bk_wadd(acc, s);
  if (!a->last) {
    a->acc[o] = acc;
    return;
  }
  const bk8_rq_t r = bk8_rq_prep(a->q.m[o], a->q.n[o]);
  ((uint8_t*)a->out)[o] = (uint8_t)bk8_rq(&r, acc, a->q.lo, a->q.hi);
}

void bk8_linear(void* args) {
  const bk8_linear_args_t* a = (const bk8_linear_args_t*)args;
  const int id = rt_core_id(), nc = bk_team(a->nb_cores);
  const uint8_t* in = (const uint8_t*)a->in;
  uint32_t lo, hi;
  if (a->scheme == BK_LINEAR_OVER_OUTPUTS) {
    if (id >= nc) return;
    bk_split(a->nout, id, nc, &lo, &hi);
    for (uint32_t o = lo; o < hi; ++o)
      finish(a, o, dot(in, a->w + (size_t)o * a->w_stride, a->nin, a->in_unsigned));
    return;
  }
  /* Over inputs: per-core partial sums, then the outputs split over the cores add them up
   * (wrapping addition is associative: the order does not change the bits). */
  int32_t* part = (int32_t*)a->scratch;
  if (id < nc) {
    bk_split(a->nin, id, nc, &lo, &hi);
    int32_t* mine = part + (size_t)id * a->nout;
    for (uint32_t o = 0; o < a->nout; ++o)
      mine[o] = dot(in + lo, a->w + (size_t)o * a->w_stride + lo, hi - lo, a->in_unsigned);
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
