// The acquisition timing model: camera-bound and compute-bound loops.
#include "app/acquisition.h"

#include <gtest/gtest.h>

namespace at::app {
namespace {

TEST(Acquisition, SlowCameraIsCameraBound) {
  AcquisitionModel m(5.0, 0.0);  // a frame every 200 ms, inference 10 ms
  for (int i = 0; i < 10; ++i) m.add(0.010);
  EXPECT_NEAR(m.achieved_fps(), 5.0, 1e-9);
  EXPECT_TRUE(m.camera_bound());
  const auto& f = m.frames();
  EXPECT_DOUBLE_EQ(f[0].capture_end, 0.2);
  EXPECT_DOUBLE_EQ(f[0].infer_start, 0.2);
  EXPECT_DOUBLE_EQ(f[0].result, 0.21);
  // Frame 1 was captured while frame 0 was inferred: from 0.2 to 0.4.
  EXPECT_DOUBLE_EQ(f[1].capture_start, 0.2);
  EXPECT_DOUBLE_EQ(f[1].infer_start, 0.4);
}

TEST(Acquisition, FastCameraIsComputeBound) {
  AcquisitionModel m(1000.0, 0.0);  // a frame every 1 ms, inference 100 ms
  for (int i = 0; i < 10; ++i) m.add(0.100);
  EXPECT_NEAR(m.achieved_fps(), 10.0, 1e-9);
  EXPECT_FALSE(m.camera_bound());
  // Only the first acquisition is exposed.
  EXPECT_NEAR(m.frames()[0].result, 0.101, 1e-12);
  EXPECT_NEAR(m.frames()[9].result, 0.101 + 9 * 0.100, 1e-12);
}

TEST(Acquisition, NonOverlappedPartAddsToTheComputePeriod) {
  AcquisitionModel m(60.0, 0.002);  // SPI 2 ms after each 98 ms inference
  for (int i = 0; i < 5; ++i) m.add(0.098);
  EXPECT_NEAR(m.achieved_fps(), 10.0, 1e-9);
  // A camera just slower than the loop: min(F, 1 / (T + T_o)).
  AcquisitionModel n(9.0, 0.002);
  for (int i = 0; i < 5; ++i) n.add(0.098);
  EXPECT_NEAR(n.achieved_fps(), 9.0, 1e-9);
  EXPECT_TRUE(n.camera_bound());
}

TEST(Acquisition, VaryingInferenceTimes) {
  AcquisitionModel m(10.0, 0.0);  // 100 ms frames; inference 50, 150, 50 ms
  m.add(0.05);
  m.add(0.15);
  m.add(0.05);
  const auto& f = m.frames();
  EXPECT_NEAR(f[1].infer_start, 0.2, 1e-12);   // waits for the camera
  EXPECT_NEAR(f[2].infer_start, 0.35, 1e-12);  // the frame was ready at 0.3
  EXPECT_NEAR(m.achieved_fps(), 2.0 / (0.40 - 0.15), 1e-9);
  AcquisitionModel one(10.0, 0.0);
  EXPECT_EQ(one.achieved_fps(), 0.0);
  one.add(0.1);
  EXPECT_NEAR(one.achieved_fps(), 5.0, 1e-9);
}

}  // namespace
}  // namespace at::app
