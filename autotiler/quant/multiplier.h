// Real ratios as an integer multiplier and a shift (docs/arithmetic.md, "Multiplier and
// shift"): the one place that turns a scale ratio into the integers the int8 reference and
// the int8 kernels apply, so both always agree.
//
// Example: r = 0.75 = 0.75 * 2^0 -> M = 0.75 * 2^31 = 1610612736, n = 31; requant(10, M, n)
// = (10 * 1610612736 + 2^30) >> 31 = 8 (7.5 rounded up).
#pragma once

#include <cstdint>

namespace at::quant {

struct Multiplier {
  int32_t m = 0;  // 2^30 <= m < 2^31, or smaller only for r < 2^-32 (n = 62), 0 for r = 0
  int n = 0;      // 0..62
};

// Rounds to the nearest integer, halves away from zero (llround).
int64_t round_half_away(double x);

// (M, n) with r ~= M * 2^-n; r must be finite and >= 0.
Multiplier multiplier_shift(double r);

// Two ratios with one shift (add): the larger one's (M, n), the other scaled to that n.
struct Multiplier2 {
  int32_t ma = 0, mb = 0;
  int n = 0;
};
Multiplier2 multiplier_shift2(double ra, double rb);

// (int64(x) * m + rounding) >> n, halves towards +infinity (arithmetic shift).
int64_t requant(int32_t x, Multiplier mul);
int64_t requant2(int32_t a, int32_t b, Multiplier2 mul);

}  // namespace at::quant
