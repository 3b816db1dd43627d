/* int8 pooling: max (on the bytes) and average (window sum, a multiplier per tap count),
 * window kh x kw, strides sh, sw, virtual padding pad_* (taps outside the map are skipped; the
 * average counts them with count_include_pad), a last window that may hang beyond it (ceil_mode).
 */
#include <stddef.h>

#include "bk8_internal.h"

int bk8_pool_check(const bk8_pool_args_t* a) {
  if (!a || !a->in || !a->out) return BK_ERR_NULL;
  if (a->kh == 0 || a->kw == 0 || a->sh == 0 || a->sw == 0 || a->scheme > BK_SCHEME_SPATIAL ||
      a->kind > BK8_POOL_AVG)
    return BK_ERR_PARAM;
  if (a->pad_top >= a->kh || a->pad_bottom >= a->kh || a->pad_left >= a->kw ||
      a->pad_right >= a->kw)
    return BK_ERR_PARAM;
  if (a->c == 0 || a->in_h == 0 || a->in_w == 0 || a->out_h == 0 || a->out_w == 0)
    return BK_ERR_SHAPE;
  const uint32_t ph = (uint32_t)a->pad_top + a->in_h + a->pad_bottom;
  const uint32_t pw = (uint32_t)a->pad_left + a->in_w + a->pad_right;
  if (ph < a->kh || pw < a->kw) return BK_ERR_SHAPE;
  /* At most one window more than fit (ceil_mode), and it starts inside the map. */
  if (a->out_h > (ph - a->kh + a->sh - 1) / a->sh + 1 ||
      a->out_w > (pw - a->kw + a->sw - 1) / a->sw + 1)
    return BK_ERR_SHAPE;
  if ((uint32_t)(a->out_h - 1) * a->sh >= (uint32_t)a->pad_top + a->in_h ||
      (uint32_t)(a->out_w - 1) * a->sw >= (uint32_t)a->pad_left + a->in_w)
    return BK_ERR_SHAPE;
  if (!bk8_clamp_ok(a->q.lo, a->q.hi)) return BK_ERR_PARAM;
  if (a->kind == BK8_POOL_AVG && !bk8_requant_ok(&a->q, (uint32_t)a->kh * a->kw + 1u))
    return BK_ERR_PARAM;
  return BK_OK;
}

void bk8_pool(void* args) {
  const bk8_pool_args_t* a = (const bk8_pool_args_t*)args;
  const int id = rt_core_id(), nc = rt_nb_cores();
  uint32_t c_lo = 0, c_hi = a->c, r_lo = 0, r_hi = a->out_h;
  if (a->scheme == BK_SCHEME_FEATURE)
    bk_split(a->c, id, nc, &c_lo, &c_hi);
  else
    bk_split(a->out_h, id, nc, &r_lo, &r_hi);
  const int kh = a->kh, kw = a->kw, sh = a->sh, sw = a->sw, ih = a->in_h, iw = a->in_w;
  const int u = a->in_unsigned;
  const int32_t lo = a->q.lo, hi = a->q.hi;
  for (uint32_t c = c_lo; c < c_hi; ++c) {
    const uint8_t* in = (const uint8_t*)a->in + (size_t)c * ih * iw;
    uint8_t* out = (uint8_t*)a->out + (size_t)c * a->out_h * a->out_w;
    for (uint32_t oy = r_lo; oy < r_hi; ++oy) {
      const int y0 = (int)oy * sh - a->pad_top;
      const int ya = y0 < 0 ? 0 : y0, yb = y0 + kh > ih ? ih : y0 + kh;
      for (uint32_t ox = 0; ox < a->out_w; ++ox) {
        const int x0 = (int)ox * sw - a->pad_left;
        const int xa = x0 < 0 ? 0 : x0, xb = x0 + kw > iw ? iw : x0 + kw;
        int32_t v;
        if (a->kind == BK8_POOL_MAX) {
          v = -129;
          for (int y = ya; y < yb; ++y)
            for (int x = xa; x < xb; ++x) v = bk_max(v, bk8_ld(in, (uint32_t)(y * iw + x), u));
          v = bk_min(bk_max(v, lo), hi);
        } else {
          int32_t sum = 0;
          for (int y = ya; y < yb; ++y)
            for (int x = xa; x < xb; ++x) sum += bk8_ld(in, (uint32_t)(y * iw + x), u);
          /* count_include_pad: the window inside the padded map (not what hangs beyond). */
          int cnt = (yb - ya) * (xb - xa);
          if (a->count_include_pad) {
            const int pya = y0 < -(int)a->pad_top ? -(int)a->pad_top : y0;
            const int pyb = y0 + kh > ih + a->pad_bottom ? ih + a->pad_bottom : y0 + kh;
            const int pxa = x0 < -(int)a->pad_left ? -(int)a->pad_left : x0;
            const int pxb = x0 + kw > iw + a->pad_right ? iw + a->pad_right : x0 + kw;
            cnt = (pyb - pya) * (pxb - pxa);
          }
          const bk8_rq_t r = bk8_rq_prep(a->q.m[cnt], a->q.n[cnt]);
          v = bk8_rq(&r, sum, lo, hi);
        }
        out[(size_t)oy * a->out_w + ox] = (uint8_t)v;
      }
    }
  }
}

int bk8_global_avgpool_check(const bk8_global_avgpool_args_t* a) {
  if (!a || !a->in || !a->out) return BK_ERR_NULL;
  if (a->c == 0 || a->n == 0 || a->n > (1u << 23)) return BK_ERR_SHAPE;
  if (a->m < 0 || a->sh > 62 || !bk8_clamp_ok(a->lo, a->hi)) return BK_ERR_PARAM;
  return BK_OK;
}

void bk8_global_avgpool(void* args) {
  const bk8_global_avgpool_args_t* a = (const bk8_global_avgpool_args_t*)args;
  uint32_t lo, hi;
  bk_split(a->c, rt_core_id(), rt_nb_cores(), &lo, &hi);
  const bk8_rq_t rq = bk8_rq_prep(a->m, a->sh);
  for (uint32_t c = lo; c < hi; ++c) {
    const uint8_t* p = (const uint8_t*)a->in + (size_t)c * a->n;
    int32_t sum = 0;
    if (a->in_unsigned)
      for (uint32_t i = 0; i < a->n; ++i) sum += p[i];
    else
      for (uint32_t i = 0; i < a->n; ++i) sum += (int8_t)p[i];
    ((uint8_t*)a->out)[c] = (uint8_t)bk8_rq(&rq, sum, a->lo, a->hi);
  }
}
