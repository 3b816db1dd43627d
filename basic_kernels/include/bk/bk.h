/*
 * Basic kernels: the unit of computation of the AutoTiler. Every kernel works on data that
 * is already in L1 and is run on every core of a team:
 *
 *     bk_conv_args_t a = {...};
 *     rt_team_fork(8, bk_conv_q16, &a);
 *
 * Each core takes its share of the work from rt_core_id() / rt_nb_cores() according to the
 * parallel scheme: BK_SCHEME_FEATURE splits output channels over the cores, BK_SCHEME_SPATIAL
 * splits output rows. Both give the same bits for any core count 1..8.
 *
 * Data: int16 fixed point, channel-major [c][h][w], per-tensor fractional bits. Arithmetic is
 * exactly that of the reference ops (autotiler/ref/ops.h) in both modes:
 *   BK_MODE_PER_INPUT_CHANNEL: out = bias; per input channel in order
 *       out = sat16((((int32)out << N) + dot + (1 << (N-1))) >> N)
 *   BK_MODE_INT32: acc = ((int32)bias << N) + all products; out = sat16((acc + rnd) >> N)
 * with wrapping 32-bit sums and arithmetic shifts.
 *
 * Names follow bk_<op>[_<variant>]_q16. Arguments live in small structs; bk_*_check()
 * validates them (BK_OK or an error code); bk_*_buffer_size() gives the L1 scratch a call
 * needs, so the tiler can size L1 exactly. Kernels themselves do not re-check arguments.
 */
#ifndef BK_BK_H
#define BK_BK_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  BK_OK = 0,
  BK_ERR_NULL = -1,    /* a required pointer is NULL */
  BK_ERR_SHAPE = -2,   /* sizes inconsistent (e.g. output larger than the input allows) */
  BK_ERR_PARAM = -3,   /* kernel size, stride, padding, shift or mode out of range */
  BK_ERR_SCRATCH = -4, /* scratch buffer missing where bk_*_buffer_size() says one is needed */
} bk_status_t;

typedef enum { BK_MODE_PER_INPUT_CHANNEL = 0, BK_MODE_INT32 = 1 } bk_mode_t;
typedef enum { BK_SCHEME_FEATURE = 0, BK_SCHEME_SPATIAL = 1 } bk_scheme_t;

/* ---- set-bias: out[c][*] = bias[c] ----------------------------------------------------- */
typedef struct {
  int16_t* out;        /* [c][hw] */
  const int16_t* bias; /* [c] */
  uint16_t c;
  uint32_t hw; /* pixels per channel */
} bk_setbias_args_t;
int bk_setbias_check(const bk_setbias_args_t* a);
void bk_setbias_q16(void* args);

/* ---- convolution KxK (+ optional fused ReLU and max-pool) on one tile ---------------------
 * The input tile holds rows/cols of the input map actually present in L2; pad_* say how
 * many virtual zero rows/cols lie beyond the tile on each side (non-zero only where the tile
 * touches the border of the map). Output pixel (oy, ox) reads input rows
 * oy*stride - pad_top .. + k-1 of the tile. Requirements: out_h <= (pad_top + in_h +
 * pad_bottom - k) / stride + 1, likewise for w.
 *
 * K_in tiling: a layer's input channels may be fed in several calls over the same output
 * tile. first = this call starts from the bias (else it continues from the state left by
 * the previous call); last = this call finishes the output (ReLU, pooling, and in int32 mode
 * the final rounding). In int32 mode a split over input channels (first && last not both
 * set) keeps the 32-bit partial sums in acc[cout][out_h][out_w]; in per_input_channel mode
 * the int16 state lives in out itself. Both modes split exactly: the per_input_channel
 * state is an int16 after every input channel, whichever call takes the next one.
 *
 * Fused max-pool (pool_k > 0): out receives the pooled map, out_h/out_w are the conv
 * output's sizes and the pooled sizes are (out_h - pool_k) / pool_stride + 1. With
 * first && last the pre-pool rows are kept in scratch (bk_conv_buffer_size() bytes). With
 * a K_in split the state of the whole conv tile lives in acc across the calls (int32 mode:
 * the 32-bit sums as above; per_input_channel: the int16 state [cout][out_h][out_w] in
 * acc's bytes), out is written by the last call only, which finishes every conv value
 * (rounding, saturation), pools and applies ReLU. bk_conv_acc_size() gives acc's bytes. */
typedef struct {
  const int16_t* in;   /* [cin][in_h][in_w] */
  const int16_t* w;    /* [cout][cin][k][k] */
  const int16_t* bias; /* [cout], read when first */
  int16_t* out;        /* [cout][out_h][out_w], or pooled sizes when pool_k > 0 */
  int32_t* acc;        /* bk_conv_acc_size() bytes (a split in int32 mode, or pooled), or NULL */
  void* scratch;       /* bk_conv_buffer_size() bytes, or NULL when that is 0 */
  uint16_t cin, in_h, in_w;
  uint16_t cout, out_h, out_w;
  uint8_t k, stride;
  uint8_t pad_top, pad_bottom, pad_left, pad_right;
  uint8_t shift;  /* N, 0..31 */
  uint8_t mode;   /* bk_mode_t */
  uint8_t scheme; /* bk_scheme_t */
  uint8_t first, last;
  uint8_t relu;                /* ReLU at the end of the last call */
  uint8_t pool_k, pool_stride; /* 0: no pooling */
  uint8_t nb_cores;            /* team size the scratch is sized for (rt_nb_cores() at run time) */
  uint8_t w_packed; /* 0: w is [cout][cin][k][k]; 1: w is already in the kernel's layout, as
                       written by bk_conv_pack_weights() for the same arguments (no re-layout
                       at run time, less scratch) */
} bk_conv_args_t;
int bk_conv_check(const bk_conv_args_t* a);
uint32_t bk_conv_buffer_size(const bk_conv_args_t* a);
/* Bytes acc must hold: 0 for first && last; 4 * cout * out_h * out_w in int32 mode; 2 * that
 * count in per_input_channel mode with pooling; 0 in per_input_channel mode without. */
uint32_t bk_conv_acc_size(const bk_conv_args_t* a);
void bk_conv_q16(void* args);
/* Which implementation bk_conv_q16 runs for these arguments: 0 direct loops, 1 HWC (SIMD
 * over channel or kx pairs), 2 CHW2 (kx pairs on a padded CHW tile), 3 1x1, 4 one input
 * channel 5x5/2 + 2x2 pool. The tiler keys its cost model on it (the paths cost differently). */
int bk_conv_path(const bk_conv_args_t* a);
/* Packed weights for a call with these arguments (mode, k, stride, cin, cout and shift
 * decide the layout; w_packed is ignored): size in int16 elements, and the packing itself
 * from [cout][cin][k][k], single-threaded (for the code generator, once per weight tile, on
 * the host). The size may exceed cout*cin*k*k (zero padding, paired forms). */
uint32_t bk_conv_packed_weights_size(const bk_conv_args_t* a);
int bk_conv_pack_weights(const bk_conv_args_t* a, const int16_t* w, int16_t* packed);

/* ---- max-pool (window pool_k, stride pool_stride, no padding), optional ReLU ------------ */
typedef struct {
  const int16_t* in; /* [c][in_h][in_w] */
  int16_t* out;      /* [c][out_h][out_w] */
  uint16_t c, in_h, in_w, out_h, out_w;
  uint8_t k, stride;
  uint8_t relu;
  uint8_t scheme;
} bk_maxpool_args_t;
int bk_maxpool_check(const bk_maxpool_args_t* a);
void bk_maxpool_q16(void* args);

/* ---- global average pool: per channel, the rounded mean of its n = H * W values ---------
 * out[c] = floor((sum + floor(n / 2)) / n), sum the exact int32 sum of in[c][0..n) (n is at
 * most BK_GLOBAL_AVGPOOL_MAX_N, so the sum cannot wrap). Channels are split over the team;
 * no scratch (bk_global_avgpool_buffer_size() is 0). */
#define BK_GLOBAL_AVGPOOL_MAX_N 65536u
typedef struct {
  const int16_t* in; /* [c][n] */
  int16_t* out;      /* [c] */
  uint16_t c;
  uint32_t n; /* values per channel */
} bk_global_avgpool_args_t;
int bk_global_avgpool_check(const bk_global_avgpool_args_t* a);
uint32_t bk_global_avgpool_buffer_size(const bk_global_avgpool_args_t* a);
void bk_global_avgpool_q16(void* args);

/* ---- element-wise: ReLU, saturating add, add + ReLU (in place allowed: out == in) ------- */
typedef struct {
  const int16_t* in;  /* [n] */
  const int16_t* in2; /* [n], add only */
  int16_t* out;       /* [n] */
  uint32_t n;
  uint8_t relu; /* add: clamp at 0 after the add */
} bk_eltwise_args_t;
int bk_relu_check(const bk_eltwise_args_t* a);
int bk_add_check(const bk_eltwise_args_t* a);
void bk_relu_q16(void* args);
void bk_add_q16(void* args);

/* ---- linear (fully connected) ---------------------------------------------------------
 * out[o] = sat16(round((bias[o] << N) + sum_i in[i] * w[o][i]) >> N), same in both modes.
 * BK_LINEAR_OVER_OUTPUTS splits outputs over the cores; BK_LINEAR_OVER_INPUTS splits the
 * inputs of every output and reduces the per-core partial sums (scratch) after a barrier.
 * Inputs may be fed in several calls (first/last) with the 32-bit sums kept in acc[nout]. */
typedef enum { BK_LINEAR_OVER_OUTPUTS = 0, BK_LINEAR_OVER_INPUTS = 1 } bk_linear_scheme_t;
typedef struct {
  const int16_t* in;   /* [nin] (this call's slice of the inputs) */
  const int16_t* w;    /* [nout][w_stride]: row o holds this call's nin weights first */
  const int16_t* bias; /* [nout], read when first */
  int16_t* out;        /* [nout], written when last */
  int32_t* acc;        /* [nout] when not (first && last), else NULL */
  void* scratch;       /* bk_linear_buffer_size() bytes, or NULL when that is 0 */
  uint32_t nin;
  uint32_t w_stride; /* elements between rows of w (>= nin) */
  uint16_t nout;
  uint8_t shift;
  uint8_t scheme; /* bk_linear_scheme_t */
  uint8_t first, last;
  uint8_t relu;
  uint8_t nb_cores;
} bk_linear_args_t;
int bk_linear_check(const bk_linear_args_t* a);
uint32_t bk_linear_buffer_size(const bk_linear_args_t* a);
void bk_linear_q16(void* args);

#ifdef __cplusplus
}
#endif

#endif /* BK_BK_H */
