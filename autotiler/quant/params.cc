#include "quant/params.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "quant/multiplier.h"
#include "quant/qformat.h"

namespace at::quant {

Int8Params quantize_int8(const std::vector<float>& w, const std::vector<float>& b, int rows,
                         float s_in) {
  Int8Params p;
  const size_t per = rows > 0 ? w.size() / size_t(rows) : 0;
  p.weights.resize(w.size());
  p.scale.resize(size_t(rows));
  p.bias.resize(b.size());
  for (int r = 0; r < rows; ++r) {
    double m = 0;
    for (size_t i = 0; i < per; ++i) m = std::max(m, std::fabs(double(w[size_t(r) * per + i])));
    // A channel of zeros, or of weights so small that their scale is no normal float32
    // (dead channels after folding BatchNormalization), quantises to zeros at scale 1.
    const float sw = float(m / 127) >= std::numeric_limits<float>::min() ? float(m / 127) : 1.0f;
    p.scale[size_t(r)] = sw;
    for (size_t i = 0; i < per; ++i) {
      const size_t k = size_t(r) * per + i;
      p.weights[k] =
          int8_t(std::clamp<int64_t>(round_half_away(double(w[k]) / double(sw)), -127, 127));
    }
    if (!b.empty()) {
      const double bs = double(s_in) * double(sw);
      const double q = std::clamp(double(b[size_t(r)]) / bs, -2147483648.0, 2147483647.0);
      p.bias[size_t(r)] = int32_t(round_half_away(q));
    }
  }
  return p;
}

Fixed16Params quantize_fixed16(const std::vector<float>& w, const std::vector<float>& b,
                               int out_frac, double input_factor, int max_frac) {
  Fixed16Params p;
  double m = 0;
  for (float v : w) m = std::max(m, std::fabs(double(v) * input_factor));
  p.frac = std::max(0, std::min(frac_for_range(m), max_frac));
  auto q16 = [](double x) {
    return int16_t(std::clamp<int64_t>(round_half_away(std::clamp(x, -1e9, 1e9)), -32768, 32767));
  };
  p.weights.resize(w.size());
  for (size_t i = 0; i < w.size(); ++i)
    p.weights[i] = q16(std::ldexp(double(w[i]) * input_factor, p.frac));
  p.bias.resize(b.size());
  for (size_t i = 0; i < b.size(); ++i) p.bias[i] = q16(std::ldexp(double(b[i]), out_frac));
  return p;
}

int max_weight_frac(double acc_bound, int in_frac) {
  if (!(acc_bound > 0)) return 15;
  const int total = int(std::floor(30 - std::log2(acc_bound)));
  return std::clamp(total - in_frac, 0, 15);
}

}  // namespace at::quant
