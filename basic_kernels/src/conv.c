/* Convolution KxK on one tile: argument checks, scratch sizing, work split, and the
 * portable direct path (any k, stride, padding, shift). */
#include <stddef.h>

#include "conv_internal.h"

/* Fused pooling over a K_in split: the pooled output needs whole sums, so every call runs
 * the path on the unpooled conv tile with its state in acc, and the last one then finishes
 * and pools (pool_finish). The path's arguments for that are a modified copy, kept at the
 * start of scratch rather than on the stack (the cluster cores' stacks are 1 KB). */
static int pool_split(const bk_conv_args_t* a) {
  return a->pool_k && !(a->first && a->last);
}

/* Scratch bytes for the copy: a constant, so that bk_*_buffer_size() is the same on the host
 * (64-bit pointers) and on GAP8. */
#define SPLIT_ARGS_BYTES 96u
typedef char bk__split_args_fit[sizeof(bk_conv_args_t) <= SPLIT_ARGS_BYTES ? 1 : -1];

/* A pooled split's calls as the path runs them: unpooled, never finishing (rounding, ReLU
 * and pooling are pool_finish's), the state in acc: the int32 sums, or in per_input_channel
 * mode the int16 state [cout][out_h][out_w] as the path's output. */
static void strip(const bk_conv_args_t* a, bk_conv_args_t* t) {
  *t = *a;
  t->pool_k = t->pool_stride = 0;
  t->last = 0;
  t->relu = 0;
  if (a->mode == BK_MODE_PER_INPUT_CHANNEL) t->out = (int16_t*)a->acc;
  t->scratch = a->scratch ? (uint8_t*)a->scratch + SPLIT_ARGS_BYTES : NULL;
}

static const bk_conv_args_t* path_args(const bk_conv_args_t* a, bk_conv_args_t* tmp) {
  if (!pool_split(a)) return a;
  strip(a, tmp);
  return tmp;
}

int bk_conv_check(const bk_conv_args_t* a) {
  if (!a || !a->in || !a->w || !a->out) return BK_ERR_NULL;
  if (a->mode > BK_MODE_INT32 || a->scheme > BK_SCHEME_SPATIAL) return BK_ERR_PARAM;
  if (a->k == 0 || a->stride == 0 || a->shift > 31) return BK_ERR_PARAM;
  if (a->pad_top >= a->k || a->pad_bottom >= a->k || a->pad_left >= a->k || a->pad_right >= a->k)
    return BK_ERR_PARAM;
  if (a->nb_cores > RT_MAX_CORES) return BK_ERR_PARAM;
  if (a->cin == 0 || a->cout == 0 || a->in_h == 0 || a->in_w == 0 || a->out_h == 0 || a->out_w == 0)
    return BK_ERR_SHAPE;
  uint32_t ph = (uint32_t)a->pad_top + a->in_h + a->pad_bottom;
  uint32_t pw = (uint32_t)a->pad_left + a->in_w + a->pad_right;
  if (ph < a->k || pw < a->k) return BK_ERR_SHAPE;
  if (a->out_h > (ph - a->k) / a->stride + 1 || a->out_w > (pw - a->k) / a->stride + 1)
    return BK_ERR_SHAPE;
  if (a->pool_k > 0) {
    if (a->pool_stride == 0) return BK_ERR_PARAM;
    if (a->pool_k > a->out_h || a->pool_k > a->out_w) return BK_ERR_SHAPE;
  }
  if (bk_conv_acc_size(a) > 0 && !a->acc) return BK_ERR_NULL;
  if (a->w_packed && bk__conv_path(a) != BK_PATH_DIRECT && ((uintptr_t)a->w & 3u))
    return BK_ERR_PARAM; /* packed weights are read as words */
  if (bk_conv_buffer_size(a) > 0 && (!a->scratch || ((uintptr_t)a->scratch & 3u)))
    return BK_ERR_SCRATCH;
  return BK_OK;
}

uint32_t bk__conv_team(const bk_conv_args_t* a) {
  return a->nb_cores ? a->nb_cores : RT_MAX_CORES;
}

static bk_conv_path_t path_of(const bk_conv_args_t* a) {
  if (bk__c1_applies(a)) return BK_PATH_C1;
  if (bk__hwc_applies(a)) return BK_PATH_HWC;
  /* The state update of both needs 1 <= N <= 15 (p.insertr sets N >= 1 low bits). */
  if (a->shift >= 1 && a->shift <= 15 && a->k == 1 && a->pool_k == 0) return BK_PATH_P1X1;
  if (a->shift >= 1 && a->shift <= 15) return BK_PATH_CHW2;
  return BK_PATH_DIRECT;
}

/* Out of line: its copy of the arguments is off the stack before a path runs. */
static __attribute__((noinline)) bk_conv_path_t split_path(const bk_conv_args_t* a) {
  bk_conv_args_t t;
  strip(a, &t);
  return path_of(&t);
}

bk_conv_path_t bk__conv_path(const bk_conv_args_t* a) {
  return pool_split(a) ? split_path(a) : path_of(a);
}

int bk_conv_path(const bk_conv_args_t* a) {
  return (int)bk__conv_path(a);
}

uint32_t bk_conv_acc_size(const bk_conv_args_t* a) {
  if (!a || (a->first && a->last)) return 0;
  const uint32_t n = (uint32_t)a->cout * a->out_h * a->out_w;
  if (a->mode == BK_MODE_INT32) return n * (uint32_t)sizeof(int32_t);
  return a->pool_k ? n * (uint32_t)sizeof(int16_t) : 0;
}

static uint32_t path_scratch(const bk_conv_args_t* a) {
  switch (path_of(a)) {
    case BK_PATH_HWC:
      return bk__hwc_scratch(a);
    case BK_PATH_CHW2:
      return bk__chw2_scratch(a);
    case BK_PATH_C1:
      return bk__c1_scratch(a);
    default:
      break;
  }
  /* Fused pooling: each core keeps the pool_k conv rows of one pooled row. */
  return a->pool_k ? bk__conv_team(a) * a->pool_k * a->out_w * (uint32_t)sizeof(int16_t) : 0;
}

uint32_t bk_conv_buffer_size(const bk_conv_args_t* a) {
  if (!a) return 0;
  if (!pool_split(a)) return path_scratch(a);
  bk_conv_args_t t;
  strip(a, &t);
  return SPLIT_ARGS_BYTES + path_scratch(&t);
}

/* One output row of one output channel, direct form. dst16 gets the int16 result (or the
 * per_input_channel state when not last); dst32 the int32 partial sums (int32, not last). */
static void conv_row_direct(const bk_conv_args_t* a, uint32_t co, uint32_t oy, int16_t* dst16,
                            int32_t* dst32) {
  const int k = a->k, n = a->shift;
  const int32_t b = a->bias ? a->bias[co] : 0;
  const int16_t* wco = a->w + (size_t)co * a->cin * k * k;
  for (uint32_t ox = 0; ox < a->out_w; ++ox) {
    int32_t s;
    if (a->mode == BK_MODE_INT32)
      s = a->first ? bk_wshl(b, n) : dst32[ox];
    else
      s = a->first ? b : dst16[ox];
    const int iy0 = (int)(oy * a->stride) - a->pad_top;
    const int ix0 = (int)(ox * a->stride) - a->pad_left;
    for (uint32_t ci = 0; ci < a->cin; ++ci) {
      const int16_t* wk = wco + (size_t)ci * k * k;
      const int16_t* x = a->in + (size_t)ci * a->in_h * a->in_w;
      int32_t dot = 0;
      for (int ky = 0; ky < k; ++ky) {
        const int iy = iy0 + ky;
        if (iy < 0 || iy >= a->in_h) continue;
        for (int kx = 0; kx < k; ++kx) {
          const int ix = ix0 + kx;
          if (ix < 0 || ix >= a->in_w) continue;
          dot = bk_wadd(dot, (int32_t)x[iy * a->in_w + ix] * wk[ky * k + kx]);
        }
      }
      if (a->mode == BK_MODE_INT32)
        s = bk_wadd(s, dot);
      else
        s = bk_sat16(bk_round_shift(bk_wadd(bk_wshl(s, n), dot), n));
    }
    if (a->mode == BK_MODE_INT32) {
      if (!a->last) {
        dst32[ox] = s;
        continue;
      }
      s = bk_sat16(bk_round_shift(s, n));
    }
    if (a->last && a->relu && s < 0) s = 0;
    dst16[ox] = (int16_t)s;
  }
}

static __attribute__((noinline)) void direct_run(const bk_conv_args_t* a, int id, int nc) {
  const uint32_t pk = a->pool_k, ps = a->pool_stride;
  const uint32_t rows = pk ? (a->out_h - pk) / ps + 1 : a->out_h;
  const uint32_t pw = pk ? (a->out_w - pk) / ps + 1 : a->out_w;
  uint32_t c_lo = 0, c_hi = a->cout, r_lo = 0, r_hi = rows;
  if (a->scheme == BK_SCHEME_FEATURE)
    bk_split(a->cout, id, nc, &c_lo, &c_hi);
  else
    bk_split(rows, id, nc, &r_lo, &r_hi);
  int16_t* buf = pk ? (int16_t*)a->scratch + (size_t)id * pk * a->out_w : NULL;
  for (uint32_t co = c_lo; co < c_hi; ++co) {
    for (uint32_t r = r_lo; r < r_hi; ++r) {
      if (!pk) {
        size_t off = ((size_t)co * a->out_h + r) * a->out_w;
        conv_row_direct(a, co, r, a->out + off, a->acc ? a->acc + off : NULL);
        continue;
      }
      for (uint32_t j = 0; j < pk; ++j)
        conv_row_direct(a, co, r * ps + j, buf + j * a->out_w, NULL);
      bk__pool_rows(buf, a->out_w, pk, ps, pw, a->out + ((size_t)co * rows + r) * pw);
    }
  }
}

/* The end of a pooled split (last call, after the barrier): per (channel, pooled row) of
 * this core's share, each conv value of the window finished from acc (int32: rounding and
 * saturation; per_input_channel: the int16 state is the value), the maximum, then ReLU
 * (which commutes with the maximum). */
static __attribute__((noinline)) void pool_finish(const bk_conv_args_t* a, int id, int nc) {
  const uint32_t pk = a->pool_k, ps = a->pool_stride, ow = a->out_w;
  const uint32_t ph = bk__pooled(a->out_h, pk, ps), pw = bk__pooled(ow, pk, ps);
  const int i32 = a->mode == BK_MODE_INT32;
  const int16_t* s16 = (const int16_t*)a->acc;
  uint32_t lo, hi;
  bk_split((uint32_t)a->cout * ph, id, nc, &lo, &hi);
  for (uint32_t u = lo; u < hi; ++u) {
    const uint32_t co = u / ph, r = u % ph;
    const size_t row0 = ((size_t)co * a->out_h + r * ps) * ow;
    int16_t* dst = a->out + (size_t)u * pw;
    for (uint32_t px = 0; px < pw; ++px) {
      int32_t m = INT16_MIN;
      for (uint32_t j = 0; j < pk; ++j)
        for (uint32_t i = 0; i < pk; ++i) {
          const size_t e = row0 + j * ow + px * ps + i;
          const int32_t v = i32 ? bk_sat16(bk_round_shift(a->acc[e], a->shift)) : s16[e];
          if (v > m) m = v;
        }
      dst[px] = (int16_t)(a->relu && m < 0 ? 0 : m);
    }
  }
}

/* A pooled split's path arguments, written by core 0 at the start of scratch. */
static __attribute__((noinline)) const bk_conv_args_t* split_args(const bk_conv_args_t* a, int id) {
  bk_conv_args_t* t = (bk_conv_args_t*)a->scratch;
  if (id == 0) strip(a, t);
  rt_team_barrier();
  return t;
}

/* The path of these arguments on this core. */
static void run_path(const bk_conv_args_t* a, int id) {
  const int nc = bk_team(a->nb_cores);
  switch (path_of(a)) {
    case BK_PATH_HWC:
      bk__hwc_run(a, id, nc);
      break;
    case BK_PATH_CHW2:
      bk__chw2_run(a, id, nc);
      break;
    case BK_PATH_P1X1:
      bk__p1x1_run(a, id, nc);
      break;
    case BK_PATH_C1:
      bk__c1_run(a, id, nc);
      break;
    default:
      if (id < nc) direct_run(a, id, nc);
      break;
  }
}

/* A pooled split's call: the path on the unpooled tile, then (last call) the pooling. */
static __attribute__((noinline)) void split_run(const bk_conv_args_t* call, int id) {
  run_path(split_args(call, id), id);
  if (call->last) {
    const int nc = bk_team(call->nb_cores);
    rt_team_barrier(); /* every core's sums of the tile are in acc */
    if (id < nc) pool_finish(call, id, nc);
  }
}

/* The paths are called last (tail calls): their frames are deep and a cluster core's stack
 * is 1 KB. */
void bk_conv_q16(void* args) {
  const bk_conv_args_t* a = (const bk_conv_args_t*)args;
  const int id = rt_core_id();
  if (pool_split(a))
    split_run(a, id);
  else
    run_path(a, id);
}

uint32_t bk_conv_packed_weights_size(const bk_conv_args_t* a) {
  if (!a) return 0;
  bk_conv_args_t tmp;
  a = path_args(a, &tmp);
  switch (bk__conv_path(a)) {
    case BK_PATH_HWC:
      return bk__hwc_wsize(a);
    case BK_PATH_CHW2:
      return bk__chw2_wsize(a);
    case BK_PATH_C1:
      return bk__c1_wsize(a);
    default:
      return (uint32_t)a->cout * a->cin * a->k * a->k;
  }
}

int bk_conv_pack_weights(const bk_conv_args_t* a, const int16_t* w, int16_t* packed) {
  if (!a || !w || !packed) return BK_ERR_NULL;
  if (a->k == 0 || a->cin == 0 || a->cout == 0) return BK_ERR_SHAPE;
  bk_conv_args_t tmp;
  a = path_args(a, &tmp);
  switch (bk__conv_path(a)) {
    case BK_PATH_HWC:
      bk__hwc_pack(a, w, packed, 0, 1);
      break;
    case BK_PATH_CHW2:
      bk__chw2_pack(a, w, packed, 0, 1);
      break;
    case BK_PATH_C1:
      bk__c1_pack(a, w, packed, 0, 1);
      break;
    default:
      for (uint32_t i = 0; i < (uint32_t)a->cout * a->cin * a->k * a->k; ++i) packed[i] = w[i];
      break;
  }
  return BK_OK;
}
