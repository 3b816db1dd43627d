// Per-node counts and the short op descriptions.
#include <gtest/gtest.h>

#include "front/parse.h"
#include "front/stats.h"

namespace at {
namespace {

TEST(Stats, TinyResidual) {
  Graph g;
  std::string err;
  ASSERT_TRUE(
      parse_graph_file(std::string(AT_GRAPHS_DIR) + "/examples/tiny_residual.yaml", &g, &err))
      << err;
  // conv_a: 8 x 16 x 16 outputs x 4 x 3 x 3 taps.
  NodeStats s = node_stats(g, g.nodes[0]);
  EXPECT_EQ(s.macs, 8 * 16 * 16 * 4 * 9);
  EXPECT_EQ(s.params, 8 * 4 * 9 + 8);
  EXPECT_EQ(s.weight_bytes, 2 * s.params);
  EXPECT_EQ(s.out_bytes, 8 * 16 * 16 * 2);
  EXPECT_EQ(s.in, (Shape{4, 16, 16}));
  EXPECT_EQ(describe(g.nodes[0]), "bias+conv3x3p1+relu");
  EXPECT_EQ(describe(g.nodes[1]), "bias+conv3x3/2p1");
  EXPECT_EQ(describe(g.nodes[3]), "add+relu");
  EXPECT_EQ(describe(g.nodes[4]), "pool2x2");
  s = node_stats(g, g.nodes[5]);  // linear 128 -> 10
  EXPECT_EQ(s.macs, 1280);
  EXPECT_EQ(s.params, 1290);
  s = node_stats(g, g.nodes[3]);
  EXPECT_EQ(s.macs, 0);
  EXPECT_EQ(s.params, 0);
  const GraphStats t = graph_stats(g);
  EXPECT_EQ(t.conv_macs, 73728 + 36864 + 2048);
  EXPECT_EQ(t.macs, t.conv_macs + 1280);
}

TEST(Stats, ConvMacsCountedBeforeThePoolingEpilogue) {
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_file(std::string(AT_GRAPHS_DIR) + "/dronet.yaml", &g, &err)) << err;
  const NodeStats s = node_stats(g, g.nodes[0]);
  EXPECT_EQ(s.macs, 8000000);  // 32 x 100 x 100 x 25, the output is 32x50x50 after the pool
  EXPECT_EQ(s.out, (Shape{32, 50, 50}));
  EXPECT_EQ(describe(g.nodes[0]), "bias+conv5x5/2p2+pool2x2");
}

}  // namespace
}  // namespace at
