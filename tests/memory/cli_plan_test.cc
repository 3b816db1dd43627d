// `autotiler plan` with the memory flags (shared with generate and run): the plan the flags
// ask for, the SVG picture, the JSON, and usage errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli/commands.h"

namespace at {
namespace {

int run(const std::vector<std::string>& args, std::string* out, std::string* err) {
  std::ostringstream o, e;
  const int rc = cli::run_main(args, o, e);
  *out = o.str();
  *err = e.str();
  return rc;
}

const std::string kDronet = AT_SOURCE_DIR "/graphs/dronet.yaml";

TEST(CliPlan, PaperPlanByDefault) {
  std::string out, err;
  ASSERT_EQ(run({"plan", kDronet}, &out, &err), 0) << err;
  EXPECT_NE(out.find("L2 plan (two-stack): peak 378496 B"), std::string::npos) << out;
}

TEST(CliPlan, StreamingFlagsReachThePlan) {
  std::string out, err;
  ASSERT_EQ(run({"plan", kDronet, "--planner", "offset", "--reorder", "--inplace", "--stream",
                 "--l2-capacity", "262144"},
                &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("L2 plan (offset): peak 258496 B"), std::string::npos) << out;
  EXPECT_NE(out.find("weight streaming:"), std::string::npos);
  EXPECT_NE(out.find("chunks of"), std::string::npos);
  EXPECT_NE(out.find("prefetched during"), std::string::npos);
}

TEST(CliPlan, SvgAndJson) {
  const std::string svg = ::testing::TempDir() + "cli_plan_test.svg";
  std::string out, err;
  ASSERT_EQ(run({"plan", kDronet, "--svg", svg, "--json"}, &out, &err), 0) << err;
  std::ifstream f(svg);
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(ss.str().rfind("<svg", 0), 0u);
  EXPECT_NE(ss.str().find("</svg>"), std::string::npos);
  EXPECT_EQ(out.rfind("{", 0), 0u) << out.substr(0, 80);
  std::remove(svg.c_str());
}

TEST(CliPlan, Errors) {
  std::string out, err;
  // An unknown planner is a usage error, like any other bad option value.
  EXPECT_EQ(run({"plan", kDronet, "--planner", "best"}, &out, &err), 2);
  EXPECT_EQ(err.rfind("autotiler plan: option --planner takes one of two-stack, one-stack, offset, "
                      "got 'best'\n",
                      0),
            0u)
      << err;
  EXPECT_EQ(run({"plan", kDronet, "--planner", "one-stack"}, &out, &err), 1);
  EXPECT_NE(err.find("more than the capacity"), std::string::npos) << err;
  EXPECT_EQ(run({"plan", kDronet, "--chunk-bytes", "0"}, &out, &err), 2);
}

}  // namespace
}  // namespace at
