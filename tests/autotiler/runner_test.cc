// The runner (flow/runner.h): the command lines of both targets, and a small program built
// and run on the host and on gap8-emu (as a command and in process), its exit status and
// output as the caller sees them.
#include "flow/runner.h"

#include <gtest/gtest.h>

#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"

namespace at {
namespace {

TEST(Runner, HostCommandIsTheProgramWithTheRuntimeEnvironment) {
  ProgramIo io;
  io.l3_image = "w/l3.bin";
  Command c = program_command(Target::kHost, "w/program", io, EmuOptions{});
  EXPECT_EQ(c.argv, std::vector<std::string>({"w/program"}));
  EXPECT_EQ(c.env, std::vector<std::string>({"RT_L3_IMAGE=w/l3.bin"}));
  io.frames_dir = "w/frames";
  io.spi_out = "w/spi.bin";
  io.device_log = "w/devices.log";  // the emulator's alone
  c = program_command(Target::kHost, "w/program", io, EmuOptions{});
  EXPECT_EQ(c.env, std::vector<std::string>({"RT_L3_IMAGE=w/l3.bin", "RT_CAMERA_FRAMES=w/frames",
                                             "RT_SPI_OUT=w/spi.bin"}));
}

TEST(Runner, EmulatorCommandLine) {
  ProgramIo io;
  io.l3_image = "w/l3.bin";
  EmuOptions emu;
  emu.mhz = 100;
  emu.hyper_mbps = 166.5;
  emu.max_cycles = 123;
  Command c = program_command(Target::kEmu, "w/program.elf", io, emu);
  EXPECT_TRUE(c.env.empty());
  std::vector<std::string> want = {emulator_path(), "--fc-mhz", "100",          "--cl-mhz", "100",
                                   "--hyper-mbps",  "166.5",    "--max-cycles", "123",      "--l3",
                                   "w/l3.bin",      "-q",       "w/program.elf"};
  EXPECT_EQ(c.argv, want);
  // With the camera and the SPI link.
  io.frames_dir = "w/frames";
  io.spi_out = "w/spi.bin";
  io.device_log = "w/devices.log";
  emu.camera_fps = 30;
  emu.spi_mhz = 12.5;
  c = program_command(Target::kEmu, "w/program.elf", io, emu);
  want.insert(want.end() - 2, {"--frames", "w/frames", "--camera-fps", "30", "--spi-mhz", "12.5",
                               "--spi-out", "w/spi.bin", "--device-log", "w/devices.log"});
  EXPECT_EQ(c.argv, want);
}

// A program that prints its L3 image's first byte and exits with the status it is given.
Program tiny_program(Target t, int status) {
  Program p;
  p.target = t;
  p.files = {{"main.c",
              "#include \"rt/rt.h\"\n"
              "int main(void) {\n"
              "  rt_printf(\"hello %d\\n\", " +
                  std::to_string(status) +
                  ");\n"
                  "  rt_exit(" +
                  std::to_string(status) +
                  ");\n"
                  "  return 0;\n"
                  "}\n"},
             {"notes.txt", "not compiled"}};
  p.l3_image = {1, 2, 3};
  return p;
}

void build_and_run(Target t, bool in_process) {
  EmuOptions emu;
  emu.in_process = in_process;
  WorkDir work;
  std::string err;
  ASSERT_TRUE(work.open("", "runner-test", false, &err)) << err;
  Built b;
  ASSERT_TRUE(build(tiny_program(t, 0), work.path(), &b, &err)) << err;
  std::string image;
  ASSERT_TRUE(read_file(b.io.l3_image, &image));
  EXPECT_EQ(image, std::string("\x01\x02\x03", 3));
  Ran r;
  ASSERT_TRUE(run(b, emu, "the test program", {}, &r, &err)) << err;
  EXPECT_EQ(r.process.out, "hello 0\n");
  ASSERT_TRUE(build(tiny_program(t, 3), work.path(), &b, &err)) << err;
  int waits = 0;
  EXPECT_FALSE(run(
      b, EmuOptions{}, "the test program", [&] { ++waits; }, &r, &err));
  EXPECT_EQ(
      err.rfind(std::string("the test program failed ") +
                    (t == Target::kHost ? "on the host" : "on gap8-emu") + " (exit 3):\nhello 3\n",
                0),
      0u)
      << err;
}

TEST(Runner, BuildsAndRunsOnTheHost) {
  build_and_run(Target::kHost, false);
}

TEST(Runner, BuildsAndRunsOnTheEmulator) {
  std::string why;
  if (!check_target(Target::kEmu, &why)) GTEST_SKIP() << why;
  build_and_run(Target::kEmu, false);
  build_and_run(Target::kEmu, true);
}

// The emulator in process gives what the gap8-emu command gives: console, per-layer cycles.
TEST(Runner, EmulatorInProcessEqualsTheCommand) {
  std::string why, err;
  if (!check_target(Target::kEmu, &why)) GTEST_SKIP() << why;
  Graph g;
  ASSERT_TRUE(parse_graph_file(std::string(AT_SOURCE_DIR) + "/graphs/examples/tiny_residual.yaml",
                               &g, &err))
      << err;
  RunOptions o;
  o.target = Target::kEmu;
  RunResult a, b;
  ASSERT_TRUE(run_graph(g, o, &a, &err)) << err;
  o.emu_in_process = true;
  ASSERT_TRUE(run_graph(g, o, &b, &err)) << err;
  EXPECT_TRUE(a.bit_exact);
  EXPECT_EQ(a.console, b.console);
  EXPECT_GT(a.total_cycles, 0u);
  EXPECT_EQ(a.total_cycles, b.total_cycles);
}

}  // namespace
}  // namespace at
