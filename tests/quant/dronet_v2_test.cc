// PULP-DroNet v2 quantised from calibration/*.jpg with the default estimators: on test_2, the
// 9 frames and the calibration set, the collision decision equals float's on at least 97%
// (int8) / 99% (fixed16) of the frames, and the mean |probability difference| is at most
// 0.02 / 0.01 (issue 14's thresholds; the figures are in docs/quantization.md).
#include <gtest/gtest.h>

#include "dronet_v2.h"

namespace at::quant {
namespace {

void check_scheme(Scheme s, double min_same, double max_mean) {
  testing::DronetV2 v;
  std::string err;
  if (!testing::load_dronet_v2(AT_SHARED_DIR, &v, &err)) GTEST_SKIP() << err;
  QuantizeOptions o;
  o.scheme = s;
  Quantized q;
  ASSERT_TRUE(quantize(v.g, testing::float_params(v.fp), v.run, v.calib, o, &q, &err)) << err;
  for (const auto& [name, files] : v.sets) {
    ASSERT_FALSE(files.empty()) << name;
    Agreement a;
    ASSERT_TRUE(compare_output(v.g, v.run, q, files, "89", 0.5f, &a, &err)) << err;
    EXPECT_GE(a.same_rate(), min_same) << name << ": " << a.same << " of " << a.inputs;
    EXPECT_LE(a.mean_abs(), max_mean) << name;
  }
}

TEST(DronetV2Quant, Int8FollowsFloat) {
  check_scheme(Scheme::kInt8, 0.97, 0.02);
}

TEST(DronetV2Quant, Fixed16FollowsFloat) {
  check_scheme(Scheme::kFixed16, 0.99, 0.01);
}

}  // namespace
}  // namespace at::quant
