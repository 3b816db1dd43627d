// The integer reference of the int8 scheme: the exact arithmetic of docs/arithmetic.md
// ("int8 arithmetic") that every int8 kernel, tiling and generated network is checked
// against, bit for bit. Whole tensors, channel-major, no tiling, no tricks.
//
// 8-bit activations are held as int32 values in [-128, 127] (int8) or [0, 255] (uint8);
// weights are int8, biases int32. The real-valued factors arrive as multipliers and tables
// built by autotiler/quant/ (multiplier.h, tables.h), never as floats.
//
// Example (conv 1x1, one channel, r = s_in * sw / s_out = 0.75, ReLU): acc = bias 2 +
// 3 * 4 = 14, requant(14) = (14 * 0.75 * 2^31 + 2^30) >> 31 = 11 (10.5 rounds up).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "ir/graph.h"
#include "quant/multiplier.h"
#include "ref/ops.h"

namespace at::ref::int8 {

using Values = std::vector<int32_t>;

// The clamp of an op's output: its type's range intersected with a fused ReLU or Clip.
struct Clamp {
  int32_t lo = -128, hi = 127;
};
Clamp type_clamp(bool is_unsigned);  // [-128, 127] or [0, 255]
// ReLU: lo = max(lo, 0).
Clamp with_relu(Clamp c);
// Clip(a, b) at scale s: lo = max(lo, round_half_away(a / s)), hi = min(hi, ...(b / s));
// an infinite bound is no bound.
Clamp with_clip(Clamp c, float a, float b, double s);

int32_t clamp(int64_t v, Clamp c);

// q = clamp(round_half_away(x / s)) of a real value (a float input tensor).
int32_t quantize(double x, double s, Clamp c);

// Convolution: weights [cout][cin / group][kh][kw] int8, bias [cout] int32 (may be null:
// 0), one multiplier per output channel. Any group dividing cin and cout (output channel co
// reads the input channels of group co / (cout / group)).
Values conv(const Values& in, const Shape& in_shape, const int8_t* weights, const int32_t* bias,
            int cout, const Window& win, int group, const std::vector<quant::Multiplier>& mult,
            Clamp c, Shape* out_shape);

// Fully connected on the input flattened channel-major; weights [nout][nin].
Values linear(const Values& in, const int8_t* weights, const int32_t* bias, int nout,
              const std::vector<quant::Multiplier>& mult, Clamp c);

// Max over the window's in-image taps (padding taps are left out), then the clamp.
Values max_pool(const Values& in, const Shape& in_shape, const Window& win, Clamp c,
                Shape* out_shape);

// Per window: sum of the in-image taps, cnt = the float reference's divisor (the window
// inside the padded input with count_include_pad, else its in-image taps);
// out = clamp(requant(sum, multiplier_shift(ratio / cnt))), ratio = s_in / s_out.
Values avg_pool(const Values& in, const Shape& in_shape, const Window& win, bool count_include_pad,
                double ratio, Clamp c, Shape* out_shape);
// The average pool over the whole map, C x H x W -> C x 1 x 1 (cnt = H * W).
Values global_avg_pool(const Values& in, const Shape& in_shape, double ratio, Clamp c);

// The multiplier of ratio / cnt (what the pools use for a divisor cnt).
quant::Multiplier pool_multiplier(double ratio, int64_t cnt);

// clamp((a * Ma + b * Mb + rounding) >> n); b broadcast per channel when b has c values.
Values add(const Values& a, const Values& b, const Shape& s, quant::Multiplier2 m, Clamp c);

// clamp(requant(q)): a standalone ReLU or Clip (and any change of scale or type).
Values requantize(const Values& in, quant::Multiplier m, Clamp c);

// q >= 0 ? requant(q, pos) : requant(q, neg) (negated when negate), then the clamp.
Values leaky_relu(const Values& in, quant::Multiplier pos, quant::Multiplier neg, bool negate,
                  Clamp c);

// T[q + 128] (int8 input) or T[q] (uint8 input): quant::sigmoid_table.
Values sigmoid(const Values& in, const std::array<uint8_t, 256>& table, bool input_unsigned);

// Softmax over the channels at each position with the exp table E (quant::softmax_exp_table):
// m = max, sum = sum E[m - q], inv = floor(2^47 / sum), out = min(255, (E * inv + 2^38) >> 39).
Values softmax(const Values& in, const Shape& s, const std::array<uint32_t, 256>& exp_table);

// Channel concatenation, input k requantised by mult[k] (the identity when its scale is the
// output's) and clamped.
Values concat(const std::vector<const Values*>& ins, const std::vector<Shape>& shapes,
              const std::vector<quant::Multiplier>& mult, Clamp c, Shape* out_shape);

// Channels [begin, end).
Values slice(const Values& in, const Shape& s, int begin, int end, Shape* out_shape);

}  // namespace at::ref::int8
