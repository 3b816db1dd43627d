// Reference fixed-point ops: the exact arithmetic every kernel, tiling and generated network
// is checked against, bit for bit. Whole tensors, channel-major int16, no tiling, no tricks.
//
// per_input_channel (GAP8 Fixed16 kernels, see docs/arithmetic.md):
//   out = bias; for each input channel ci in order:
//     out = sat16(((int32)out << N) + dot_ci + (1 << (N-1))) >> N)
// int32:
//   acc = ((int32)bias << N) + sum over all ci and taps; out = sat16((acc + (1 << (N-1))) >> N)
// (for N = 0 the rounding term is 0). Padding is symmetric zero padding of pad pixels.
// Every sum is a wrapping two's-complement 32-bit sum, as on the core (a dot product over a
// 5x5 window can exceed 2^31); shifts are arithmetic.
#pragma once

#include <cstdint>
#include <vector>

#include "ir/graph.h"

namespace at::ref {

int16_t sat16(int32_t v);
// (v + (1 << (n-1))) >> n with an arithmetic shift, 0 rounding term for n == 0.
int32_t round_shift(int32_t v, int n);  // wrapping add of the rounding term

// The geometry of a window op: kernel kh x kw, strides, zero padding per side, and the
// output size (Op::out_h, Op::out_w: ONNX's, with ceil_mode).
struct Window {
  int kh = 1, kw = 1, sh = 1, sw = 1;
  int pad_top = 0, pad_left = 0, pad_bottom = 0, pad_right = 0;
  int ceil_mode = 0;
  int out_h(int h) const;
  int out_w(int w) const;
};
Window window_of(const Op& op);
Window square_window(int k, int stride, int pad);

// The maximum of each window's taps inside the map (padding taps are left out: ONNX pads
// with -inf), for every value type of the references; a window without a tap gives `none`.
template <typename T>
std::vector<T> window_max(const std::vector<T>& in, const Shape& is, const Window& w, T none) {
  const Shape os{is.c, w.out_h(is.h), w.out_w(is.w)};
  std::vector<T> out(size_t(os.elems()));
  for (int c = 0; c < os.c; ++c)
    for (int oy = 0; oy < os.h; ++oy)
      for (int ox = 0; ox < os.w; ++ox) {
        T m = none;
        for (int ky = 0; ky < w.kh; ++ky) {
          const int iy = oy * w.sh - w.pad_top + ky;
          if (iy < 0 || iy >= is.h) continue;
          for (int kx = 0; kx < w.kw; ++kx) {
            const int ix = ox * w.sw - w.pad_left + kx;
            if (ix < 0 || ix >= is.w) continue;
            const T v = in[size_t((int64_t(c) * is.h + iy) * is.w + ix)];
            if (v > m) m = v;
          }
        }
        out[size_t((int64_t(c) * os.h + oy) * os.w + ox)] = m;
      }
  return out;
}

struct ConvParams {
  int k = 1, stride = 1, pad = 0;  // the square, symmetric case; used when win.kh == 0
  Window win{0, 0};                // the general geometry
  int group = 1;                   // weights [cout][cin / group][kh][kw]
  int shift = 0;
  Mode mode = Mode::kPerInputChannel;
};
Shape conv_out_shape(const Shape& in, int cout, int k, int stride, int pad);

// Convolution with its bias as initial value (set_bias + conv). bias may be null (zero).
// weights: [cout][cin][k][k].
std::vector<int16_t> conv(const std::vector<int16_t>& in, const Shape& in_shape,
                          const int16_t* weights, const int16_t* bias, int cout,
                          const ConvParams& p, Shape* out_shape);

// Max pooling, window k, stride s, no padding; output H = (H - k) / s + 1.
Shape pool_out_shape(const Shape& in, int k, int stride);
std::vector<int16_t> max_pool(const std::vector<int16_t>& in, const Shape& in_shape, int k,
                              int stride, Shape* out_shape);
// Max pooling of any window: padding taps are left out (ONNX pads with -inf).
std::vector<int16_t> max_pool(const std::vector<int16_t>& in, const Shape& in_shape,
                              const Window& w, Shape* out_shape);
// Average pooling: per window the exact sum of its n taps (those inside the input; with
// count_include_pad also those in the padding, which add 0, but never beyond the padded
// input), out = floor((sum + floor(n / 2)) / n), as global_avg_pool. n <= 65536.
std::vector<int16_t> avg_pool(const std::vector<int16_t>& in, const Shape& in_shape,
                              const Window& w, bool count_include_pad, Shape* out_shape);

// Global average pool, C x H x W -> C x 1 x 1: per channel, sum = the exact sum of its
// n = H * W values (n <= 65536), out = floor((sum + floor(n / 2)) / n).
std::vector<int16_t> global_avg_pool(const std::vector<int16_t>& in, const Shape& in_shape);

std::vector<int16_t> relu(const std::vector<int16_t>& in);
// x >= 0 ? x : sat16(round_shift(x * a, 15)) with a = alpha_q15(alpha).
int32_t alpha_q15(float alpha);  // round_half_away(alpha * 2^15), clamped to int32
std::vector<int16_t> leaky_relu(const std::vector<int16_t>& in, int32_t a);
// min(max(x, lo), hi) with lo, hi = clip_bound(min, frac), clip_bound(max, frac).
int16_t clip_bound(float v, int frac);  // sat16(round_half_away(v * 2^frac)); +-inf: limits
std::vector<int16_t> clip(const std::vector<int16_t>& in, int16_t lo, int16_t hi);
// The transcendental ops: the real input x = v / 2^frac_in in double, the function in
// double (std::exp), out = sat16(round_half_away(y * 2^frac_out)).
std::vector<int16_t> sigmoid(const std::vector<int16_t>& in, int frac_in, int frac_out);
// Softmax over the channels of each pixel (max subtracted first).
std::vector<int16_t> softmax(const std::vector<int16_t>& in, const Shape& s, int frac_in,
                             int frac_out);
// round(x) with halves away from zero, saturated to int16.
int16_t round_sat16(double x);
// sat16(a + b) elementwise.
std::vector<int16_t> add(const std::vector<int16_t>& a, const std::vector<int16_t>& b);

// Fully connected: in flattened channel-major (c*H*W + y*W + x); weights [nout][nin].
// acc = (bias << N) + sum(in * w) (wrapping 32-bit); out = sat16(round_shift(acc, N)).
// Same in both modes.
std::vector<int16_t> linear(const std::vector<int16_t>& in, const int16_t* weights,
                            const int16_t* bias, int nout, int shift);

// Per-layer checksum of the release: the sum of the tensor's values read as uint16.
uint32_t checksum(const std::vector<int16_t>& t);

}  // namespace at::ref
