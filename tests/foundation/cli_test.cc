// The autotiler command, run in memory: exit codes, help, tables, JSON, diagnostics.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_capture.h"

namespace at {
namespace {

const std::string kGraphs = AT_GRAPHS_DIR;
const std::string kRelease = std::string(AT_SHARED_DIR) + "/pulp-dronet-v1";

using test::CliOut;
using test::run_cli;

TEST(Cli, UsageAndHelp) {
  CliOut r = run_cli({});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("usage: autotiler COMMAND"), std::string::npos);
  r = run_cli({"--help"});
  EXPECT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("\n  info "), std::string::npos);
  EXPECT_NE(r.out.find("\n  ref "), std::string::npos);
  r = run_cli({"frobnicate"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err.rfind("autotiler: unknown command 'frobnicate'\n", 0), 0u);
  for (const cli::Command& c : cli::commands()) {
    r = run_cli({c.name, "--help"});
    EXPECT_EQ(r.rc, 0) << c.name;
    EXPECT_EQ(r.out.rfind(std::string("usage: autotiler ") + c.name, 0), 0u) << r.out;
  }
  r = run_cli({"info"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "autotiler info: missing GRAPH\n(see autotiler info --help)\n");
  r = run_cli({"info", "a.yaml", "--bogus"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "autotiler info: unknown option '--bogus'\n(see autotiler info --help)\n");
  r = run_cli({"ref", kGraphs + "/dronet_synthetic.yaml", "--mode", "fast"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "autotiler: unknown mode 'fast' (expected per_input_channel or int32)\n");
  r = run_cli({"ref", kGraphs + "/dronet_synthetic.yaml", "--seed", "x"});
  EXPECT_EQ(r.rc, 2);
}

TEST(Cli, InfoDronetTotals) {
  const CliOut r = run_cli({"info", kGraphs + "/dronet.yaml"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("convolution MACs 41,090,560, all MACs 41,103,104, parameters 320,226, "
                       "weight bytes 640,452\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(" 0  conv1   bias+conv5x5/2p2+pool2x2  1x200x200  32x50x50"),
            std::string::npos)
      << r.out;
  const CliOut j = run_cli({"info", kGraphs + "/dronet.yaml", "--json"});
  ASSERT_EQ(j.rc, 0);
  EXPECT_NE(j.out.find("\"conv_macs\": 41090560"), std::string::npos);
  EXPECT_NE(j.out.find("\"weight_bytes\": 640452"), std::string::npos);
  EXPECT_EQ(j.out.back(), '\n');
}

TEST(Cli, GraphErrorsAreLocatedAndExitOne) {
  std::ifstream f(kGraphs + "/bad/32_stride_zero.err");
  std::stringstream want;
  want << f.rdbuf();
  const CliOut r = run_cli({"info", kGraphs + "/bad/32_stride_zero.yaml"});
  EXPECT_EQ(r.rc, 1);
  // The same message, with the path as given.
  EXPECT_EQ(r.err, kGraphs + "/" + want.str());
  EXPECT_EQ(r.out, "");
}

TEST(Cli, RefSyntheticIsDeterministic) {
  const CliOut a = run_cli({"ref", kGraphs + "/examples/tiny_residual.yaml", "--float"});
  ASSERT_EQ(a.rc, 0) << a.err;
  EXPECT_EQ(a.out, run_cli({"ref", kGraphs + "/examples/tiny_residual.yaml", "--float"}).out);
  EXPECT_NE(a.out.find("input synthetic (seed 1)"), std::string::npos);
  EXPECT_NE(a.out, run_cli({"ref", kGraphs + "/examples/tiny_residual.yaml", "--seed", "2"}).out);
}

TEST(Cli, RefNeedsTheWeightFiles) {
  const CliOut r =
      run_cli({"ref", kGraphs + "/dronet.yaml", "--weights", kGraphs + "/no_such_dir"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, kGraphs + "/dronet.yaml:23:21: error: cannot open weights file " + kGraphs +
                       "/no_such_dir/weights_conv2d_1.hex\n");
  const CliOut n = run_cli({"ref", kGraphs + "/dronet.yaml"});
  EXPECT_EQ(n.rc, 1);
  EXPECT_EQ(n.err, kGraphs +
                       "/dronet.yaml:23:21: error: weights file weights_conv2d_1.hex: no weights "
                       "directory given (--weights DIR, or 'weights' in the graph file)\n");
}

TEST(Cli, RefDronetFrame22) {
  if (!std::ifstream(kRelease + "/frame_22.pgm").good())
    GTEST_SKIP() << "PULP-DroNet v1 release data not found in " << kRelease;
  const CliOut r = run_cli({"ref", kGraphs + "/dronet.yaml", "--weights", kRelease + "/weights",
                            "--input", kRelease + "/frame_22.pgm", "--json"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\"checksum\": 3583346007"), std::string::npos);
  EXPECT_NE(r.out.find("\"steering\": {\n      \"frac\": 11,\n      \"values\": [\n        193\n"),
            std::string::npos)
      << r.out;
  const CliOut t = run_cli({"ref", kGraphs + "/dronet_int32.yaml", "--weights",
                            kRelease + "/weights", "--input", kRelease + "/frame_22.pgm"});
  ASSERT_EQ(t.rc, 0) << t.err;
  EXPECT_NE(t.out.find("  steering (1x1x1, Q11): 192 (0.093750)\n"
                       "  collision (1x1x1, Q11): -6028 (-2.943359)\n"),
            std::string::npos)
      << t.out;
}

}  // namespace
}  // namespace at

namespace at {
namespace {

// --dump creates its folder and keeps every file inside it, whatever the tensor names hold.
TEST(Cli, RefDumpStaysInItsFolder) {
  namespace fs = std::filesystem;
  const fs::path top = fs::temp_directory_path() / ("at_cli_dump_" + std::to_string(getpid()));
  fs::remove_all(top);
  fs::create_directories(top);
  std::ofstream(top / "g.yaml") << R"(name: t
input: {name: x, shape: [1, 2, 2], frac: 8}
nodes:
  - {name: r, inputs: [x], output: '/../../X', body: [relu]}
  - {name: s, inputs: ['/../../X'], output: 'a b/..', body: [relu]}
)";
  const fs::path dir = top / "new" / "dump";
  const CliOut r = run_cli({"ref", (top / "g.yaml").string(), "--dump", dir.string()});
  EXPECT_EQ(r.rc, 0) << r.err;
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(top))
    names.push_back(fs::relative(e.path(), top).string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"g.yaml", "new", "new/dump", "new/dump/0__.._.._X.raw",
                                             "new/dump/1_a_b_...raw"}));
  fs::remove_all(top);
}

}  // namespace
}  // namespace at
