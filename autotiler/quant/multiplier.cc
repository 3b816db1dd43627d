#include "quant/multiplier.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace at::quant {
namespace {

constexpr int64_t kTwo31 = int64_t(1) << 31;

int64_t rounding(int n) {
  return n > 0 ? int64_t(1) << (n - 1) : 0;
}

}  // namespace

int64_t round_half_away(double x) {
  return std::llround(x);
}

Multiplier multiplier_shift(double r) {
  assert(std::isfinite(r) && r >= 0);
  if (r == 0) return {};
  int e = 0;
  const double f = std::frexp(r, &e);  // r = f * 2^e, 0.5 <= f < 1
  int64_t m = round_half_away(std::ldexp(f, 31));
  int n = 31 - e;
  if (m == kTwo31) {
    m = kTwo31 / 2;
    --n;
  }
  // Ratios of 2^31 and more: any non-zero input saturates every 8-bit range either way.
  if (n < 0) return {int32_t(kTwo31 - 1), 0};
  if (n > 62) return {int32_t(round_half_away(std::ldexp(r, 62))), 62};
  return {int32_t(m), n};
}

Multiplier2 multiplier_shift2(double ra, double rb) {
  const bool a_larger = ra >= rb;
  const Multiplier big = multiplier_shift(a_larger ? ra : rb);
  const double other = a_larger ? rb : ra;
  Multiplier2 out;
  out.n = big.n;
  int32_t small = 0;
  if (big.n == 0) {
    // Rule 3 (saturating): both as plain integers, at most 2^31 - 1.
    const double big_r = a_larger ? ra : rb;
    const int32_t b = int32_t(
        std::min<double>(double(round_half_away(std::min(big_r, 4e18))), double(kTwo31 - 1)));
    small = int32_t(
        std::min<double>(double(round_half_away(std::min(other, 4e18))), double(kTwo31 - 1)));
    out.ma = a_larger ? b : small;
    out.mb = a_larger ? small : b;
    return out;
  }
  small = int32_t(std::min<int64_t>(round_half_away(std::ldexp(other, big.n)), big.m));
  out.ma = a_larger ? big.m : small;
  out.mb = a_larger ? small : big.m;
  return out;
}

int64_t requant(int32_t x, Multiplier mul) {
  return (int64_t(x) * mul.m + rounding(mul.n)) >> mul.n;
}

int64_t requant2(int32_t a, int32_t b, Multiplier2 mul) {
  return (int64_t(a) * mul.ma + int64_t(b) * mul.mb + rounding(mul.n)) >> mul.n;
}

}  // namespace at::quant
