#include "quant/tables.h"

#include <gtest/gtest.h>

#include <cmath>

namespace at::quant {
namespace {

TEST(Tables, SigmoidOfZeroScaleIsOneHalf) {
  for (uint8_t v : sigmoid_table(0.0, false)) EXPECT_EQ(v, 128);
}

TEST(Tables, SigmoidHandComputed) {
  // s_in = 1/16, int8: index q + 128.
  const auto t = sigmoid_table(1.0 / 16, false);
  EXPECT_EQ(t[128], 128);       // q = 0
  EXPECT_EQ(t[128 + 16], 187);  // sigmoid(1) * 256 = 187.14
  EXPECT_EQ(t[128 - 16], 69);   // sigmoid(-1) * 256 = 68.86
  EXPECT_EQ(t[255], 255);       // sigmoid(7.9375) * 256 = 255.9 -> 255
  EXPECT_EQ(t[0], 0);           // sigmoid(-8) * 256 = 0.086
  for (int i = 1; i < 256; ++i) EXPECT_GE(t[size_t(i)], t[size_t(i - 1)]);  // monotone
  // uint8: index q.
  const auto u = sigmoid_table(1.0 / 16, true);
  EXPECT_EQ(u[0], 128);
  EXPECT_EQ(u[16], 187);
}

TEST(Tables, SoftmaxExp) {
  const auto e = softmax_exp_table(0.5);
  EXPECT_EQ(e[0], 65536u);
  EXPECT_EQ(e[1], 39750u);  // 65536 * exp(-0.5) = 39749.6
  EXPECT_EQ(e[2], 24109u);  // 65536 * exp(-1) = 24109.3
  EXPECT_EQ(e[255], 0u);
  for (int d = 1; d < 256; ++d) EXPECT_LE(e[size_t(d)], e[size_t(d - 1)]);
}

}  // namespace
}  // namespace at::quant
