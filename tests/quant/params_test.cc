#include "quant/params.h"

#include <gtest/gtest.h>

namespace at::quant {
namespace {

TEST(Params, Int8PerChannel) {
  // The header's example, and a second channel of zeros.
  const Int8Params p = quantize_int8({0.5f, -0.25f, 0.0f, 0.0f}, {0.2f, 1.0f}, 2, 0.1f);
  ASSERT_EQ(p.scale.size(), 2u);
  EXPECT_FLOAT_EQ(p.scale[0], 0.5f / 127);
  EXPECT_EQ(p.scale[1], 1.0f);                                  // an all-zero channel keeps scale 1
  EXPECT_EQ(p.weights, (std::vector<int8_t>{127, -64, 0, 0}));  // -63.5 rounds away
  EXPECT_EQ(p.bias[0], 508);
  EXPECT_EQ(p.bias[1], 10);  // 1 / (0.1 * 1)
}

TEST(Params, Int8DenormalChannelScaleIsOne) {
  const Int8Params p = quantize_int8({1e-40f, -2e-40f, 0.5f, 0.25f}, {0.0f, 0.0f}, 2, 1.0f);
  EXPECT_EQ(p.scale[0], 1.0f);
  EXPECT_EQ(p.weights[0], 0);
  EXPECT_EQ(p.weights[1], 0);
  EXPECT_EQ(p.weights[2], 127);
}

TEST(Params, Int8BiasSaturates) {
  const Int8Params p = quantize_int8({1e-6f}, {1e6f}, 1, 1e-6f);
  EXPECT_EQ(p.weights[0], 127);
  EXPECT_EQ(p.bias[0], 2147483647);
  const Int8Params n = quantize_int8({1e-6f}, {-1e6f}, 1, 1e-6f);
  EXPECT_EQ(n.bias[0], -2147483647 - 1);
}

TEST(Params, Fixed16) {
  // max |w| = 0.75: Q15 (0.75 * 2^15 = 24576); bias at the output's Q11.
  const Fixed16Params p = quantize_fixed16({0.75f, -0.5f}, {1.5f}, 11, 1.0);
  EXPECT_EQ(p.frac, 15);
  EXPECT_EQ(p.weights, (std::vector<int16_t>{24576, -16384}));
  EXPECT_EQ(p.bias, (std::vector<int16_t>{3072}));
  // Pixels read as p / 256 for a scale of 1/255: the weights grow by 256/255.
  const Fixed16Params q = quantize_fixed16({1.0f}, {}, 11, 256.0 / 255);
  EXPECT_EQ(q.frac, 14);
  EXPECT_EQ(q.weights[0], 16448);  // 16384 * 256 / 255 = 16448.25
  // A bias beyond int16 saturates.
  EXPECT_EQ(quantize_fixed16({1.0f}, {100.0f}, 11, 1.0).bias[0], 32767);
}

}  // namespace
}  // namespace at::quant

namespace at::quant {
namespace {

TEST(Params, AccumulatorHeadroom) {
  // A logit of 20 at Q13 inputs: 20 * 2^(w + 13) <= 2^30 -> w + 13 <= 25.6 -> w <= 12.
  EXPECT_EQ(max_weight_frac(20, 13), 12);
  EXPECT_EQ(max_weight_frac(1, 8), 15);   // capped at Q15
  EXPECT_EQ(max_weight_frac(0, 8), 15);   // nothing seen
  EXPECT_EQ(max_weight_frac(1e9, 8), 0);  // never below 0
  // The cap lowers the weights' format.
  const Fixed16Params p = quantize_fixed16({0.5f}, {}, 10, 1.0, 12);
  EXPECT_EQ(p.frac, 12);
  EXPECT_EQ(p.weights[0], 2048);
}

}  // namespace
}  // namespace at::quant
