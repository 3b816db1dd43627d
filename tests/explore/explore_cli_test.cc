// `autotiler explore` in memory: files written, exit codes, messages.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "explore_test_util.h"
#include "flow/toolchain.h"

namespace at::cli {
int cmd_explore(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
}

namespace at::explore {
namespace {

std::string temp_dir() {
  char tmpl[] = "/tmp/explore_cli_XXXXXX";
  const char* d = mkdtemp(tmpl);
  return d ? d : "";
}

TEST(ExploreCli, WritesBothFiles) {
  const std::string dir = temp_dir();
  ASSERT_FALSE(dir.empty());
  std::ostringstream out, err;
  const int rc = cli::cmd_explore({"--from-json", test::fixture_path("dronet_paper.json"),
                                   "--min-fps", "10", "--max-power-mw", "100", "-o", dir + "/r"},
                                  out, err);
  EXPECT_EQ(rc, 0) << err.str();
  EXPECT_NE(out.str().find("chosen: VDD"), std::string::npos) << out.str();
  const std::string json = test::read_text(dir + "/r/report.json");
  const std::string html = test::read_text(dir + "/r/report.html");
  EXPECT_NE(json.find("\"graph\": \"dronet\""), std::string::npos);
  EXPECT_NE(html.find("<svg id=\"chart-energy-heatmap\""), std::string::npos);
  // No host path in the report.
  EXPECT_EQ(json.find(dir), std::string::npos);
  EXPECT_EQ(html.find(dir), std::string::npos);
  std::system(("rm -rf " + dir).c_str());
}

// docs/report is what scripts/update-report.sh writes; it must be reproducible from the
// tree (the same command, byte for byte).
TEST(ExploreCli, DronetReportIsTheCheckedInOne) {
  const std::string release = AT_EXPLORE_SHARED_DIR "/pulp-dronet-v1";
  if (!std::ifstream(release + "/frame_22.pgm").good())
    GTEST_SKIP() << "PULP-DroNet v1 release data not found in " << release;
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  const std::string dir = temp_dir();
  ASSERT_FALSE(dir.empty());
  std::ostringstream out, err;
  ASSERT_EQ(cli::cmd_explore({AT_EXPLORE_GRAPHS_DIR "/dronet.yaml", "--weights",
                              release + "/weights", "--input", release + "/frame_22.pgm",
                              "--min-fps", "closed-loop", "--max-power-mw", "100", "-o", dir},
                             out, err),
            0)
      << err.str();
  for (const char* f : {"report.json", "report.html"})
    EXPECT_TRUE(test::read_text(dir + "/" + f) ==
                test::read_text(std::string(AT_EXPLORE_DOCS_DIR) + "/report/" + f))
        << f << " differs from docs/report/" << f << " (regenerate with scripts/update-report.sh)";
  std::system(("rm -rf " + dir).c_str());
}

// The frame-rate floor from the closed loop (what scripts/main.sh asks for).
TEST(ExploreCli, MinFpsFromTheClosedLoop) {
  const std::string dir = temp_dir();
  ASSERT_FALSE(dir.empty());
  std::ostringstream out, err;
  EXPECT_EQ(cli::cmd_explore({"--from-json", test::fixture_path("dronet_paper.json"), "--min-fps",
                              "closed-loop", "--max-power-mw", "100", "-o", dir},
                             out, err),
            0)
      << err.str();
  const std::string json = test::read_text(dir + "/report.json");
  EXPECT_NE(json.find("\"min_fps_from_closed_loop\": true"), std::string::npos);
  EXPECT_NE(
      test::read_text(dir + "/report.html").find("(from the closed loop: to stop within 4.00 m"),
      std::string::npos);
  EXPECT_NE(out.str().find("chosen: VDD"), std::string::npos) << out.str();
  std::system(("rm -rf " + dir).c_str());
  err.str("");
  EXPECT_EQ(cli::cmd_explore({"--from-json", "x.json", "-o", "d", "--min-fps", "closed"}, out, err),
            2);
  EXPECT_EQ(err.str(),
            "autotiler explore: option --min-fps needs a number >= 0 or 'closed-loop', got "
            "'closed'\n(see "
            "autotiler explore --help)\n");
}

TEST(ExploreCli, UsageAndInputErrors) {
  std::ostringstream out, err;
  EXPECT_EQ(cli::cmd_explore({"--from-json", test::fixture_path("dronet_paper.json")}, out, err),
            2);
  EXPECT_EQ(err.str(), "autotiler explore: missing -o DIR\n(see autotiler explore --help)\n");
  err.str("");
  EXPECT_EQ(cli::cmd_explore({"--from-json", "x.json", "-o", "d", "--min-fps", "ten"}, out, err),
            2);
  EXPECT_EQ(
      err.str(),
      "autotiler explore: option --min-fps needs a number >= 0 or 'closed-loop', got 'ten'\n(see "
      "autotiler explore --help)\n");
  err.str("");
  EXPECT_EQ(cli::cmd_explore({"--from-json", "no/such.json", "-o", "d"}, out, err), 1);
  EXPECT_EQ(err.str(), "no/such.json: error: cannot read the file\n");
  err.str("");
  EXPECT_EQ(cli::cmd_explore({"--help"}, out, err), 0);
  EXPECT_EQ(cli::cmd_explore({}, out, err), 2);  // GRAPH missing
}

}  // namespace
}  // namespace at::explore
