#include "quant/multiplier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace at::quant {
namespace {

constexpr int64_t kTwo30 = int64_t(1) << 30;
constexpr int64_t kTwo31 = int64_t(1) << 31;

TEST(Multiplier, WorkedExamples) {
  // r = 0.75: M = 0.75 * 2^31, n = 31 (the header's example).
  Multiplier m = multiplier_shift(0.75);
  EXPECT_EQ(m.m, 1610612736);
  EXPECT_EQ(m.n, 31);
  EXPECT_EQ(requant(10, m), 8);    // 7.5 rounds up
  EXPECT_EQ(requant(-10, m), -7);  // -7.5 rounds up too
  // r = 1: M = 2^30, n = 30, the identity.
  m = multiplier_shift(1.0);
  EXPECT_EQ(m.m, kTwo30);
  EXPECT_EQ(m.n, 30);
  for (int x : {-128, -1, 0, 1, 127, 255, 2147483647, -2147483647 - 1}) EXPECT_EQ(requant(x, m), x);
  // r = 1/2: 3 -> 2, -3 -> -1, -5 -> -2 (docs/arithmetic.md).
  m = multiplier_shift(0.5);
  EXPECT_EQ(requant(3, m), 2);
  EXPECT_EQ(requant(-3, m), -1);
  EXPECT_EQ(requant(-5, m), -2);
}

TEST(Multiplier, Zero) {
  const Multiplier m = multiplier_shift(0.0);
  EXPECT_EQ(m.m, 0);
  EXPECT_EQ(m.n, 0);
  EXPECT_EQ(requant(123456, m), 0);
}

TEST(Multiplier, MantissaRoundingUpToTwo31MovesTheShift) {
  // Just below 1: f * 2^31 rounds to 2^31, so M = 2^30 with one shift less.
  const double r = std::nextafter(1.0, 0.0);
  const Multiplier m = multiplier_shift(r);
  EXPECT_EQ(m.m, kTwo30);
  EXPECT_EQ(m.n, 30);
}

TEST(Multiplier, Tiny) {
  // 2^-32 is the smallest ratio with a full-precision M (n = 62).
  Multiplier m = multiplier_shift(std::ldexp(1.0, -32));
  EXPECT_EQ(m.m, kTwo30);
  EXPECT_EQ(m.n, 62);
  // Below: n stays 62 and M shrinks.
  m = multiplier_shift(std::ldexp(1.0, -40));
  EXPECT_EQ(m.n, 62);
  EXPECT_EQ(m.m, int64_t(1) << 22);
  m = multiplier_shift(std::ldexp(1.0, -70));
  EXPECT_EQ(m.n, 62);
  EXPECT_EQ(m.m, 0);
  m = multiplier_shift(std::ldexp(1.0, -63));  // 0.5 rounds away from zero
  EXPECT_EQ(m.m, 1);
  EXPECT_EQ(m.n, 62);
  m = multiplier_shift(1e-300);
  EXPECT_EQ(m.m, 0);
  // Largest accumulator times the largest multiplier at n = 62 stays in int64.
  m = multiplier_shift(std::ldexp(1.0, -32) * 1.999);
  EXPECT_EQ(m.n, 62);
  EXPECT_EQ(requant(2147483647, m), 1);  // 2^31 * 2^-31 * 0.9995
  EXPECT_EQ(requant(-2147483647 - 1, m), -1);
}

TEST(Multiplier, Huge) {
  // Up to 2^31 - 1/2 the shift reaches 0 exactly.
  Multiplier m = multiplier_shift(std::ldexp(1.0, 30));
  EXPECT_EQ(m.m, kTwo30);
  EXPECT_EQ(m.n, 0);
  m = multiplier_shift(1e9);  // 2^29 < 1e9 < 2^30: M = 2e9, n = 1
  EXPECT_EQ(m.m, 2000000000);
  EXPECT_EQ(m.n, 1);
  // Beyond: saturating M; every non-zero input leaves every 8-bit range.
  for (double r : {std::ldexp(1.0, 31), 1e12, 1e300}) {
    m = multiplier_shift(r);
    EXPECT_EQ(m.m, kTwo31 - 1) << r;
    EXPECT_EQ(m.n, 0) << r;
    EXPECT_EQ(requant(0, m), 0);
    EXPECT_GT(requant(1, m), 255);
    EXPECT_LT(requant(-1, m), -128);
  }
}

TEST(Multiplier, InvariantsAndPrecisionOverManyRatios) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> e(-40, 32);
  for (int i = 0; i < 20000; ++i) {
    const double r = std::exp2(e(rng));
    const Multiplier m = multiplier_shift(r);
    ASSERT_GE(m.n, 0);
    ASSERT_LE(m.n, 62);
    if (r >= std::ldexp(1.0, 31) - 0.5) {
      ASSERT_EQ(m.m, kTwo31 - 1);
      continue;
    }
    if (r >= std::ldexp(1.0, -32)) {
      ASSERT_GE(m.m, kTwo30) << r;
      ASSERT_LT(int64_t(m.m), kTwo31) << r;
      ASSERT_LE(std::fabs(std::ldexp(double(m.m), -m.n) - r), r * std::ldexp(1.0, -31)) << r;
    } else {
      ASSERT_LE(std::fabs(std::ldexp(double(m.m), -62) - r), std::ldexp(1.0, -63)) << r;
    }
  }
}

// For a dyadic ratio M * 2^-n is exact, so requant is floor(x * r + 1/2).
TEST(Multiplier, DyadicRatiosRoundHalfUpExactly) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> num(1, 1000), sh(0, 20);
  std::uniform_int_distribution<int32_t> xs(-100000, 100000);
  for (int i = 0; i < 5000; ++i) {
    const int p = num(rng), k = sh(rng);
    const double r = std::ldexp(double(p), -k);
    const Multiplier m = multiplier_shift(r);
    const int32_t x = xs(rng);
    const int64_t prod = int64_t(x) * p;  // x * r = prod / 2^k
    const int64_t want = k == 0 ? prod : (prod + (int64_t(1) << (k - 1))) >> k;
    ASSERT_EQ(requant(x, m), want) << x << " * " << p << " / 2^" << k;
  }
}

TEST(Multiplier2, CommonShift) {
  // s_a / s_out = 0.5, s_b / s_out = 0.25: one shift, the smaller multiplier half the other.
  Multiplier2 m = multiplier_shift2(0.5, 0.25);
  EXPECT_EQ(m.n, 31);
  EXPECT_EQ(m.ma, kTwo30);
  EXPECT_EQ(m.mb, kTwo30 / 2);
  EXPECT_EQ(requant2(3, 2, m), 2);     // 1.5 + 0.5
  EXPECT_EQ(requant2(1, 1, m), 1);     // 0.75 rounds to 1
  EXPECT_EQ(requant2(-1, -2, m), -1);  // -1
  EXPECT_EQ(requant2(-3, 0, m), -1);   // -1.5 rounds up
  // The larger ratio may be either one.
  m = multiplier_shift2(0.25, 0.5);
  EXPECT_EQ(m.ma, kTwo30 / 2);
  EXPECT_EQ(m.mb, kTwo30);
  // A zero ratio.
  m = multiplier_shift2(0.0, 3.0);
  EXPECT_EQ(m.ma, 0);
  EXPECT_EQ(requant2(100, 5, m), 15);
  m = multiplier_shift2(0.0, 0.0);
  EXPECT_EQ(m.ma, 0);
  EXPECT_EQ(m.mb, 0);
  EXPECT_EQ(requant2(127, -128, m), 0);
  // A tiny ratio next to a normal one becomes 0 at the common shift.
  m = multiplier_shift2(1.0, 1e-12);
  EXPECT_EQ(m.n, 30);
  EXPECT_EQ(m.mb, 0);
  // Saturating: both plain integers.
  m = multiplier_shift2(1e12, 5.0);
  EXPECT_EQ(m.n, 0);
  EXPECT_EQ(m.ma, kTwo31 - 1);
  EXPECT_EQ(m.mb, 5);
}

TEST(Multiplier, RoundHalfAway) {
  EXPECT_EQ(round_half_away(2.5), 3);
  EXPECT_EQ(round_half_away(-2.5), -3);
  EXPECT_EQ(round_half_away(2.4999), 2);
  EXPECT_EQ(round_half_away(-0.5), -1);
}

}  // namespace
}  // namespace at::quant
