// The gap8-emu command: every output file option fails the same way before the run, every
// input must be a regular file of a bounded size, option values out of range are usage
// errors (exit 2), an odd entry point has its own message. Each case asserts the exit code
// and the first line on stderr.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "emu_test_util.h"

namespace {

using namespace emutest;

struct Cli {
  int status = -1;
  std::string err;  // the first line on stderr
};

std::string quote(const std::string& s) {
  return "'" + s + "'";
}

// Runs gap8-emu -q with args (already quoted); a timeout keeps a blocking open from hanging
// the test.
Cli run_cli(const std::string& args) {
  const std::string cmd = "timeout 20 " + quote(GAP8_EMU_BIN) + " -q " + args + " 2>&1 >/dev/null";
  Cli r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  std::string all;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) all.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = all.substr(0, all.find('\n'));
  return r;
}

std::string make_dir();

std::string dir() {
  static const std::string d = make_dir();
  return d;
}

// Removes the folder of the test files (FIFOs, links) when the tests end.
struct Cleanup : ::testing::Environment {
  void TearDown() override { std::system(("rm -rf " + quote(dir())).c_str()); }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);

std::string make_dir() {
  std::string p = ::testing::TempDir() + "emu_cli_" + std::to_string(getpid());
  ::mkdir(p.c_str(), 0755);
  ::mkdir((p + "/folder").c_str(), 0755);
  ::mkfifo((p + "/fifo").c_str(), 0644);
  if (::symlink("/dev/urandom", (p + "/random").c_str()) != 0) std::perror("symlink");
  return p;
}

// A one-segment ELF at 0x1C000000 that exits with status 7, its entry at entry.
std::string write_elf(const std::string& name, uint32_t entry = 0x1C000000) {
  std::vector<uint32_t> code = exit_with(7);
  std::vector<uint8_t> b(84, 0);
  auto put32 = [&](size_t at, uint32_t v) {
    for (int k = 0; k < 4; ++k) b[at + k] = static_cast<uint8_t>(v >> (8 * k));
  };
  b[0] = 0x7f, b[1] = 'E', b[2] = 'L', b[3] = 'F', b[4] = 1, b[5] = 1, b[6] = 1;
  b[16] = 2, b[18] = 243, b[20] = 1;  // executable, RISC-V, version 1
  put32(24, entry), put32(28, 52);    // entry, program headers at 52
  b[40] = 52, b[42] = 32, b[44] = 1;  // header size, one 32-byte program header
  put32(52, 1), put32(56, 84);        // PT_LOAD, data at 84
  put32(60, 0x1C000000), put32(64, 0x1C000000);
  put32(68, uint32_t(code.size() * 4)), put32(72, uint32_t(code.size() * 4));
  for (uint32_t w : code)
    for (int k = 0; k < 4; ++k) b.push_back(static_cast<uint8_t>(w >> (8 * k)));
  const std::string path = dir() + "/" + name;
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  return path;
}

TEST(EmuCli, TheTestProgramRuns) {
  Cli r = run_cli(quote(write_elf("ok.elf")));
  EXPECT_EQ(r.status, 7) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(EmuCli, EveryOutputFileFailsBeforeTheRun) {
  const std::string elf = quote(write_elf("ok.elf"));
  for (const char* opt : {"--stats", "--trace", "--itrace", "--spi-out", "--device-log"}) {
    const std::string missing = dir() + "/no_such_folder/out";
    Cli r = run_cli(std::string(opt) + " " + quote(missing) + " " + elf);
    EXPECT_EQ(r.status, 1) << opt;
    EXPECT_EQ(r.err, "gap8-emu: error: " + missing + ": cannot write (" + opt +
                         "): No such file or directory");
    const std::string folder = dir() + "/folder";
    r = run_cli(std::string(opt) + " " + quote(folder) + " " + elf);
    EXPECT_EQ(r.status, 1) << opt;
    EXPECT_EQ(r.err, "gap8-emu: error: " + folder + ": cannot write (" + opt + "): Is a directory");
  }
}

TEST(EmuCli, InputsMustBeRegularFiles) {
  const std::string elf = quote(write_elf("ok.elf"));
  const std::string d = dir();
  const struct {
    std::string path, what;
  } bad[] = {{d + "/fifo", "a FIFO"},
             {d + "/folder", "a directory"},
             {"/dev/zero", "a character device"},
             {d + "/random", "a character device"}};
  for (const auto& b : bad) {
    const std::string msg = "gap8-emu: error: " + b.path + ": " + b.what + ", not a regular file";
    Cli r = run_cli(quote(b.path));
    EXPECT_EQ(r.status, 1) << b.path;
    EXPECT_EQ(r.err, msg);
    r = run_cli("--l3 " + quote(b.path) + " " + elf);
    EXPECT_EQ(r.status, 1) << b.path;
    EXPECT_EQ(r.err, msg + " (--l3: the HyperRAM holds 8 MB)");
  }
  // A frame that is a FIFO is refused when the folder is listed.
  const std::string frames = d + "/frames";
  ::mkdir(frames.c_str(), 0755);
  ::mkfifo((frames + "/frame_1.pgm").c_str(), 0644);
  Cli r = run_cli("--frames " + quote(frames) + " " + elf);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "gap8-emu: error: " + frames + "/frame_1.pgm: a FIFO, not a regular file (--frames)");
}

TEST(EmuCli, AnL3LargerThanTheHyperRamIsRefusedBeforeItIsRead) {
  const std::string big = dir() + "/big.bin";
  { std::ofstream(big, std::ios::binary); }
  ASSERT_EQ(::truncate(big.c_str(), 64ll << 30), 0);  // sparse: too slow to read whole
  Cli r = run_cli("--l3 " + quote(big) + " " + quote(write_elf("ok.elf")));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "gap8-emu: error: " + big +
                       ": larger than 8388608 bytes (--l3: the HyperRAM holds 8 MB)");
  ::unlink(big.c_str());
}

TEST(EmuCli, BadOptionValuesAreUsageErrors) {
  const std::string elf = quote(write_elf("ok.elf"));
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"--fc-mhz abc", "--fc-mhz needs a number"},
      {"--fc-mhz ' 5'", "--fc-mhz needs a number"},
      {"--fc-mhz 0", "--fc-mhz must be between 0.001 and 10000 MHz"},
      {"--cl-mhz nan", "--cl-mhz must be between 0.001 and 10000 MHz"},
      {"--hyper-mbps inf", "--hyper-mbps must be between 0.001 and 100000"},
      {"--max-cycles -1", "--max-cycles needs a count"},
      {"--max-cycles ' -1'", "--max-cycles needs a count"},
      {"--max-cycles 1e3", "--max-cycles needs a count"},
      {"--max-cycles 99999999999999999999999", "--max-cycles needs a count"},
      {"--camera-fps 0", "--camera-fps must be in (0, 60] (the HiMax sensor's range)"},
      {"--camera-fps 61", "--camera-fps must be in (0, 60] (the HiMax sensor's range)"},
      {"--spi-mhz 0", "--spi-mhz must be between 0.001 and 100"},
      {"--platform gap9", "unknown platform 'gap9' (expected gap8|pulp-open)"},
      {"--trace ''", "--trace needs a file"},
      {"--frames ''", "--frames needs a path"},
      {"--bogus", "unknown option --bogus"},
  };
  for (const auto& c : cases) {
    Cli r = run_cli(std::string(c.args) + " " + elf);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_EQ(r.err, std::string("gap8-emu: error: ") + c.message) << c.args;
  }
  Cli r = run_cli("");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "gap8-emu: error: no program given");
  r = run_cli(elf + " " + elf);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "gap8-emu: error: more than one program given");
}

TEST(EmuCli, LimitsPastTheClockAndDoubleDashAreAccepted) {
  const std::string elf = quote(write_elf("ok.elf"));
  EXPECT_EQ(run_cli("--max-cycles 18446744073709551615 " + elf).status, 7);
  EXPECT_EQ(run_cli("-- " + elf).status, 7);
}

TEST(EmuCli, AnOddEntryPointIsNamedAsSuch) {
  const std::string elf = write_elf("odd.elf", 0x1C000001);
  Cli r = run_cli(quote(elf));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "gap8-emu: error: " + elf + ": entry point 0x1c000001 is not 2-byte aligned");
  // Reached otherwise (the in-process API), it is a misaligned fetch, not a bad address.
  gap8emu::Emulator emu{gap8emu::EmuConfig()};
  emu.set_entry(0x1C000001);
  gap8emu::RunResult res = emu.run();
  EXPECT_EQ(res.reason, gap8emu::StopReason::kMisaligned);
  EXPECT_EQ(res.exit_code, 101);
  EXPECT_NE(res.message.find("instruction fetch from an odd address"), std::string::npos)
      << res.message;
}

}  // namespace
