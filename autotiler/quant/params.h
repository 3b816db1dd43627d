// Quantised parameters of one node (docs/arithmetic.md): int8 weights per output channel
// with int32 biases, or fixed16 weights with one Q format and int16 biases at the output's.
//
// int8 example: weights of one channel {0.5, -0.25}, input scale 0.1: sw = 0.5 / 127,
// wq = {127, -64}, a bias 0.2 becomes round(0.2 / (0.1 * sw)) = 508.
#pragma once

#include <cstdint>
#include <vector>

namespace at::quant {

struct Int8Params {
  std::vector<int8_t> weights;
  std::vector<int32_t> bias;
  std::vector<float> scale;  // per output channel
};
// w: [rows][...] with rows = output channels; b: [rows] or empty; s_in: the input's scale.
Int8Params quantize_int8(const std::vector<float>& w, const std::vector<float>& b, int rows,
                         float s_in);

struct Fixed16Params {
  std::vector<int16_t> weights, bias;
  int frac = 0;  // the weights' (the bias has the output's)
};
// input_factor multiplies every weight first: the real value of one input LSB over 2^-frac
// (1 except for pixels fed as p / 256 with another pixel scale). The weights' frac is the
// largest that holds max |w|, at most max_frac (the accumulator's headroom, below).
Fixed16Params quantize_fixed16(const std::vector<float>& w, const std::vector<float>& b,
                               int out_frac, double input_factor, int max_frac = 15);

// The largest weight frac whose int32 accumulator holds acc_bound (a bound of the node's
// accumulated real value, bias included) with a bit to spare: acc_bound * 2^(w + in) <=
// 2^30. The 32-bit sum wraps, so only the final value has to fit.
int max_weight_frac(double acc_bound, int in_frac);

}  // namespace at::quant
