// The DroNet command rule, by hand.
#include "app/control.h"

#include <gtest/gtest.h>

#include <cmath>

namespace at::app {
namespace {

TEST(Control, LowPassAndVelocity) {
  ControlParams p;
  p.v_max = 2.0;
  CommandFilter f(p);
  // A constant obstacle: p_k = 1 - 0.3^k.
  Command c = f.step(1.0, 0.0);
  EXPECT_DOUBLE_EQ(c.p, 0.7);
  EXPECT_FALSE(c.stop);  // 0.7 is not > 0.7
  EXPECT_NEAR(c.velocity, 2.0 * 0.3, 1e-15);
  c = f.step(1.0, 0.0);
  EXPECT_NEAR(c.p, 0.91, 1e-15);
  EXPECT_TRUE(c.stop);
  EXPECT_EQ(c.velocity, 0.0);
  // Free way again: p decays by 0.3 per frame.
  c = f.step(0.0, 0.0);
  EXPECT_NEAR(c.p, 0.273, 1e-15);
  EXPECT_FALSE(c.stop);
  EXPECT_NEAR(c.velocity, 2.0 * (1 - 0.273), 1e-15);
}

TEST(Control, SteeringToYaw) {
  CommandFilter f;
  Command c = f.step(0.0, 0.5);
  EXPECT_DOUBLE_EQ(c.s, 0.35);
  EXPECT_NEAR(c.yaw, 0.35 * M_PI / 2, 1e-15);
  EXPECT_EQ(c.velocity, 1.0);  // default v_max, p = 0
  // Outputs beyond [-1, 1] are clamped before filtering.
  c = f.step(0.0, -3.0);
  EXPECT_EQ(c.steering, -1.0);
  EXPECT_NEAR(c.s, 0.3 * 0.35 - 0.7, 1e-15);
  EXPECT_NEAR(c.yaw, (0.3 * 0.35 - 0.7) * M_PI / 2, 1e-15);
}

}  // namespace
}  // namespace at::app
