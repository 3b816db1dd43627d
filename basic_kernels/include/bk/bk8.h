/*
 * int8 basic kernels: the same contract as bk.h (data already in L1, run by every core of a
 * team, `rt_team_fork(n, bk8_conv, &args)`, both parallel schemes, any team size 1..8, the
 * same bits for all of them), for the int8 arithmetic of docs/arithmetic.md:
 *
 *   activations int8 [-128,127] or uint8 [0,255], weights int8, bias int32;
 *   acc = bias[c] + sum x * w                          (wrapping int32; padding taps are 0)
 *   out = clamp((int64(acc) * M[c] + 2^(n[c]-1)) >> n[c], lo, hi)   (no rounding term for n 0)
 *
 * with [lo, hi] the output type's range intersected with the fused activation (ReLU: lo =
 * 0; Clip(a, b): the quantised bounds), inside [-128, 127] (int8 out) or [0, 255] (uint8
 * out). Outputs are stored as bytes (int8_t or uint8_t, the type the clamp implies).
 *
 * Layout: tensors are channel-major [c][h][w], as the Fixed16 kernels and the reference
 * executor; kernels that reduce over input channels re-lay the tile out in L1 scratch as
 * HWC (channels innermost, 4 to a word) themselves (docs/kernels.md, "int8").
 *
 * Names are bk8_<op>; every kernel takes one void* to its argument struct. bk8_*_check()
 * returns BK_OK or a bk_status_t error; bk8_*_buffer_size() the exact L1 scratch bytes.
 */
#ifndef BK_BK8_H
#define BK_BK8_H

#include <stdint.h>

#include "bk/bk.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Per-channel requantisation: out = clamp(rshift_round(int64(acc) * m[c], n[c]), lo, hi). */
typedef struct {
  const int32_t* m; /* [channels], 0 <= m < 2^31 */
  const uint8_t* n; /* [channels], 0..62 */
  int16_t lo, hi;   /* inside [-128, 127] or [0, 255] */
} bk8_requant_t;

/* ---- convolution kh x kw (+ fused max-pool) on one tile ---------------------------------
 * As bk_conv_args_t: the tile holds the input rows/cols present; pad_* are virtual zero
 * rows/cols beyond it (the tile says which borders are padded). Output pixel (oy, ox)
 * reads tile rows oy*stride_h - pad_top .. + kh-1 and cols ox*stride_w - pad_left ...
 * K_in split: first = start from the bias, last = requantise; in between the int32 sums
 * live in acc[cout][out_h][out_w]. depthwise: output channel co reads input channel co / m
 * only (channel multiplier m = cout / cin, w is [cout][kh][kw]), first && last. Fused max-pool
 * (pool_k > 0): out receives the pooled map; the requantisation is non-decreasing, so the
 * kernels pool the int32 sums and requantise once per pooled output (the same bits). With a
 * K_in split the sums of the whole conv tile stay in acc and the last call pools them. */
typedef struct {
  const void* in;      /* [cin][in_h][in_w], int8 or uint8 (in_unsigned) */
  const int8_t* w;     /* [cout][cin][kh][kw] (w_packed 0) or bk8_conv_pack_weights() */
  const int32_t* bias; /* [cout], read when first; NULL = 0 */
  bk8_requant_t q;     /* per output channel, used when last */
  void* out;           /* [cout][out_h][out_w] bytes, or the pooled sizes */
  int32_t* acc;        /* bk8_conv_acc_size() bytes when not (first && last), else NULL */
  void* scratch;       /* bk8_conv_buffer_size() bytes (4-byte aligned), or NULL when 0 */
  uint16_t cin, in_h, in_w;
  uint16_t cout, out_h, out_w;
  uint8_t kh, kw, stride_h, stride_w;
  uint8_t pad_top, pad_bottom, pad_left, pad_right;
  uint8_t in_unsigned; /* 1: in is uint8 (camera pixels, outputs of ReLU) */
  uint8_t depthwise;
  uint8_t scheme; /* bk_scheme_t */
  uint8_t first, last;
  uint8_t pool_k, pool_stride;
  uint8_t nb_cores; /* team size the scratch is sized for */
  uint8_t w_packed;
} bk8_conv_args_t;
int bk8_conv_check(const bk8_conv_args_t* a);
uint32_t bk8_conv_buffer_size(const bk8_conv_args_t* a);
/* Bytes acc must hold: 0 for first && last, else 4 * cout * out_h * out_w (pooled or not). */
uint32_t bk8_conv_acc_size(const bk8_conv_args_t* a);
void bk8_conv(void* args);
/* Weights in the layout the chosen path reads (bytes), packed once on the host. */
uint32_t bk8_conv_packed_weights_size(const bk8_conv_args_t* a);
int bk8_conv_pack_weights(const bk8_conv_args_t* a, const int8_t* w, int8_t* packed);

/* ---- pooling (window kh x kw, strides sh, sw; pad_* virtual rows/cols beyond the tile) --
 * The last row or column of windows may hang beyond the padding by less than the stride
 * (ceil_mode), each window starting inside the map or the top / left padding.
 * max: the maximum of the window's taps inside the map (padding taps are ignored), scale
 * and type unchanged, clamped to [lo, hi] (a fused ReLU/Clip);
 * avg: sum = the int32 sum of the taps inside the map, cnt = the number of those taps, or
 * with count_include_pad of the window's taps inside the padded map (kh*kw but for a
 * window hanging beyond it), out = clamp(requant(sum, m[cnt], n[cnt]), lo, hi); m and n
 * have kh*kw + 1 entries (index 0 unused), the multipliers of (s_in / s_out) / cnt. */
typedef enum { BK8_POOL_MAX = 0, BK8_POOL_AVG = 1 } bk8_pool_kind_t;
typedef struct {
  const void* in; /* [c][in_h][in_w] */
  void* out;      /* [c][out_h][out_w] */
  uint16_t c, in_h, in_w, out_h, out_w;
  uint8_t kh, kw, sh, sw;
  uint8_t pad_top, pad_bottom, pad_left, pad_right;
  uint8_t kind; /* bk8_pool_kind_t */
  uint8_t count_include_pad;
  uint8_t in_unsigned;
  uint8_t scheme;
  bk8_requant_t q; /* avg: m/n by tap count; max: only lo/hi */
} bk8_pool_args_t;
int bk8_pool_check(const bk8_pool_args_t* a);
void bk8_pool(void* args);

/* ---- global average pool: per channel, sum of n values (exact in int32 for n <= 2^23),
 * out = clamp(rshift_round(int64(sum) * m, sh), lo, hi), one multiplier for the tensor. */
typedef struct {
  const void* in; /* [c][n] */
  void* out;      /* [c] */
  uint16_t c;
  uint32_t n;
  uint8_t in_unsigned;
  int32_t m;
  uint8_t sh;
  int16_t lo, hi;
} bk8_global_avgpool_args_t;
int bk8_global_avgpool_check(const bk8_global_avgpool_args_t* a);
void bk8_global_avgpool(void* args);

/* ---- add with two input scales: out = clamp(rshift_round(int64(a) * ma + int64(b) * mb,
 * sh), lo, hi); in place allowed (out == in or in2). hw > 0: in2 is a per-channel constant
 * [n / hw] broadcast over the hw values of each channel of in. */
typedef struct {
  const void* in;
  const void* in2;
  void* out;
  uint32_t n;
  uint32_t hw;
  uint8_t in_unsigned, in2_unsigned;
  int32_t ma, mb;
  uint8_t sh; /* 0..62 */
  int16_t lo, hi;
} bk8_add_args_t;
int bk8_add_check(const bk8_add_args_t* a);
void bk8_add(void* args);

/* ---- element-wise activation, not fused: out = clamp(requant(q, m, sh), lo, hi) (ReLU,
 * Clip, a rescaling), or LeakyRelu: q >= 0 ? requant(q, m, sh) : requant(q, mn, shn),
 * negated when neg_negate (alpha < 0), then the clamp. In place allowed. */
typedef enum { BK8_ACT_REQUANT = 0, BK8_ACT_LEAKY = 1 } bk8_act_kind_t;
typedef struct {
  const void* in;
  void* out;
  uint32_t n;
  uint8_t kind; /* bk8_act_kind_t */
  uint8_t in_unsigned;
  uint8_t neg_negate;
  int32_t m, mn;
  uint8_t sh, shn;
  int16_t lo, hi;
} bk8_act_args_t;
int bk8_act_check(const bk8_act_args_t* a);
void bk8_act(void* args);

/* ---- sigmoid: out = table[q + 128] (int8 input) or table[q] (uint8), uint8 output of
 * scale 1/256; the 256-entry table is built from the input scale when the graph is
 * quantised. In place allowed. */
typedef struct {
  const void* in;
  uint8_t* out;
  const uint8_t* table; /* [256] */
  uint32_t n;
  uint8_t in_unsigned;
} bk8_sigmoid_args_t;
int bk8_sigmoid_check(const bk8_sigmoid_args_t* a);
void bk8_sigmoid(void* args);

/* ---- softmax over c channels at each of hw positions ([c][hw], uint8 output of scale
 * 1/256): m = max q_i, d_i = m - q_i, sum = sum of e[d_i] (uint32), inv = floor(2^47 / sum),
 * out_i = min(255, (e[d_i] * inv + 2^38) >> 39). e[256] from the input scale (e[0] =
 * 65536). Positions are split over the cores. */
typedef struct {
  const void* in;
  uint8_t* out;
  const uint32_t* e; /* [256] */
  uint32_t c, hw;
  uint8_t in_unsigned;
} bk8_softmax_args_t;
int bk8_softmax_check(const bk8_softmax_args_t* a);
void bk8_softmax(void* args);

/* ---- linear: acc[o] = bias[o] + sum_i in[i] * w[o][i], requantised per output ---------
 * BK_LINEAR_OVER_OUTPUTS splits outputs over the cores; BK_LINEAR_OVER_INPUTS splits the
 * inputs and reduces per-core partial sums (scratch) after a barrier. Inputs may come in
 * several calls (first/last) with the sums in acc[nout]. */
typedef struct {
  const void* in;      /* [nin] */
  const int8_t* w;     /* [nout][w_stride] */
  const int32_t* bias; /* [nout], read when first; NULL = 0 */
  bk8_requant_t q;     /* [nout], used when last */
  void* out;           /* [nout] bytes, when last */
  int32_t* acc;        /* [nout] when not (first && last) */
  void* scratch;       /* bk8_linear_buffer_size() bytes */
  uint32_t nin, w_stride;
  uint16_t nout;
  uint8_t in_unsigned;
  uint8_t scheme; /* bk_linear_scheme_t */
  uint8_t first, last;
  uint8_t nb_cores;
} bk8_linear_args_t;
int bk8_linear_check(const bk8_linear_args_t* a);
uint32_t bk8_linear_buffer_size(const bk8_linear_args_t* a);
void bk8_linear(void* args);

#ifdef __cplusplus
}
#endif

#endif /* BK_BK8_H */
