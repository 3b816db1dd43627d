/* int8 convolution on one tile: argument checks, scratch sizing, dispatch to the paths
 * (conv8_hwc.c: several input channels; conv8_row.c: one input channel per output). */
#include <stddef.h>

#include "conv8_internal.h"

/* Fused pooling over a K_in split: every call runs the path on the unpooled conv tile, the
 * sums in acc; the last one then pools and requantises (pool_finish). The path's arguments
 * for that are a modified copy, kept at the start of scratch rather than on the stack (the
 * cluster cores' stacks are 1 KB). */
static int pool_split(const bk8_conv_args_t* a) {
  return a->pool_k && !(a->first && a->last);
}

/* Scratch bytes for the copy: a constant, so that bk_*_buffer_size() is the same on the host
 * (64-bit pointers) and on GAP8. */
#define SPLIT_ARGS_BYTES 128u
typedef char bk__split_args_fit[sizeof(bk8_conv_args_t) <= SPLIT_ARGS_BYTES ? 1 : -1];

/* A pooled split's calls as the path runs them: unpooled, only accumulating into acc. */
static void strip(const bk8_conv_args_t* a, bk8_conv_args_t* t) {
  *t = *a;
  t->pool_k = t->pool_stride = 0;
  t->last = 0;
  t->scratch = a->scratch ? (uint8_t*)a->scratch + SPLIT_ARGS_BYTES : NULL;
}

static const bk8_conv_args_t* path_args(const bk8_conv_args_t* a, bk8_conv_args_t* tmp) {
  if (!pool_split(a)) return a;
  strip(a, tmp);
  return tmp;
}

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
    if (a->pool_stride == 0) return BK_ERR_PARAM;
    if (a->pool_k > a->out_h || a->pool_k > a->out_w) return BK_ERR_SHAPE;
  }
  if (bk8_conv_acc_size(a) > 0 && !a->acc) return BK_ERR_NULL;
  if (a->last && !bk8_requant_ok(&a->q, a->cout)) return BK_ERR_PARAM;
  if (a->w_packed && ((uintptr_t)a->w & 3u)) return BK_ERR_PARAM; /* read as words */
  if (bk8_conv_buffer_size(a) > 0 && (!a->scratch || ((uintptr_t)a->scratch & 3u)))
    return BK_ERR_SCRATCH;
  return BK_OK;
}

uint32_t bk8_conv_acc_size(const bk8_conv_args_t* a) {
  if (!a || (a->first && a->last)) return 0;
  return (uint32_t)a->cout * a->out_h * a->out_w * (uint32_t)sizeof(int32_t);
}

static uint32_t path_scratch(const bk8_conv_args_t* a) {
  return bk8__conv_path(a) == BK8_PATH_HWC ? bk8__hwc_scratch(a) : bk8__row_scratch(a);
}

uint32_t bk8_conv_buffer_size(const bk8_conv_args_t* a) {
  if (!a) return 0;
  if (!pool_split(a)) return path_scratch(a);
  bk8_conv_args_t t;
  strip(a, &t);
  return SPLIT_ARGS_BYTES + path_scratch(&t);
}

/* The end of a pooled split (last call, after the barrier): per (channel, pooled row) of
 * this core's share, the maximum of the window's int32 sums, requantised once (the
 * requantisation is non-decreasing: the same bits as requantising every sum, then pooling). */
static __attribute__((noinline)) void pool_finish(const bk8_conv_args_t* a, int id, int nc) {
  const uint32_t pk = a->pool_k, ps = a->pool_stride, ow = a->out_w;
  const uint32_t ph = bk8__pooled(a->out_h, pk, ps), pw = bk8__pooled(ow, pk, ps);
  uint32_t lo, hi;
  bk_split((uint32_t)a->cout * ph, id, nc, &lo, &hi);
  for (uint32_t u = lo; u < hi; ++u) {
    const uint32_t co = u / ph, r = u % ph;
    const bk8_rq_t rq = bk8_rq_prep(a->q.m[co], a->q.n[co]);
    const int32_t* row0 = a->acc + ((size_t)co * a->out_h + r * ps) * ow;
    for (uint32_t px = 0; px < pw; ++px) {
      int32_t m = row0[px * ps];
      for (uint32_t j = 0; j < pk; ++j)
        for (uint32_t i = 0; i < pk; ++i) m = bk_max(m, row0[j * ow + px * ps + i]);
      bk8__put(a->out, u * pw + px, bk8_rq(&rq, m, a->q.lo, a->q.hi));
    }
  }
}

/* A pooled split's path arguments, written by core 0 at the start of scratch. */
static __attribute__((noinline)) const bk8_conv_args_t* split_args(const bk8_conv_args_t* a,
                                                                   int id) {
  bk8_conv_args_t* t = (bk8_conv_args_t*)a->scratch;
  if (id == 0) strip(a, t);
  rt_team_barrier();
  return t;
}

static void run_path(const bk8_conv_args_t* a, int id) {
  const int nc = bk_team(a->nb_cores);
  if (bk8__conv_path(a) == BK8_PATH_HWC)
    bk8__hwc_run(a, id, nc);
  else
    bk8__row_run(a, id, nc);
}

/* A pooled split's call: the path on the unpooled tile, then (last call) the pooling. */
static __attribute__((noinline)) void split_run(const bk8_conv_args_t* call, int id) {
  run_path(split_args(call, id), id);
  if (call->last) {
    const int nc = bk_team(call->nb_cores);
    rt_team_barrier(); /* every core's sums of the tile are in acc */
    if (id < nc) pool_finish(call, id, nc);
  }
}

/* The paths are called last (tail calls): their frames are deep and a cluster core's stack
 * is 1 KB. */
void bk8_conv(void* args) {
  const bk8_conv_args_t* a = (const bk8_conv_args_t*)args;
  const int id = rt_core_id();
  if (pool_split(a))
    split_run(a, id);
  else
    run_path(a, id);
}

uint32_t bk8_conv_packed_weights_size(const bk8_conv_args_t* a) {
  if (!a) return 0;
  bk8_conv_args_t tmp;
  a = path_args(a, &tmp);
  return bk8__conv_path(a) == BK8_PATH_HWC ? bk8__hwc_wsize(a) : bk8__row_wsize(a);
}

int bk8_conv_pack_weights(const bk8_conv_args_t* a, const int8_t* w, int8_t* packed) {
  if (!a || !w || !packed) return BK_ERR_NULL;
  if (a->kh == 0 || a->kw == 0 || a->cin == 0 || a->cout == 0 || a->stride_w == 0)
    return BK_ERR_SHAPE;
  if (((uintptr_t)packed & 3u)) return BK_ERR_PARAM;
  bk8_conv_args_t tmp;
  a = path_args(a, &tmp);
  if (bk8__conv_path(a) == BK8_PATH_HWC)
    bk8__hwc_pack(a, w, packed, 0, 1);
  else
    bk8__row_pack(a, w, packed, 0, 1);
  return BK_OK;
}
