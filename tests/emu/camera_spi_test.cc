// The camera (a capture of a PGM frame into L2, a slice window, the checks) and the SPI
// master (a TX send recorded in the --spi-out file), each alone against a fake host.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "camera.h"
#include "fake_host.h"
#include "spi.h"

namespace {

using namespace gap8emu;

std::string temp_dir(const char* name) {
  std::string d = ::testing::TempDir() + name;
  ::mkdir(d.c_str(), 0755);
  return d;
}

// A 324x244 frame whose pixel (x, y) is (x + y) & 0xff.
void write_frame(const std::string& path) {
  std::ofstream f(path, std::ios::binary);
  f << "P5\n324 244\n255\n";
  for (uint32_t y = 0; y < kCamHeight; ++y)
    for (uint32_t x = 0; x < kCamWidth; ++x) f.put(static_cast<char>((x + y) & 0xff));
}

TEST(Camera, SliceCaptureLandsInL2AfterOneFramePeriod) {
  emutest::FakeHost h;
  const std::string dir = temp_dir("emu_camera_frames");
  write_frame(dir + "/frame_1.pgm");
  h.cfg.camera_frames_dir = dir;
  h.cfg.camera_fps = 50;
  h.clocks.ticks_per_sec = 1000;
  Camera cam(h.env());
  std::string err;
  ASSERT_TRUE(cam.configure(&err) && cam.open(&err)) << err;
  Access a = h.at(kFc, 100);
  EXPECT_EQ(cam.write(a, 0, 0x20, (1u << 31) | (1u << 7)), Acc::kOk);  // enable, slice
  EXPECT_EQ(cam.write(a, 0, 0x24, 10 | (20u << 16)), Acc::kOk);        // x 10.., y 20..
  EXPECT_EQ(cam.write(a, 0, 0x28, 13 | (21u << 16)), Acc::kOk);        // ..13, ..21
  EXPECT_EQ(cam.write(a, 0, 0x00, 0x1C000100), Acc::kOk);
  EXPECT_EQ(cam.write(a, 0, 0x04, 8), Acc::kOk);
  EXPECT_EQ(cam.write(a, 0, 0x08, 1u << 4), Acc::kOk);
  ASSERT_EQ(h.posted.size(), 1u);
  EXPECT_EQ(h.posted[0].tick, 100u + 20);  // 1000 ticks per second / 50 fps
  h.run_events();
  ASSERT_TRUE(h.faults.empty()) << h.faults[0];
  EXPECT_EQ(h.l2.mem[0x100], 30);       // (10, 20)
  EXPECT_EQ(h.l2.mem[0x107], 13 + 21);  // (13, 21)
}

TEST(Camera, CaptureWithoutFramesIsADeviceError) {
  emutest::FakeHost h;
  Camera cam(h.env());
  std::string err;
  ASSERT_TRUE(cam.configure(&err) && cam.open(&err));
  Access a = h.at(kFc, 1);
  EXPECT_EQ(cam.write(a, 0, 0x08, 1u << 4), Acc::kFault);
  ASSERT_EQ(h.faults.size(), 1u);
  EXPECT_NE(h.faults[0].find("no camera frames (run gap8-emu with --frames DIR)"),
            std::string::npos);
}

// A full-frame capture of the one frame in a fresh folder; the faults it caused.
std::vector<std::string> capture_faults(const std::string& name, const std::string& bytes) {
  emutest::FakeHost h;
  const std::string dir = temp_dir(name.c_str());
  std::ofstream(dir + "/frame_1.pgm", std::ios::binary) << bytes;
  h.cfg.camera_frames_dir = dir;
  h.clocks.ticks_per_sec = 1000;
  Camera cam(h.env());
  std::string err;
  EXPECT_TRUE(cam.configure(&err) && cam.open(&err)) << err;
  Access a = h.at(kFc, 1);
  EXPECT_EQ(cam.write(a, 0, 0x20, 1u << 31), Acc::kOk);
  EXPECT_EQ(cam.write(a, 0, 0x00, 0x1C000100), Acc::kOk);
  EXPECT_EQ(cam.write(a, 0, 0x04, kCamWidth * kCamHeight), Acc::kOk);
  EXPECT_EQ(cam.write(a, 0, 0x08, 1u << 4), Acc::kOk);
  h.run_events();
  return h.faults;
}

// The frames the AutoTiler's PGM reader refuses (ref/input.cc), the camera refuses too.
TEST(Camera, FramesWithTrailingBytesOrPixelsAboveMaxvalAreDeviceErrors) {
  const std::string raster(size_t(kCamWidth) * kCamHeight, '\x10');
  EXPECT_TRUE(capture_faults("emu_camera_ok", "P5\n324 244\n255\n" + raster).empty());
  std::vector<std::string> f =
      capture_faults("emu_camera_trailing", "P5\n324 244\n255\n" + raster + "x");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0].find("the PGM raster has 79057 bytes, expected 79056"), std::string::npos) << f[0];
  f = capture_faults("emu_camera_maxval", "P5\n324 244\n15\n" + raster);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0].find("PGM pixel 0 is 16, above maxval 15"), std::string::npos) << f[0];
}

TEST(Camera, FrameRateOutOfRange) {
  emutest::FakeHost h;
  h.cfg.camera_fps = 61;
  Camera cam(h.env());
  std::string err;
  EXPECT_FALSE(cam.configure(&err));
  EXPECT_EQ(err, "--camera-fps must be in (0, 60] (the HiMax sensor's range)");
}

TEST(Spi, SendIsRecordedAfterItsTime) {
  emutest::FakeHost h;
  const std::string out = temp_dir("emu_spi") + "/out.bin";
  h.cfg.spi_out_file = out;
  h.cfg.spi_mhz = 1;
  h.clocks.ticks_per_sec = 1000000;  // one tick per microsecond: 8 per byte at 1 MHz
  Spi spi(h.env());
  std::string err;
  ASSERT_TRUE(spi.configure(&err) && spi.open(&err)) << err;
  std::memcpy(h.l2.mem.data() + 0x40, "abc", 3);
  Access a = h.at(kFc, 10);
  EXPECT_EQ(spi.write(a, 0, 0x10, 0x1C000040), Acc::kOk);
  EXPECT_EQ(spi.write(a, 0, 0x14, 3), Acc::kOk);
  EXPECT_EQ(spi.write(a, 0, 0x18, 1u << 4), Acc::kOk);
  uint32_t v = 0;
  EXPECT_EQ(spi.read(a, 0, 0x18, &v), Acc::kOk);
  EXPECT_EQ(v & 0x30u, 0x10u);
  ASSERT_EQ(h.posted.size(), 1u);
  EXPECT_EQ(h.posted[0].tick, 10u + 24);
  h.run_events();
  std::ifstream f(out, std::ios::binary);
  std::string got((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(got, "abc");
}

TEST(Spi, ReceiveIsNotModelled) {
  emutest::FakeHost h;
  Spi spi(h.env());
  Access a = h.at(kFc, 1);
  EXPECT_EQ(spi.write(a, 0, 0x08, 1u << 4), Acc::kFault);
  ASSERT_EQ(h.faults.size(), 1u);
  EXPECT_NE(h.faults[0].find("SPI receive (SPIM0 RX channel) is not modelled"), std::string::npos);
}

}  // namespace
