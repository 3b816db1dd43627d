// The emulator's HiMax camera and SPI devices (runtime/emu/camera.cc, spi.cc) and their
// runtime API on both backends: the guest program tests/guest/app/devices.c on gap8-emu
// and natively against rt_host must print the same hashes of the captured windows and send
// the same bytes; on the emulator the device log's stamps follow the timing model.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_files.h"

namespace at {
namespace {

using namespace app::testing;

const std::string kEmu = AT_GAP8_EMU;
const std::string kElf = std::string(AT_GUEST_APP_DIR) + "/app_devices.elf";
const std::string kNative = AT_NATIVE_DEVICES;

struct Shell {
  int status = -1;
  std::string out;
};

Shell sh(const std::string& cmd) {
  Shell r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
  return r;
}

// Three frames named so that only numeric order is right (1, 2, 10), and a stray file.
// Returns the expected console and SPI bytes of devices.c.
void make_frames(const std::string& d, std::string* console, std::string* spi) {
  const int numbers[3] = {1, 2, 10};
  for (int k = 0; k < 3; ++k)
    app::testing::write_pgm(d + "/frame_" + std::to_string(numbers[k]) + ".pgm", 324, 244,
                            uint32_t(100 + k));
  app::testing::write_file(d + "/labels.txt", "0\n0\n0\n");
  console->clear();
  spi->clear();
  for (int k = 0; k < 3; ++k) {
    const std::string f = read(d + "/frame_" + std::to_string(numbers[k]) + ".pgm");
    const size_t raster = f.size() - 324 * 244;
    std::string win;
    for (int y = 0; y < 8; ++y) win += f.substr(raster + size_t(20 + y) * 324 + 10, 16);
    uint32_t h = 2166136261u;
    for (unsigned char c : win) h = (h ^ c) * 16777619u;
    char line[64];
    std::snprintf(line, sizeof line, "frame %d hash %08x\n", k, h);
    *console += line;
    *spi += win.substr(0, size_t(4 + k));
  }
  *console += "done\n";
}

bool guest_available() {
  return !kEmu.empty() && std::ifstream(kElf).good();
}

TEST(AppDevices, NativeCameraAndSpi) {
  const std::string d = app::testing::scratch_dir();
  std::string console, spi;
  make_frames(d + "/frames", &console, &spi);
  Shell r =
      sh("RT_CAMERA_FRAMES='" + d + "/frames' RT_SPI_OUT='" + d + "/spi.bin' '" + kNative + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, console);
  EXPECT_EQ(read(d + "/spi.bin"), spi);
}

TEST(AppDevices, EmulatorCameraAndSpi) {
  if (!guest_available()) GTEST_SKIP() << "gap8-emu or the guest build is absent";
  const std::string d = app::testing::scratch_dir();
  std::string console, spi;
  make_frames(d + "/frames", &console, &spi);
  // 50 MHz and 50 fps: a frame period is 1,000,000 FC cycles; SPI at 1 MHz: 400 cycles/byte.
  Shell r = sh("'" + kEmu + "' -q --fc-mhz 50 --cl-mhz 50 --frames '" + d +
               "/frames' --camera-fps 50 --spi-mhz 1 --spi-out '" + d + "/spi.bin' --device-log '" +
               d + "/dev.log' '" + kElf + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, console);
  EXPECT_EQ(read(d + "/spi.bin"), spi);
  // The log: each capture one period from its start; a capture queued while the sensor is
  // idle starts at once; SPI sends take 8 bits per byte at 1 MHz.
  std::istringstream log(read(d + "/dev.log"));
  std::string dev, name, w;
  unsigned long long k, q, s, e, bytes;
  int cams = 0, spis = 0;
  unsigned long long prev_done = 0;
  while (log >> dev) {
    if (dev == "camera") {
      ASSERT_TRUE(log >> k >> name >> w >> q >> w >> s >> w >> e);
      EXPECT_EQ(k, unsigned(cams));
      EXPECT_EQ(name, "frame_" + std::to_string(cams == 2 ? 10 : cams + 1) + ".pgm");
      EXPECT_EQ(s, std::max(q, prev_done));
      EXPECT_EQ(e - s, 1000000u);
      prev_done = e;
      ++cams;
    } else {
      ASSERT_EQ(dev, "spi");
      ASSERT_TRUE(log >> k >> w >> bytes >> w >> q >> w >> s >> w >> e);
      EXPECT_EQ(bytes, 4u + k);
      EXPECT_EQ(e - s, bytes * 400);
      ++spis;
    }
  }
  EXPECT_EQ(cams, 3);
  EXPECT_EQ(spis, 3);
}

TEST(AppDevices, EmulatorDeviceErrors) {
  if (!guest_available()) GTEST_SKIP() << "gap8-emu or the guest build is absent";
  const std::string d = app::testing::scratch_dir();
  // No camera frames given: the first capture is a device error (exit 107).
  Shell r = sh("'" + kEmu + "' -q '" + kElf + "'");
  EXPECT_EQ(r.status, 107) << r.out;
  EXPECT_TRUE(has(r.out, "no camera frames (run gap8-emu with --frames DIR)")) << r.out;
  // Two frames for a program that captures three.
  app::testing::write_pgm(d + "/f/frame_1.pgm", 324, 244, 1);
  app::testing::write_pgm(d + "/f/frame_2.pgm", 324, 244, 2);
  r = sh("'" + kEmu + "' -q --frames '" + d + "/f' '" + kElf + "'");
  EXPECT_EQ(r.status, 107) << r.out;
  EXPECT_TRUE(has(r.out, "no frame left (2 in the --frames folder)")) << r.out;
  // A frame of the wrong size.
  app::testing::write_pgm(d + "/g/frame_1.pgm", 320, 240, 1);
  r = sh("'" + kEmu + "' -q --frames '" + d + "/g' '" + kElf + "'");
  EXPECT_EQ(r.status, 107) << r.out;
  EXPECT_TRUE(has(r.out, "not a 324x244 8-bit binary PGM")) << r.out;
  // The sensor's range, and a folder without frames.
  r = sh("'" + kEmu + "' -q --frames '" + d + "/f' --camera-fps 61 '" + kElf + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(has(r.out, "--camera-fps must be in (0, 60]")) << r.out;
  r = sh("'" + kEmu + "' -q --frames '" + d + "' '" + kElf + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(has(r.out, "no .pgm frames in the folder (--frames)")) << r.out;
}

}  // namespace
}  // namespace at
