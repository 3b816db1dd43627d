/* Max-pool, window k, stride s, no padding, with an optional ReLU. */
#include <stddef.h>

#include "bk_internal.h"

int bk_maxpool_check(const bk_maxpool_args_t* a) {
  if (!a || !a->in || !a->out) return BK_ERR_NULL;
  if (a->k == 0 || a->stride == 0 || a->scheme > BK_SCHEME_SPATIAL) return BK_ERR_PARAM;
  if (a->c == 0 || a->in_h < a->k || a->in_w < a->k || a->out_h == 0 || a->out_w == 0)
    return BK_ERR_SHAPE;
  if (a->out_h > (a->in_h - a->k) / a->stride + 1 || a->out_w > (a->in_w - a->k) / a->stride + 1)
    return BK_ERR_SHAPE;
  return BK_OK;
}

void bk_maxpool_q16(void* args) {
  const bk_maxpool_args_t* a = (const bk_maxpool_args_t*)args;
  const int id = rt_core_id(), nc = rt_nb_cores();
  uint32_t c_lo = 0, c_hi = a->c, r_lo = 0, r_hi = a->out_h;
  if (a->scheme == BK_SCHEME_FEATURE)
    bk_split(a->c, id, nc, &c_lo, &c_hi);
  else
    bk_split(a->out_h, id, nc, &r_lo, &r_hi);
  const uint32_t k = a->k, s = a->stride, iw = a->in_w;
  /* ReLU after the max equals max after ReLU: start the max at 0. */
  const int16_t floor_v = a->relu ? 0 : INT16_MIN;
  for (uint32_t c = c_lo; c < c_hi; ++c) {
    const int16_t* in = a->in + (size_t)c * a->in_h * iw;
    int16_t* out = a->out + (size_t)c * a->out_h * a->out_w;
    for (uint32_t oy = r_lo; oy < r_hi; ++oy) {
      for (uint32_t ox = 0; ox < a->out_w; ++ox) {
        const int16_t* p = in + (size_t)oy * s * iw + ox * s;
        int16_t m = floor_v;
        for (uint32_t ky = 0; ky < k; ++ky, p += iw)
          for (uint32_t kx = 0; kx < k; ++kx)
            if (p[kx] > m) m = p[kx];
        out[(size_t)oy * a->out_w + ox] = m;
      }
    }
  }
}
