// The autotiler command's weak spots a hostile user found, each with its exit code and
// message: empty arguments, "--", options that do not apply to the chosen mode, --version,
// an L2 overflow naming its node and the option that helps.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_capture.h"

namespace at {
namespace {

const std::string kGraphs = AT_GRAPHS_DIR;
const std::string kSynthetic = kGraphs + "/dronet_synthetic.yaml";

using test::CliOut;
using test::run_cli;

TEST(CliMessages, EmptyArgumentsAreUsageErrors) {
  CliOut r = run_cli({"info", ""});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "autotiler info: GRAPH is empty\n(see autotiler info --help)\n");
  r = run_cli({"ref", kSynthetic, "--weights", ""});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err.rfind("autotiler ref: option --weights needs a non-empty value\n", 0), 0u);
  r = run_cli({"ref", kSynthetic, "--dump="});
  EXPECT_EQ(r.rc, 2);
}

TEST(CliMessages, DoubleDashEndsTheOptions) {
  CliOut r = run_cli({"info", "--", kSynthetic});
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out.rfind("graph dronet_synthetic:", 0), 0u);
  // After "--" a name starting with '-' is a file name, not an option.
  r = run_cli({"info", "--", "--no-such.yaml"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err.rfind("--no-such.yaml: error: cannot read the graph file", 0), 0u) << r.err;
  r = run_cli({"info", "--no-such.yaml"});
  EXPECT_EQ(r.rc, 2);
}

TEST(CliMessages, OptionsThatDoNotApplyAreUsageErrors) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"eval", kSynthetic, "--dataset", ".", "--mhz", "40"},
       "autotiler eval: option --mhz applies only with --target emu\n"},
      {{"eval", kSynthetic, "--dataset", ".", "--target", "host", "--mhz", "40"},
       "autotiler eval: option --mhz applies only with --target emu\n"},
      {{"stream", kSynthetic, "--frames", ".", "--mhz=40"},
       "autotiler stream: option --mhz applies only with --target emu\n"},
      {{"run", kSynthetic, "--target", "host", "--mhz", "40"},
       "autotiler run: option --mhz applies only with --target emu\n"},
      {{"run", kSynthetic, "--target", "host", "--in-process"},
       "autotiler run: option --in-process applies only with --target emu\n"},
      {{"tile", kSynthetic, "--weights", "w"},
       "autotiler tile: option --weights applies only with --measure\n"},
      {{"tile", kSynthetic, "--stream"},
       "autotiler tile: option --stream applies only with --measure\n"},
      {{"calibrate", "--input", "f.pgm"},
       "autotiler calibrate: option --input applies only with --graph\n"},
      {{"explore", "--from-json", "f.json", "-o", "d", "--weights", "w"},
       "autotiler explore: option --weights applies only with GRAPH, not --from-json\n"},
  };
  for (const auto& [args, msg] : cases) {
    const CliOut r = run_cli(args);
    EXPECT_EQ(r.rc, 2) << args[0];
    EXPECT_EQ(r.err, msg + "(see autotiler " + args[0] + " --help)\n");
  }
}

TEST(CliMessages, Version) {
  const CliOut r = run_cli({"--version"});
  EXPECT_EQ(r.rc, 0);
  EXPECT_EQ(r.out.rfind("autotiler ", 0), 0u);
  EXPECT_EQ(r.out.back(), '\n');
}

// One conv whose weights (450 KB) do not fit the L2 heap whole: the plan's error names the
// node and its buffers and suggests --stream, with which the plan fits.
TEST(CliMessages, L2OverflowNamesTheNodeAndSuggestsStream) {
  const std::string path = ::testing::TempDir() + "/cli_messages_big_weights.yaml";
  std::ofstream(path) << "name: big_weights\n"
                         "input: {name: x, shape: [160, 8, 8], frac: 8}\n"
                         "nodes:\n"
                         "  - name: wide\n"
                         "    inputs: [x]\n"
                         "    output: {name: y, frac: 8}\n"
                         "    body: [conv: {k: 3, pad: 1, out: 160}]\n"
                         "    weights: {synthetic: {seed: 1, range: [-64, 63]}, frac: 8}\n"
                         "outputs: [y]\n";
  CliOut r = run_cli({"plan", path});
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err,
            "two-stack plan needs 501760 bytes of L2 (490 KB), more than the capacity of 458752 "
            "bytes; the most bytes live at once, 501760, are at node 'wide' (wide.params 460800 "
            "B, x 20480 B, y 20480 B); try --stream (weights streamed from L3 in chunks, not kept "
            "whole in L2)\n");
  r = run_cli({"plan", path, "--stream"});
  EXPECT_EQ(r.rc, 0) << r.err;
}

TEST(CliMessages, CalibrateChecksItsOutputBeforeTheWork) {
  const CliOut r = run_cli({"calibrate", "-o", "/no/such/folder/table.inc"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(
      r.err,
      "/no/such/folder/table.inc: error: cannot write the file (No such file or directory)\n");
}

}  // namespace
}  // namespace at
