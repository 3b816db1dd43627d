// The reference ops on small cases checked by hand, in both arithmetic modes
// (docs/arithmetic.md has the formulas these numbers come from).
#include <gtest/gtest.h>

#include "ref/ops.h"

namespace at::ref {
namespace {

using V = std::vector<int16_t>;

V conv1x1(const V& in, const V& w, const V& bias, int shift, Mode m) {
  ConvParams p;
  p.k = 1;
  p.shift = shift;
  p.mode = m;
  Shape os;
  return conv(in, Shape{int(in.size()), 1, 1}, w.data(), bias.empty() ? nullptr : bias.data(),
              int(bias.empty() ? 1 : bias.size()), p, &os);
}

TEST(RefOps, RoundShiftRoundsHalfUpWithArithmeticShift) {
  EXPECT_EQ(round_shift(5, 1), 3);    // (5 + 1) >> 1
  EXPECT_EQ(round_shift(-5, 2), -1);  // (-5 + 2) >> 2 = -3 >> 2
  EXPECT_EQ(round_shift(-6, 2), -1);  // -4 >> 2
  EXPECT_EQ(round_shift(-7, 2), -2);  // -5 >> 2, floor
  EXPECT_EQ(round_shift(7, 0), 7);    // no rounding term for a zero shift
  EXPECT_EQ(sat16(40000), 32767);
  EXPECT_EQ(sat16(-40000), -32768);
}

TEST(RefOps, ConvSameWhenNothingRoundsDifferently) {
  // bias 3, in (100, 200), w (1, 1), N = 2.
  // per_input_channel: ((3<<2)+100+2)>>2 = 28, ((28<<2)+200+2)>>2 = 78.
  // int32: ((3<<2)+300+2)>>2 = 78.
  EXPECT_EQ(conv1x1({100, 200}, {1, 1}, {3}, 2, Mode::kPerInputChannel), V{78});
  EXPECT_EQ(conv1x1({100, 200}, {1, 1}, {3}, 2, Mode::kInt32), V{78});
}

TEST(RefOps, ConvRoundsAfterEveryInputChannelInPerInputChannelMode) {
  // in (1, 1), w (1, 1), N = 1. per_input_channel: (0+1+1)>>1 = 1, ((1<<1)+1+1)>>1 = 2.
  // int32: (2+1)>>1 = 1.
  EXPECT_EQ(conv1x1({1, 1}, {1, 1}, {0}, 1, Mode::kPerInputChannel), V{2});
  EXPECT_EQ(conv1x1({1, 1}, {1, 1}, {0}, 1, Mode::kInt32), V{1});
}

TEST(RefOps, ConvSaturatesAfterEveryInputChannelInPerInputChannelMode) {
  // in (30000, -30000), w (2, 1), N = 0: per_input_channel saturates 60000 to 32767 first,
  // then 32767 - 30000 = 2767; int32 sums to 30000.
  EXPECT_EQ(conv1x1({30000, -30000}, {2, 1}, {0}, 0, Mode::kPerInputChannel), V{2767});
  EXPECT_EQ(conv1x1({30000, -30000}, {2, 1}, {0}, 0, Mode::kInt32), V{30000});
}

TEST(RefOps, ConvBiasIsShiftedIntoTheAccumulator) {
  // bias -1, N = 3: int32 acc = -8 + 4*5 = 12, (12 + 4) >> 3 = 2.
  // per_input_channel: (-8 + 20 + 4) >> 3 = 2.
  EXPECT_EQ(conv1x1({5}, {4}, {-1}, 3, Mode::kInt32), V{2});
  EXPECT_EQ(conv1x1({5}, {4}, {-1}, 3, Mode::kPerInputChannel), V{2});
}

TEST(RefOps, ConvZeroPaddingPyTorchStyle) {
  // 3x3 ones, pad 1, on a 2x2 image: every window covers the whole image (sum 10).
  const V in = {1, 2, 3, 4};
  const V w(9, 1);
  for (Mode m : {Mode::kPerInputChannel, Mode::kInt32}) {
    ConvParams p;
    p.k = 3;
    p.pad = 1;
    p.mode = m;
    Shape os;
    EXPECT_EQ(conv(in, Shape{1, 2, 2}, w.data(), nullptr, 1, p, &os), V({10, 10, 10, 10}));
    EXPECT_EQ(os, (Shape{1, 2, 2}));
    p.stride = 2;  // (2 + 2 - 3) / 2 + 1 = 1
    EXPECT_EQ(conv(in, Shape{1, 2, 2}, w.data(), nullptr, 1, p, &os), V{10});
    EXPECT_EQ(os, (Shape{1, 1, 1}));
  }
  // A corner tap only: w = 1 at (0, 0), pad 1 -> output (y, x) reads input (y-1, x-1).
  V corner(9, 0);
  corner[0] = 1;
  ConvParams p;
  p.k = 3;
  p.pad = 1;
  Shape os;
  EXPECT_EQ(conv(in, Shape{1, 2, 2}, corner.data(), nullptr, 1, p, &os), V({0, 0, 0, 1}));
}

TEST(RefOps, ConvWeightLayoutIsOutInRowCol) {
  // 2 outputs, 2 inputs, 1x1: w[o][i]. in (1, 10) -> out0 = 1*1 + 2*10, out1 = 3*1 + 4*10.
  EXPECT_EQ(conv1x1({1, 10}, {1, 2, 3, 4}, {0, 0}, 0, Mode::kInt32), V({21, 43}));
  EXPECT_EQ(conv1x1({1, 10}, {1, 2, 3, 4}, {0, 0}, 0, Mode::kPerInputChannel), V({21, 43}));
}

TEST(RefOps, MaxPool) {
  Shape os;
  EXPECT_EQ(max_pool({1, 5, -3, -1, 2, 0, -7, -2}, Shape{1, 2, 4}, 2, 2, &os), V({5, -1}));
  EXPECT_EQ(os, (Shape{1, 1, 2}));
  // Window 2, stride 1 on 1x1x3: max(a0,a1), max(a1,a2) - but H = 1 < 2 has no output rows;
  // use 1x2x3.
  EXPECT_EQ(max_pool({1, 4, 2, 3, 0, 5}, Shape{1, 2, 3}, 2, 1, &os), V({4, 5}));
}

TEST(RefOps, ReluAddLinearChecksum) {
  EXPECT_EQ(relu({-3, 0, 7, -32768}), V({0, 0, 7, 0}));
  EXPECT_EQ(add({30000, -30000, 5}, {10000, -10000, -7}), V({32767, -32768, -2}));
  // in (1,2,3), w [[1,1,1],[2,0,-1]], bias (1,-1), N = 1:
  // acc0 = 2 + 6 = 8 -> (8+1)>>1 = 4; acc1 = -2 + (2-3) = -3 -> (-3+1)>>1 = -1.
  const V w = {1, 1, 1, 2, 0, -1}, b = {1, -1};
  EXPECT_EQ(linear({1, 2, 3}, w.data(), b.data(), 2, 1), V({4, -1}));
  EXPECT_EQ(checksum({-1, 1, 2}), 65535u + 1 + 2);
}

}  // namespace
}  // namespace at::ref
