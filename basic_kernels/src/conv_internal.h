/* Convolution paths, shared by conv.c (dispatch, checks, sizes) and one file per path. */
#ifndef BK_CONV_INTERNAL_H
#define BK_CONV_INTERNAL_H

#include "bk/xpulp.h"
#include "bk_internal.h"

/* How a convolution call is computed; a pure function of the arguments, the same on the
 * host and on GAP8, so that bk_conv_buffer_size() is the same for both. */
typedef enum {
  BK_PATH_DIRECT = 0, /* portable direct loops, no scratch but the pool rows */
  BK_PATH_HWC = 1,    /* int32 (and one-channel per_input_channel): SIMD over ci or kx pairs */
  BK_PATH_CHW2 = 2,   /* per_input_channel: padded CHW tile, weights as SIMD pairs (over kx) */
  BK_PATH_P1X1 = 3,   /* per_input_channel 1x1: straight from the tile, p.mac per product */
  BK_PATH_C1 = 4,     /* one input channel, 5x5/2 + pool 2x2/2: rows in vertical pairs */
} bk_conv_path_t;

bk_conv_path_t bk__conv_path(const bk_conv_args_t* a);
uint32_t bk__conv_team(const bk_conv_args_t* a);

int bk__hwc_applies(const bk_conv_args_t* a);
uint32_t bk__hwc_scratch(const bk_conv_args_t* a);
uint32_t bk__hwc_wsize(const bk_conv_args_t* a);
void bk__hwc_pack(const bk_conv_args_t* a, const int16_t* src, int16_t* dst, int id, int nc);
uint32_t bk__chw2_wsize(const bk_conv_args_t* a);
void bk__chw2_pack(const bk_conv_args_t* a, const int16_t* src, int16_t* dst, int id, int nc);
void bk__hwc_run(const bk_conv_args_t* a, int id, int nc);
uint32_t bk__chw2_scratch(const bk_conv_args_t* a);
void bk__chw2_run(const bk_conv_args_t* a, int id, int nc);
void bk__p1x1_run(const bk_conv_args_t* a, int id, int nc);
int bk__c1_applies(const bk_conv_args_t* a);
uint32_t bk__c1_scratch(const bk_conv_args_t* a);
uint32_t bk__c1_wsize(const bk_conv_args_t* a);
void bk__c1_pack(const bk_conv_args_t* a, const int16_t* src, int16_t* dst, int id, int nc);
void bk__c1_run(const bk_conv_args_t* a, int id, int nc);

/* The end of an output value: int32 partial sum v -> int16, with ReLU. */
static inline int16_t bk__conv_fin(const bk_conv_args_t* a, int32_t v) {
  v = bk_sat16(bk_round_shift(v, a->shift));
  if (a->relu && v < 0) v = 0;
  return (int16_t)v;
}

/* Max over a pool_k x pool_k window of rows (pool_k rows of w values, row stride w). */
static inline void bk__pool_rows(const int16_t* rows, uint32_t w, uint32_t pk, uint32_t ps,
                                 uint32_t pw, int16_t* dst) {
  if (pk == 2 && ps == 2 && (w & 1u) == 0 && ((uintptr_t)rows & 3u) == 0) {
    /* 2x2/2 on word-aligned rows: one pv.max.h of the two rows' words, then its halves. */
    for (uint32_t px = 0; px < pw; ++px) {
      const bk_v2_t m = bk_max2(bk_ld2(rows + 2 * px), bk_ld2(rows + w + 2 * px));
      dst[px] = (int16_t)bk_max((int16_t)(m & 0xFFFFu), (int32_t)m >> 16);
    }
    return;
  }
  for (uint32_t px = 0; px < pw; ++px) {
    int16_t m = INT16_MIN;
    for (uint32_t j = 0; j < pk; ++j)
      for (uint32_t i = 0; i < pk; ++i) {
        int16_t v = rows[j * w + px * ps + i];
        if (v > m) m = v;
      }
    dst[px] = m;
  }
}

static inline uint32_t bk__pooled(uint32_t n, uint32_t pk, uint32_t ps) {
  return (n - pk) / ps + 1;
}

#endif /* BK_CONV_INTERNAL_H */
