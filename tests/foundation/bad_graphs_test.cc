// The bad-graph corpus: every graphs/bad/NAME.yaml must fail with exactly the diagnostics in
// graphs/bad/NAME.err, byte for byte. Files are parsed as "bad/NAME.yaml" from graphs/, so
// the messages carry that relative name. AT_UPDATE_EXPECTED=1 rewrites the .err files (then
// review the diff).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "front/parse.h"

namespace at {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> corpus() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(AT_GRAPHS_DIR) / "bad"))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

class BadGraph : public testing::TestWithParam<std::string> {};

TEST_P(BadGraph, ExactDiagnostics) {
  const fs::path dir = fs::path(AT_GRAPHS_DIR);
  const fs::path old = fs::current_path();
  fs::current_path(dir);  // so the messages name "bad/NAME.yaml", not a machine's path
  Graph g;
  std::string err;
  const bool ok = parse_graph_file("bad/" + GetParam() + ".yaml", &g, &err);
  fs::current_path(old);
  ASSERT_FALSE(ok) << GetParam() << " parsed without an error";
  const fs::path expected = dir / "bad" / (GetParam() + ".err");
  if (std::getenv("AT_UPDATE_EXPECTED")) std::ofstream(expected, std::ios::binary) << err;
  ASSERT_TRUE(fs::exists(expected)) << "missing " << expected << "; got:\n" << err;
  EXPECT_EQ(err, slurp(expected));
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadGraph, testing::ValuesIn(corpus()),
                         [](const testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(BadGraphCorpus, AtLeast25) {
  EXPECT_GE(corpus().size(), 25u);
}

}  // namespace
}  // namespace at
