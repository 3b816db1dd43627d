#include "quant/tables.h"

#include <algorithm>
#include <cmath>

#include "quant/multiplier.h"

namespace at::quant {

std::array<uint8_t, 256> sigmoid_table(double s_in, bool input_unsigned) {
  std::array<uint8_t, 256> t{};
  for (int i = 0; i < 256; ++i) {
    const int q = input_unsigned ? i : i - 128;
    const double v = 256.0 / (1.0 + std::exp(-(s_in * q)));
    t[size_t(i)] = uint8_t(std::min<int64_t>(255, round_half_away(v)));
  }
  return t;
}

std::array<uint32_t, 256> softmax_exp_table(double s_in) {
  std::array<uint32_t, 256> t{};
  for (int d = 0; d < 256; ++d)
    t[size_t(d)] = uint32_t(round_half_away(65536.0 * std::exp(-(s_in * d))));
  return t;
}

}  // namespace at::quant
