// The 256-entry tables of the int8 Sigmoid and Softmax (docs/arithmetic.md), built from the
// input's scale when a graph is quantised or generated; the target only looks them up.
#pragma once

#include <array>
#include <cstdint>

namespace at::quant {

// Indexed by the input value q + 128 (int8) or q (uint8): the uint8 output of scale 1/256,
// min(255, round_half_away(256 / (1 + exp(-s_in * q)))). Entries outside the input type's
// range are 0.
std::array<uint8_t, 256> sigmoid_table(double s_in, bool input_unsigned);

// Indexed by d = max - q (0..255): round_half_away(65536 * exp(-s_in * d)); E[0] = 65536.
std::array<uint32_t, 256> softmax_exp_table(double s_in);

}  // namespace at::quant
