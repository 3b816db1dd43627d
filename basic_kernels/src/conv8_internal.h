/* int8 convolution paths, shared by conv8.c (checks, sizes, dispatch) and one file per
 * path. */
#ifndef BK8_CONV_INTERNAL_H
#define BK8_CONV_INTERNAL_H

#include "bk8_internal.h"

/* A pure function of the arguments, the same on the host and on GAP8. */
typedef enum {
  BK8_PATH_HWC = 0, /* several input channels: HWC tile in scratch, 4 channels per word */
  BK8_PATH_ROW = 1, /* one input channel per output (cin 1, depthwise): padded rows, kx words */
} bk8_conv_path_t;

bk8_conv_path_t bk8__conv_path(const bk8_conv_args_t* a);
uint32_t bk8__conv_team(const bk8_conv_args_t* a);

uint32_t bk8__hwc_scratch(const bk8_conv_args_t* a);
uint32_t bk8__hwc_wsize(const bk8_conv_args_t* a);
void bk8__hwc_pack(const bk8_conv_args_t* a, const int8_t* src, int8_t* dst, int id, int nc);
void bk8__hwc_run(const bk8_conv_args_t* a, int id, int nc);

/* n words d[0], d[dstep], ... of the bytes s[0..3][i * sstep] (NULL: a zero byte), the one
 * of s[0] lowest; d 4-byte aligned. */
void bk8__pack4(uint8_t* d, const uint8_t* const s[4], uint32_t n, uint32_t dstep, uint32_t sstep);

uint32_t bk8__row_scratch(const bk8_conv_args_t* a);
uint32_t bk8__row_wsize(const bk8_conv_args_t* a);
void bk8__row_pack(const bk8_conv_args_t* a, const int8_t* src, int8_t* dst, int id, int nc);
void bk8__row_run(const bk8_conv_args_t* a, int id, int nc);

/* The first layer's V view (conv8_c1v.c). Its weights: the ROW path's W of the channel,
 * then at BK8_C1V_WOFF the 5 V words. */
#define BK8_C1V_WOFF 160u /* 4 offsets x 5 rows x 2 words */
int bk8__c1v_applies(const bk8_conv_args_t* a);
uint32_t bk8__c1v_words(const bk8_conv_args_t* a); /* words per V row */
/* V rows [0, rows) (the team's share) from the padded rows x (wpe bytes apart). */
void bk8__c1v_relayout(const uint8_t* x, uint32_t wpe, uint32_t* v, uint32_t vw, uint32_t rows,
                       int id, int nc);
/* Pooled row r of one channel (w: its packed weights), requantised with rq (fast) into o;
 * spill: o[pw .. pw+2] may be written (the caller writes them afterwards). */
void bk8__c1v_pool_row(const uint32_t* v, uint32_t vw, const uint8_t* x, uint32_t wpe,
                       const uint8_t* w, uint32_t r, int32_t b, const bk8_rq_t* rq, int32_t lo,
                       int32_t hi, int u, uint8_t* o, uint32_t pw, int spill);

static inline uint32_t bk8__pooled(uint32_t n, uint32_t pk, uint32_t ps) {
  return (n - pk) / ps + 1;
}

/* The end of a value: the int32 sum -> the clamped output byte. */
static inline void bk8__put(void* out, uint32_t i, int32_t v) {
  ((uint8_t*)out)[i] = (uint8_t)v;
}

#endif /* BK8_CONV_INTERNAL_H */
