#include <gtest/gtest.h>

#include <cmath>

#include "quant/qformat.h"
#include "quant/sqnr.h"

namespace at::quant {
namespace {

TEST(QFormat, FracForRange) {
  EXPECT_EQ(frac_for_range(0), 15);
  EXPECT_EQ(frac_for_range(0.999), 15);    // 0.999 * 2^15 = 32735
  EXPECT_EQ(frac_for_range(1.0), 14);      // 2^15 does not fit
  EXPECT_EQ(frac_for_range(1.99997), 13);  // Q14: 32767.5 rounds to 32768
  EXPECT_EQ(frac_for_range(1.99996), 14);  // 32767.3 -> 32767
  EXPECT_EQ(frac_for_range(6.0), 12);      // 24576 at Q12, 49152 at Q13
  EXPECT_EQ(frac_for_range(16.0), 10);     // DroNet v1's activations reach ~16: Q10
  EXPECT_EQ(frac_for_range(32767), 0);
  EXPECT_EQ(frac_for_range(1e9), 0);
}

TEST(Sqnr, Db) {
  Sqnr s;
  EXPECT_EQ(s.db(), 0);
  const float ref[] = {1, -1, 2, 0};
  s.add(ref, ref, 4);
  EXPECT_TRUE(std::isinf(s.db()));
  EXPECT_EQ(format_db(s.db()), "inf");
  const float q[] = {1.1f, -1, 2, 0};
  Sqnr t;
  t.add(ref, q, 4);  // 6 / 0.01 = 600: 27.8 dB
  EXPECT_NEAR(t.db(), 10 * std::log10(6 / 0.01), 1e-4);
  EXPECT_EQ(format_db(t.db()), "27.8");
  EXPECT_EQ(t.count(), 4);
}

}  // namespace
}  // namespace at::quant
