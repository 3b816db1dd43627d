// Hand-computed cases of the int8 integer reference (docs/arithmetic.md, "int8 arithmetic").
#include "ref/int8_ops.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <random>

#include "quant/tables.h"

namespace at::ref::int8 {
namespace {

using quant::Multiplier;
using quant::multiplier_shift;

Window win(int kh, int kw, int sh, int sw, int pt = 0, int pl = 0, int pb = 0, int pr = 0) {
  Window w;
  w.kh = kh;
  w.kw = kw;
  w.sh = sh;
  w.sw = sw;
  w.pad_top = pt;
  w.pad_left = pl;
  w.pad_bottom = pb;
  w.pad_right = pr;
  return w;
}

std::vector<Multiplier> ratios(std::initializer_list<double> r) {
  std::vector<Multiplier> m;
  for (double x : r) m.push_back(multiplier_shift(x));
  return m;
}

const Clamp kI8 = type_clamp(false), kU8 = type_clamp(true);

TEST(Int8Ops, ConvHeaderExample) {
  const int8_t w[] = {4};
  const int32_t b[] = {2};
  Shape os;
  EXPECT_EQ(conv({3}, {1, 1, 1}, w, b, 1, win(1, 1, 1, 1), 1, ratios({0.75}), with_relu(kI8), &os),
            Values{11});  // (2 + 12) * 0.75 = 10.5 rounds up
  EXPECT_EQ(os, (Shape{1, 1, 1}));
}

TEST(Int8Ops, ConvPaddingTapsAreZeroAndTheClampSaturates) {
  const int8_t w[9] = {1, 1, 1, 1, 1, 1, 1, 1, 1};
  Shape os;
  // 3x3 pad 1 over 2x2: every window holds the four inputs.
  EXPECT_EQ(conv({1, 2, 3, 4}, {1, 2, 2}, w, nullptr, 1, win(3, 3, 1, 1, 1, 1, 1, 1), 1,
                 ratios({1.0}), kI8, &os),
            (Values{10, 10, 10, 10}));
  EXPECT_EQ(os, (Shape{1, 2, 2}));
  EXPECT_EQ(conv({100, 100, 100, 100}, {1, 2, 2}, w, nullptr, 1, win(3, 3, 1, 1, 1, 1, 1, 1), 1,
                 ratios({1.0}), kI8, &os),
            (Values{127, 127, 127, 127}));
  EXPECT_EQ(conv({100, 100, 100, 100}, {1, 2, 2}, w, nullptr, 1, win(3, 3, 1, 1, 1, 1, 1, 1), 1,
                 ratios({1.0}), kU8, &os),
            (Values{255, 255, 255, 255}));
  EXPECT_EQ(conv({-100, -100, -100, -100}, {1, 2, 2}, w, nullptr, 1, win(3, 3, 1, 1, 1, 1, 1, 1), 1,
                 ratios({1.0}), with_relu(kI8), &os),
            (Values{0, 0, 0, 0}));
}

TEST(Int8Ops, ConvNonSquareKernelAsymmetricPadding) {
  // 1x2 kernel, left padding 1, over the row [1, 2, 3]: [w1, w0 + 2 w1, 2 w0 + 3 w1].
  const int8_t w[2] = {10, 1};
  Shape os;
  EXPECT_EQ(conv({1, 2, 3}, {1, 1, 3}, w, nullptr, 1, win(1, 2, 1, 1, 0, 1, 0, 0), 1, ratios({0.5}),
                 kI8, &os),
            (Values{1, 6, 12}));  // 0.5 -> 1, 6, 11.5 -> 12
  EXPECT_EQ(os, (Shape{1, 1, 3}));
  // Stride 2 along x only.
  EXPECT_EQ(conv({1, 2, 3}, {1, 1, 3}, w, nullptr, 1, win(1, 2, 1, 2, 0, 1, 0, 0), 1, ratios({1.0}),
                 kI8, &os),
            (Values{1, 23}));
}

TEST(Int8Ops, DepthwisePerChannelMultipliers) {
  const int8_t w[2] = {2, -3};
  const int32_t b[2] = {0, 0};
  Shape os;
  EXPECT_EQ(conv({5, 7}, {2, 1, 1}, w, b, 2, win(1, 1, 1, 1), 2, ratios({1.0, 0.5}), kI8, &os),
            (Values{10, -10}));  // -10.5 rounds up to -10
  // A uint8 input times int8 weights.
  EXPECT_EQ(
      conv({200, 255}, {2, 1, 1}, w, b, 2, win(1, 1, 1, 1), 2, ratios({0.25, 0.125}), kI8, &os),
      (Values{100, -96}));  // -95.625 -> -96
}

TEST(Int8Ops, DenseConvSumsEveryInputChannel) {
  // 2 inputs, 2 outputs, 1x1: out0 = 1*a + 2*b, out1 = -a + b, bias 10 and -10.
  const int8_t w[4] = {1, 2, -1, 1};
  const int32_t b[2] = {10, -10};
  Shape os;
  EXPECT_EQ(conv({3, 4}, {2, 1, 1}, w, b, 2, win(1, 1, 1, 1), 1, ratios({1.0, 1.0}), kI8, &os),
            (Values{21, -9}));
}

TEST(Int8Ops, AccumulatorWraps) {
  const int8_t w[] = {1};
  const int32_t b[] = {INT32_MAX};
  EXPECT_EQ(conv({1}, {1, 1, 1}, w, b, 1, win(1, 1, 1, 1), 1, ratios({1.0}), kI8, nullptr),
            Values{-128});  // INT32_MAX + 1 wraps to INT32_MIN
}

TEST(Int8Ops, Linear) {
  const int8_t w[6] = {1, 1, 1, -1, 0, 1};
  const int32_t b[2] = {0, 1};
  EXPECT_EQ(linear({1, 2, 3}, w, b, 2, ratios({0.25, 1.0}), kI8), (Values{2, 3}));  // 1.5 -> 2
  EXPECT_EQ(linear({1, 2, 3}, w, nullptr, 2, ratios({0.0, 1.0}), kI8), (Values{0, 2}));
}

TEST(Int8Ops, MaxPoolIgnoresPadding) {
  // 2x2/2 over 3x3 with one row and column of padding after: 2x2 outputs.
  const Values in = {-5, -4, -3, -2, -1, -6, -7, -8, -9};
  Shape os;
  EXPECT_EQ(max_pool(in, {1, 3, 3}, win(2, 2, 2, 2, 0, 0, 1, 1), kI8, &os),
            (Values{-1, -3, -7, -9}));  // padding taps are never 0
  EXPECT_EQ(os, (Shape{1, 2, 2}));
  EXPECT_EQ(max_pool(in, {1, 3, 3}, win(2, 2, 2, 2, 0, 0, 1, 1), with_relu(kI8), &os),
            (Values{0, 0, 0, 0}));
}

TEST(Int8Ops, AvgPoolDivisors) {
  const Values in = {1, 2, 3, 4};
  Shape os;
  // 3x3/1 pad 1 over 2x2: each window holds the 4 inputs (sum 10) and lies in the 4x4
  // padded input with 9 taps.
  EXPECT_EQ(avg_pool(in, {1, 2, 2}, win(3, 3, 1, 1, 1, 1, 1, 1), false, 1.0, kI8, &os),
            (Values{3, 3, 3, 3}));  // 2.5 rounds up
  EXPECT_EQ(avg_pool(in, {1, 2, 2}, win(3, 3, 1, 1, 1, 1, 1, 1), true, 1.0, kI8, &os),
            (Values{1, 1, 1, 1}));  // 10 / 9
  // 2x2/2 without padding and an output scale twice the input's: 10 / 4 / 2 = 1.25 -> 1.
  EXPECT_EQ(avg_pool(in, {1, 2, 2}, win(2, 2, 2, 2), false, 0.5, kI8, &os), Values{1});
  EXPECT_EQ(os, (Shape{1, 1, 1}));
  // Negative sums round halves up: -10 / 4 = -2.5 -> -2.
  EXPECT_EQ(avg_pool({-1, -2, -3, -4}, {1, 2, 2}, win(2, 2, 2, 2), false, 1.0, kI8, &os),
            Values{-2});
}

TEST(Int8Ops, GlobalAvgPool) {
  EXPECT_EQ(global_avg_pool({1, 2, -1, -2}, {2, 1, 2}, 1.0, kI8), (Values{2, -1}));
  EXPECT_EQ(global_avg_pool({255, 255, 255, 255}, {1, 2, 2}, 2.0, kU8), Values{255});
}

TEST(Int8Ops, Add) {
  const Shape s{1, 1, 3};
  const auto m = quant::multiplier_shift2(0.5, 0.25);
  EXPECT_EQ(add({3, 1, -3}, {2, 1, 0}, s, m, kI8), (Values{2, 1, -1}));
  // A per-channel constant broadcast over H x W.
  EXPECT_EQ(add({4, 8, 0, 0}, {4, -4}, {2, 1, 2}, m, kI8), (Values{3, 5, -1, -1}));
  EXPECT_EQ(add({127, 127}, {127, 127}, {1, 1, 2}, quant::multiplier_shift2(1, 1), with_relu(kU8)),
            (Values{254, 254}));
}

TEST(Int8Ops, RequantizeClipAndLeakyRelu) {
  // Clip(0, 6) at s = 0.05: [0, 120].
  const Clamp c = with_clip(kI8, 0, 6, 0.05);
  EXPECT_EQ(c.lo, 0);
  EXPECT_EQ(c.hi, 120);
  EXPECT_EQ(requantize({-5, 50, 125}, multiplier_shift(1.0), c), (Values{0, 50, 120}));
  const Clamp u = with_clip(kU8, 0, 6, 6.0 / 255);
  EXPECT_EQ(u.lo, 0);
  EXPECT_EQ(u.hi, 255);
  // Bounds beyond the type's range are held to it: clip(-3, -2) at s = 0.001 is -128.
  const Clamp below = with_clip(kI8, -3, -2, 0.001);
  EXPECT_EQ(below.lo, -128);
  EXPECT_EQ(below.hi, -128);
  EXPECT_EQ(requantize({5, -100}, multiplier_shift(1.0), below), (Values{-128, -128}));
  const Clamp swapped = with_clip(kI8, 0.5, 0.2, 0.01);  // a > b: b
  EXPECT_EQ(swapped.lo, 20);
  EXPECT_EQ(swapped.hi, 20);
  const Clamp open = with_clip(kI8, -INFINITY, INFINITY, 0.1);
  EXPECT_EQ(open.lo, -128);
  EXPECT_EQ(open.hi, 127);
  EXPECT_EQ(leaky_relu({-10, -15, 20, 0}, multiplier_shift(1), multiplier_shift(0.1), false, kI8),
            (Values{-1, -1, 20, 0}));  // -1.5 rounds up to -1
  EXPECT_EQ(leaky_relu({-10}, multiplier_shift(1), multiplier_shift(2), true, kI8), Values{20});
}

TEST(Int8Ops, Sigmoid) {
  const auto t = quant::sigmoid_table(1.0 / 16, false);
  EXPECT_EQ(sigmoid({0, 16, -16, 127, -128}, t, false), (Values{128, 187, 69, 255, 0}));
}

TEST(Int8Ops, Softmax) {
  // Two equal values: 1/2 each = 128 / 256.
  const auto e = quant::softmax_exp_table(std::log(2.0));
  EXPECT_EQ(softmax({5, 5}, {2, 1, 1}, e), (Values{128, 128}));
  // One value: 256 / 256 saturates to 255.
  EXPECT_EQ(softmax({-7}, {1, 1, 1}, e), Values{255});
  // exp(-ln 2) = 1/2: 2/3 and 1/3 -> 171, 85.
  EXPECT_EQ(softmax({3, 2}, {2, 1, 1}, e), (Values{171, 85}));
  // Per position over the channels: two positions.
  EXPECT_EQ(softmax({3, 7, 2, 7}, {2, 1, 2}, e), (Values{171, 128, 85, 128}));
}

TEST(Int8Ops, ConcatAndSlice) {
  const Values a = {1, 2}, b = {10, 20, 30, 40};
  Shape os;
  EXPECT_EQ(concat({&a, &b}, {{1, 1, 2}, {2, 1, 2}}, ratios({1.0, 0.5}), kI8, &os),
            (Values{1, 2, 5, 10, 15, 20}));
  EXPECT_EQ(os, (Shape{3, 1, 2}));
  EXPECT_EQ(slice({1, 2, 5, 10, 15, 20}, {3, 1, 2}, 1, 2, &os), (Values{5, 10}));
  EXPECT_EQ(os, (Shape{1, 1, 2}));
}

TEST(Int8Ops, Quantize) {
  EXPECT_EQ(quantize(0.5, 0.25, kI8), 2);
  EXPECT_EQ(quantize(-0.375, 0.25, kI8), -2);  // -1.5 rounds away from zero
  EXPECT_EQ(quantize(1e30, 0.25, kI8), 127);
  EXPECT_EQ(quantize(-1.0, 0.25, kU8), 0);
  EXPECT_EQ(quantize(NAN, 0.25, kI8), 0);
}

}  // namespace
}  // namespace at::ref::int8

namespace at::ref::int8 {
namespace {

// Random shapes, kernels, strides, paddings and groups: every output is the real-valued
// result acc * r (acc from a plain double-precision sum) rounded, within the multiplier's
// precision, and clamped.
TEST(Int8OpsProperty, ConvIsTheRoundedRealResult) {
  std::mt19937 rng(2024);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  for (int it = 0; it < 300; ++it) {
    const bool dw = uni(0, 3) == 0;
    const int cin = uni(1, 6), mult = dw ? uni(1, 2) : 1;
    const int cout = dw ? cin * mult : uni(1, 6), group = dw ? cin : 1;
    Window w = win(uni(1, 5), uni(1, 5), uni(1, 3), uni(1, 3));
    w.pad_top = uni(0, w.kh - 1);
    w.pad_bottom = uni(0, w.kh - 1);
    w.pad_left = uni(0, w.kw - 1);
    w.pad_right = uni(0, w.kw - 1);
    const Shape is{cin, uni(w.kh, 9), uni(w.kw, 9)};
    const bool u = uni(0, 1);
    Values in(size_t(is.elems()));
    for (int32_t& v : in) v = u ? uni(0, 255) : uni(-128, 127);
    const int cin_g = cin / group;
    std::vector<int8_t> wt(size_t(cout * cin_g * w.kh * w.kw));
    for (int8_t& v : wt) v = int8_t(uni(-127, 127));
    std::vector<int32_t> b(static_cast<size_t>(cout));
    for (int32_t& v : b) v = uni(-5000, 5000);
    std::vector<double> r(static_cast<size_t>(cout));
    std::vector<Multiplier> m;
    for (double& x : r) {
      x = std::exp2(std::uniform_real_distribution<double>(-14, -4)(rng));
      m.push_back(multiplier_shift(x));
    }
    const Clamp c = uni(0, 1) ? type_clamp(true) : type_clamp(false);
    Shape os;
    const Values out = conv(in, is, wt.data(), b.data(), cout, w, group, m, c, &os);
    ASSERT_EQ(os.h, w.out_h(is.h));
    ASSERT_EQ(os.w, w.out_w(is.w));
    for (int co = 0; co < cout; ++co)
      for (int oy = 0; oy < os.h; ++oy)
        for (int ox = 0; ox < os.w; ++ox) {
          double acc = b[size_t(co)];
          const int g = co / (cout / group);
          for (int ci = 0; ci < cin_g; ++ci)
            for (int ky = 0; ky < w.kh; ++ky)
              for (int kx = 0; kx < w.kw; ++kx) {
                const int iy = oy * w.sh - w.pad_top + ky, ix = ox * w.sw - w.pad_left + kx;
                if (iy < 0 || iy >= is.h || ix < 0 || ix >= is.w) continue;
                acc += double(in[size_t(((g * cin_g + ci) * is.h + iy) * is.w + ix)]) *
                       wt[size_t(((co * cin_g + ci) * w.kh + ky) * w.kw + kx)];
              }
          const double real = acc * r[size_t(co)];
          const int32_t got = out[size_t((co * os.h + oy) * os.w + ox)];
          const double tol = 0.5 + std::fabs(real) * std::ldexp(1.0, -30) + 1e-9;
          const double want = std::clamp(real, double(c.lo), double(c.hi));
          ASSERT_LE(std::fabs(got - want), tol) << "case " << it << " co " << co;
        }
  }
}

// Average pools of random windows: the rounded mean times the scale ratio.
TEST(Int8OpsProperty, AvgPoolIsTheRoundedMean) {
  std::mt19937 rng(99);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  for (int it = 0; it < 200; ++it) {
    Window w = win(uni(1, 4), uni(1, 4), uni(1, 3), uni(1, 3));
    w.pad_top = uni(0, w.kh - 1);
    w.pad_bottom = uni(0, w.kh - 1);
    w.pad_left = uni(0, w.kw - 1);
    w.pad_right = uni(0, w.kw - 1);
    const Shape is{uni(1, 3), uni(w.kh, 8), uni(w.kw, 8)};
    Values in(size_t(is.elems()));
    for (int32_t& v : in) v = uni(-128, 127);
    const bool inc = uni(0, 1);
    const double ratio = std::exp2(std::uniform_real_distribution<double>(-2, 1)(rng));
    Shape os;
    const Values out = avg_pool(in, is, w, inc, ratio, kI8, &os);
    for (int ch = 0; ch < is.c; ++ch)
      for (int oy = 0; oy < os.h; ++oy)
        for (int ox = 0; ox < os.w; ++ox) {
          double sum = 0;
          int n = 0;
          for (int ky = 0; ky < w.kh; ++ky)
            for (int kx = 0; kx < w.kw; ++kx) {
              const int iy = oy * w.sh - w.pad_top + ky, ix = ox * w.sw - w.pad_left + kx;
              const bool inside = iy >= 0 && iy < is.h && ix >= 0 && ix < is.w;
              const bool padded = iy >= -w.pad_top && iy < is.h + w.pad_bottom &&
                                  ix >= -w.pad_left && ix < is.w + w.pad_right;
              if (inside) sum += in[size_t((ch * is.h + iy) * is.w + ix)];
              n += inc ? padded : inside;
            }
          const double want = std::clamp(sum / n * ratio, -128.0, 127.0);
          ASSERT_LE(std::fabs(out[size_t((ch * os.h + oy) * os.w + ox)] - want), 0.5 + 1e-6)
              << "case " << it;
        }
  }
}

}  // namespace
}  // namespace at::ref::int8
