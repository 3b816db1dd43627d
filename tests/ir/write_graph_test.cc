// The graph writer: parse(write(g)) == g and write is a fixed point, over the checked-in
// graphs and random graphs of every op in float32 and fixed16.
#include "front/write_graph.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "front/parse.h"
#include "graph_equal.h"
#include "random_ir_graph.h"

namespace at {
namespace {

void round_trip(const Graph& g, const std::string& file) {
  const std::string text = write_graph(g);
  Graph h;
  std::string err;
  ASSERT_TRUE(parse_graph_text(text, file, &h, &err)) << err << "\n" << text;
  std::string why;
  EXPECT_TRUE(test::same_graph(g, h, &why)) << why << "\n" << text;
  EXPECT_EQ(write_graph(h), text);
}

TEST(WriteGraph, CheckedInGraphsRoundTrip) {
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(AT_GRAPHS_DIR)) {
    const std::string p = e.path().string();
    if (e.path().extension() != ".yaml" || p.find("/bad/") != std::string::npos) continue;
    Graph g;
    std::string err;
    ASSERT_TRUE(parse_graph_file(p, &g, &err)) << err;
    SCOPED_TRACE(p);
    round_trip(g, p);
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(WriteGraph, RandomGraphsOfEveryOpRoundTrip) {
  for (const char* dtype : {"float32", "fixed16"})
    for (uint32_t seed = 1; seed <= 300; ++seed) {
      const std::string text = test::random_ir_graph(seed, dtype);
      Graph g;
      std::string err;
      ASSERT_TRUE(parse_graph_text(text, "random.yaml", &g, &err)) << err << "\n" << text;
      SCOPED_TRACE(text);
      round_trip(g, "random.yaml");
    }
}

TEST(WriteGraph, NamesAndRealsReadBack) {
  EXPECT_EQ(yaml_name("conv_1"), "conv_1");
  EXPECT_EQ(yaml_name("a/b.c-d"), "a/b.c-d");
  EXPECT_EQ(yaml_name("true"), "\"true\"");
  EXPECT_EQ(yaml_name("12"), "\"12\"");
  EXPECT_EQ(yaml_name("a: b"), "\"a: b\"");
  EXPECT_EQ(yaml_name("q\"\\"), "\"q\\\"\\\\\"");
  EXPECT_EQ(yaml_real(0.1f), "0.100000001");
  EXPECT_EQ(yaml_real(-INFINITY), "-.inf");
  EXPECT_EQ(yaml_real(6), "6");
}

}  // namespace
}  // namespace at
