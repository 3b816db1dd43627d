// runtime/pmsis's camera and SPI (pi_camera_*, pi_spi_send_async, pi_task_*): the PMSIS
// program tests/guest/pmsis/devices.c natively (pmsis_host) and on gap8-emu (pmsis_gap8)
// prints the hashes of the captured windows and sends the bytes that the runtime-API
// program of tests/app/app_devices_test.cc does, computed here from the frames.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace {

const std::string kEmu = RT_GAP8_EMU;
const std::string kElf = std::string(RT_PMSIS_GUEST_DIR) + "/pmsis_devices.elf";
const std::string kNative = RT_PMSIS_NATIVE;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int sh(const std::string& cmd, std::string* out) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out->append(buf, n);
  const int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

// Frames 1, 2, 10 (numeric order), pseudo-random pixels; the expected console and SPI bytes.
std::string make_frames(const std::string& d, std::string* console, std::string* spi) {
  const std::string dir = d + "/frames";
  mkdir(d.c_str(), 0777);
  mkdir(dir.c_str(), 0777);
  const int numbers[3] = {1, 2, 10};
  for (int k = 0; k < 3; ++k) {
    std::string s = "P5\n324 244\n255\n";
    const size_t raster = s.size();
    uint32_t x = uint32_t(100 + k) * 2654435761u + 1;
    for (int i = 0; i < 324 * 244; ++i) {
      x = x * 1664525u + 1013904223u;
      s += char(x >> 24);
    }
    std::ofstream(dir + "/frame_" + std::to_string(numbers[k]) + ".pgm", std::ios::binary) << s;
    std::string win;
    for (int y = 0; y < 8; ++y) win += s.substr(raster + size_t(20 + y) * 324 + 10, 16);
    uint32_t h = 2166136261u;
    for (unsigned char c : win) h = (h ^ c) * 16777619u;
    char line[64];
    std::snprintf(line, sizeof line, "frame %d hash %08x\n", k, h);
    *console += line;
    *spi += win.substr(0, size_t(4 + k));
  }
  *console += "done\n";
  return dir;
}

TEST(PmsisDevices, NativeCameraAndSpi) {
  const std::string d = ::testing::TempDir() + "/pmsis_devices_native";
  std::string console, spi, out;
  const std::string frames = make_frames(d, &console, &spi);
  std::remove((d + "/spi.bin").c_str());
  ASSERT_EQ(sh("RT_CAMERA_FRAMES='" + frames + "' RT_SPI_OUT='" + d + "/spi.bin' '" + kNative + "'",
               &out),
            0)
      << out;
  EXPECT_EQ(out, console);
  EXPECT_EQ(read(d + "/spi.bin"), spi);
}

TEST(PmsisDevices, EmulatorCameraAndSpi) {
  if (kEmu.empty() || !std::ifstream(kElf).good())
    GTEST_SKIP() << "gap8-emu or the guest build is absent";
  const std::string d = ::testing::TempDir() + "/pmsis_devices_emu";
  std::string console, spi, out;
  const std::string frames = make_frames(d, &console, &spi);
  ASSERT_EQ(
      sh("'" + kEmu + "' -q --frames '" + frames + "' --spi-out '" + d + "/spi.bin' '" + kElf + "'",
         &out),
      0)
      << out;
  EXPECT_EQ(out, console);
  EXPECT_EQ(read(d + "/spi.bin"), spi);
}

}  // namespace
