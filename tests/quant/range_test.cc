#include "quant/range.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace at::quant {
namespace {

TEST(Range, Names) {
  for (Estimator e : {Estimator::kMinMax, Estimator::kPercentile, Estimator::kMse})
    EXPECT_EQ(estimator_from_string(to_string(e)), e);
  EXPECT_FALSE(estimator_from_string("kl").has_value());
}

TEST(Range, Empty) {
  RangeObserver r;
  EXPECT_EQ(r.count(), 0);
  for (Estimator e : {Estimator::kMinMax, Estimator::kPercentile, Estimator::kMse})
    EXPECT_EQ(r.range(e, 127), 0);
  r.add({0.0f, 0.0f});
  EXPECT_EQ(r.count(), 2);
  EXPECT_EQ(r.range(Estimator::kMse, 127), 0);
}

TEST(Range, MinMax) {
  RangeObserver r;
  r.add({-3.5f, 0.25f, 2.0f});
  EXPECT_EQ(r.min(), -3.5f);
  EXPECT_EQ(r.max(), 2.0f);
  EXPECT_EQ(r.range(Estimator::kMinMax, 127), 3.5);
  // Non-finite values are ignored.
  r.add({std::nanf(""), INFINITY});
  EXPECT_EQ(r.count(), 3);
  EXPECT_EQ(r.range(Estimator::kMinMax, 127), 3.5);
}

TEST(Range, HistogramGrowthKeepsEveryCount) {
  // Small values first, then ever larger ones: the bins merge, nothing is lost, and the
  // percentile of the whole set is still found.
  RangeObserver r;
  std::vector<float> v;
  for (int i = 1; i <= 1000; ++i) v.push_back(float(i) * 1e-3f);
  r.add(v);
  for (float& x : v) x *= 1000;
  r.add(v);  // 1 .. 1000
  EXPECT_EQ(r.count(), 2000);
  EXPECT_EQ(r.max_abs(), 1000);
  // The 75th percentile of the 2000 values is 500 (within one bin of width 2^-1).
  EXPECT_NEAR(r.percentile_range(75), 500, 0.5);
  EXPECT_NEAR(r.percentile_range(50), 1, 0.5);
  EXPECT_EQ(r.percentile_range(100), 1000);
}

TEST(Range, PercentileIgnoresRareOutliers) {
  RangeObserver r;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> v(100000);
  for (float& x : v) x = u(rng);
  v[17] = 50;  // one outlier in 10^5
  r.add(v);
  EXPECT_EQ(r.range(Estimator::kMinMax, 127), 50);
  const double p = r.range(Estimator::kPercentile, 127);  // 99.99%: 10 values beyond
  EXPECT_GT(p, 0.99);
  EXPECT_LT(p, 1.05);
}

TEST(Range, MseClipsALongTail) {
  // A Laplacian: the MSE-optimal clip for 127 levels lies well inside the extreme value
  // (about 9 to 10 scale units for 8 bits), and its error is below min/max's.
  RangeObserver r;
  std::mt19937 rng(5);
  std::exponential_distribution<float> ex(1.0f);
  std::bernoulli_distribution sign(0.5);
  std::vector<float> v(200000);
  for (float& x : v) x = sign(rng) ? ex(rng) : -ex(rng);
  r.add(v);
  const double mse = r.range(Estimator::kMse, 127);
  EXPECT_LT(mse, r.max_abs());
  EXPECT_GT(mse, 4);
  EXPECT_LT(mse, 11);
  EXPECT_LT(r.expected_error(mse, 127), r.expected_error(r.max_abs(), 127));
}

TEST(Range, MseKeepsAUniformRange) {
  // Uniform values: clipping only hurts, the best R is close to the maximum.
  RangeObserver r;
  std::vector<float> v;
  for (int i = 0; i <= 10000; ++i) v.push_back(float(i) / 10000 * 6);
  r.add(v);
  EXPECT_NEAR(r.range(Estimator::kMse, 255), 6, 0.1);
}

}  // namespace
}  // namespace at::quant
