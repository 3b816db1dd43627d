/* int8 convolution on one tile: argument checks, scratch sizing, dispatch to the paths
 * (conv8_hwc.c: several input channels; conv8_row.c: one input channel per output). */
#include <stddef.h>

#include "conv8_internal.h"

bk8_conv_path_t bk8__conv_path(const bk8_conv_args_t* a) {
  return a->depthwise || a->cin == 1 ? BK8_PATH_ROW : BK8_PATH_HWC;
}

uint32_t bk8__conv_team(const bk8_conv_args_t* a) {
  return a->nb_cores ? a->nb_cores : RT_MAX_CORES;
}

int bk8_conv_check(const bk8_conv_args_t* a) {
  if (!a || !a->in || !a->w || !a->out) return BK_ERR_NULL;
  if (a->scheme > BK_SCHEME_SPATIAL || a->nb_cores > RT_MAX_CORES) return BK_ERR_PARAM;
  if (a->kh == 0 || a->kw == 0 || a->stride_h == 0 || a->stride_w == 0) return BK_ERR_PARAM;
  if (a->pad_top >= a->kh || a->pad_bottom >= a->kh || a->pad_left >= a->kw ||
      a->pad_right >= a->kw)
    return BK_ERR_PARAM;
  if (a->cin == 0 || a->cout == 0 || a->in_h == 0 || a->in_w == 0 || a->out_h == 0 || a->out_w == 0)
    return BK_ERR_SHAPE;
  if (a->depthwise && (a->cout % a->cin || !a->first || !a->last)) return BK_ERR_PARAM;
  const uint32_t ph = (uint32_t)a->pad_top + a->in_h + a->pad_bottom;
  const uint32_t pw = (uint32_t)a->pad_left + a->in_w + a->pad_right;
  if (ph < a->kh || pw < a->kw) return BK_ERR_SHAPE;
  if (a->out_h > (ph - a->kh) / a->stride_h + 1 || a->out_w > (pw - a->kw) / a->stride_w + 1)
    return BK_ERR_SHAPE;
  /* Sizes that L1 could never hold, so that the 32-bit scratch sizes cannot wrap. */
  const uint64_t c4 = ((uint64_t)a->cin + 3u) & ~3ull, big = 1ull << 30;
  if ((uint64_t)ph * (pw + 32u) * c4 > big || (uint64_t)a->cout * a->kh * (a->kw + 8u) * c4 > big ||
      (uint64_t)a->cout * a->out_h * a->out_w > big)
    return BK_ERR_SHAPE;
  if (a->pool_k > 0) {
    if (a->pool_stride == 0 || !a->first || !a->last) return BK_ERR_PARAM;
    if (a->pool_k > a->out_h || a->pool_k > a->out_w) return BK_ERR_SHAPE;
  }
  if (!(a->first && a->last) && !a->acc) return BK_ERR_NULL;
  if (a->last && !bk8_requant_ok(&a->q, a->cout)) return BK_ERR_PARAM;
  if (a->w_packed && ((uintptr_t)a->w & 3u)) return BK_ERR_PARAM; /* read as words */
  if (bk8_conv_buffer_size(a) > 0 && (!a->scratch || ((uintptr_t)a->scratch & 3u)))
    return BK_ERR_SCRATCH;
  return BK_OK;
}

uint32_t bk8_conv_buffer_size(const bk8_conv_args_t* a) {
  if (!a) return 0;
  return bk8__conv_path(a) == BK8_PATH_HWC ? bk8__hwc_scratch(a) : bk8__row_scratch(a);
}

void bk8_conv(void* args) {
  const bk8_conv_args_t* a = (const bk8_conv_args_t*)args;
  const int id = rt_core_id(), nc = bk_team(a->nb_cores);
  if (bk8__conv_path(a) == BK8_PATH_HWC)
    bk8__hwc_run(a, id, nc);
  else
    bk8__row_run(a, id, nc);
}

uint32_t bk8_conv_packed_weights_size(const bk8_conv_args_t* a) {
  if (!a) return 0;
  return bk8__conv_path(a) == BK8_PATH_HWC ? bk8__hwc_wsize(a) : bk8__row_wsize(a);
}

int bk8_conv_pack_weights(const bk8_conv_args_t* a, const int8_t* w, int8_t* packed) {
  if (!a || !w || !packed) return BK_ERR_NULL;
  if (a->kh == 0 || a->kw == 0 || a->cin == 0 || a->cout == 0 || a->stride_w == 0)
    return BK_ERR_SHAPE;
  if (((uintptr_t)packed & 3u)) return BK_ERR_PARAM;
  if (bk8__conv_path(a) == BK8_PATH_HWC)
    bk8__hwc_pack(a, w, packed, 0, 1);
  else
    bk8__row_pack(a, w, packed, 0, 1);
  return BK_OK;
}
