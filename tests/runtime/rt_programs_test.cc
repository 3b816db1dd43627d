// Runs the runtime's test programs: the shared sources natively (against rt_host) and, when
// gap8-emu is built, as GAP8 ELFs on the emulator, requiring the same console output and
// exit status; and the plain RV32IM programs under qemu-riscv32 and gap8-emu, likewise.
// Paths come from CMake (RT_NATIVE_DIR, RT_GUEST_DIR, RT_GAP8_EMU, RT_QEMU; empty = absent);
// the environment variable RT_GUEST_DIR, if set, overrides the guest folder (for runs against
// a separately configured guest build).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

struct RunResult {
  std::string out;
  int status = -1;
};

std::string Quote(const std::string& s) {
  return "'" + s + "'";
}

RunResult RunCommand(const std::string& cmd) {
  RunResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
  return r;
}

std::string GuestDir() {
  const char* e = std::getenv("RT_GUEST_DIR");
  return e && *e ? e : RT_GUEST_DIR;
}

bool Exists(const std::string& path) {
  return std::ifstream(path).good();
}

// The L3 image of l3.c: byte i = (i * 13) ^ (i >> 9) ^ (i >> 17).
std::string L3Image() {
  std::string path = ::testing::TempDir() + "rt_programs_l3.bin";
  if (!Exists(path)) {
    std::vector<unsigned char> img(3 * 1024 * 1024);
    for (size_t i = 0; i < img.size(); i++)
      img[i] = static_cast<unsigned char>((i * 13u) ^ (i >> 9) ^ (i >> 17));
    // Written aside and renamed, so that tests running in parallel never see half a file.
    std::string tmp = path + "." + std::to_string(getpid());
    std::ofstream(tmp, std::ios::binary)
        .write(reinterpret_cast<const char*>(img.data()), static_cast<std::streamsize>(img.size()));
    std::rename(tmp.c_str(), path.c_str());
  }
  return path;
}

RunResult RunNative(const std::string& prog, bool l3) {
  std::string cmd = std::string(RT_NATIVE_DIR) + "/rt_host_" + prog;
  if (l3) cmd = "RT_L3_IMAGE=" + Quote(L3Image()) + " " + Quote(cmd);
  return RunCommand(cmd + " 2>/dev/null");
}

RunResult RunEmu(const std::string& elf, bool l3) {
  std::string cmd = Quote(RT_GAP8_EMU);
  if (l3) cmd += " --l3 " + Quote(L3Image());
  return RunCommand(cmd + " " + Quote(elf) + " 2>/dev/null");
}

std::string ParamName(const ::testing::TestParamInfo<const char*>& info) {
  return info.param;
}

class SharedProgram : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedProgram, NativeRunPasses) {
  std::string prog = GetParam();
  RunResult r = RunNative(prog, prog == "l3");
  EXPECT_EQ(r.status, 0) << r.out;
  if (prog != "hello") {
    EXPECT_NE(r.out.find(prog + " ok\n"), std::string::npos) << r.out;
  }
}

TEST_P(SharedProgram, EmulatorMatchesNative) {
  std::string prog = GetParam();
  if (std::string(RT_GAP8_EMU).empty()) GTEST_SKIP() << "gap8-emu is not built";
  std::string elf = GuestDir() + "/rt_" + prog + ".elf";
  if (!Exists(elf)) GTEST_SKIP() << "guest build missing: " << elf;
  RunResult native = RunNative(prog, prog == "l3");
  RunResult emu = RunEmu(elf, prog == "l3");
  EXPECT_EQ(emu.out, native.out);
  EXPECT_EQ(emu.status, native.status);
}

INSTANTIATE_TEST_SUITE_P(Rt, SharedProgram,
                         ::testing::Values("hello", "reduce", "fork", "dma", "l3"), ParamName);

TEST(Gap8Runtime, StackOverflowOfACoreIsCaughtByTheGuard) {
  if (std::string(RT_GAP8_EMU).empty()) GTEST_SKIP() << "gap8-emu is not built";
  std::string elf = GuestDir() + "/rt_overflow.elf";
  if (!Exists(elf)) GTEST_SKIP() << "guest build missing: " << elf;
  RunResult r = RunEmu(elf, false);
  EXPECT_EQ(r.status, 103) << "gap8-emu's stack-overflow exit code";
  EXPECT_EQ(r.out, "");
}

class PlainProgram : public ::testing::TestWithParam<const char*> {};

TEST_P(PlainProgram, QemuAndGap8EmuAgree) {
  if (std::string(RT_QEMU).empty()) GTEST_SKIP() << "qemu-riscv32 not found";
  if (std::string(RT_GAP8_EMU).empty()) GTEST_SKIP() << "gap8-emu is not built";
  std::string elf = GuestDir() + "/plain_" + GetParam() + ".elf";
  if (!Exists(elf)) GTEST_SKIP() << "guest build missing: " << elf;
  RunResult q = RunCommand(Quote(RT_QEMU) + " " + Quote(elf) + " 2>/dev/null");
  RunResult e = RunEmu(elf, false);
  EXPECT_FALSE(q.out.empty());
  EXPECT_EQ(e.out, q.out);
  EXPECT_EQ(e.status, q.status);
}

INSTANTIATE_TEST_SUITE_P(Rt, PlainProgram,
                         ::testing::Values("sort", "crc32", "matmul", "interp", "libc"), ParamName);

}  // namespace
