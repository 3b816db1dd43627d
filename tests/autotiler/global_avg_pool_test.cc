// global_avg_pool end to end: a graph with it parses, tiles (one channel tile, or several
// double-buffered ones in a small L1), plans, generates and runs bit-exact against the
// reference executor on the host and on gap8-emu.
#include <gtest/gtest.h>

#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"

namespace at {
namespace {

// Odd channel counts and a map that is not a multiple of 2 or 4, after a conv.
const char* kOddGraph = R"(name: gap_odd
input: {name: x, shape: [5, 13, 11], frac: 9}
nodes:
  - name: conv
    inputs: [x]
    output: {name: c, frac: 9}
    body: [conv: {k: 3, stride: 1, pad: 1, out: 19}]
    weights: {synthetic: {seed: 5}, frac: 11}
  - name: gap
    inputs: [c]
    output: g
    body: [global_avg_pool]
)";

void run(const Graph& g, Target target, int64_t l1_budget, int want_tiles) {
  std::string why;
  if (!target_available(target, &why)) GTEST_SKIP() << why;
  RunOptions o;
  o.target = target;
  o.compile.source_name = g.name + ".yaml";
  o.compile.tiling.l1_budget = l1_budget;
  RunResult r;
  std::string err;
  ASSERT_TRUE(run_graph(g, o, &r, &err)) << err;
  bool found = false;
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const NodeTiling& nt = r.compiled.tiling.nodes[i];
    if (nt.nk.kind != OpKind::kGlobalAvgPool) continue;
    found = true;
    if (want_tiles > 0) {
      EXPECT_EQ(nt.best.n_kout, want_tiles) << nt.best.label();
    } else {
      EXPECT_GT(nt.best.n_kout, 1) << nt.best.label();
    }
  }
  EXPECT_TRUE(found);
  for (const LayerResult& l : r.layers) EXPECT_TRUE(l.match) << l.name;
  EXPECT_TRUE(r.bit_exact);
}

Graph example() {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(AT_SOURCE_DIR "/graphs/examples/gap_head.yaml", &g, &err)) << err;
  return g;
}

Graph odd() {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_text(kOddGraph, "gap_odd.yaml", &g, &err)) << err;
  return g;
}

TEST(GlobalAvgPoolFlow, ShapeAndTiling) {
  const Graph g = odd();
  ASSERT_EQ(g.tensors.back().shape, (Shape{19, 1, 1}));
  TilingOptions o;
  o.l1_budget = 2048;  // 19 maps of 286 bytes: several channel tiles
  TilingPlan p;
  std::string err;
  ASSERT_TRUE(tile_graph(g, o, &p, &err)) << err;
  const Tiling& t = p.nodes[1].best;
  EXPECT_GT(t.n_kout, 1);
  EXPECT_LE(t.l1_bytes, o.l1_budget);
  ASSERT_NE(t.buffer("in"), nullptr);
  EXPECT_EQ(t.buffer("in")->copies, 2);
}

TEST(GlobalAvgPoolFlow, BitExactOnTheHost) {
  run(example(), Target::kHost, kDefaultL1Budget, 1);
  run(odd(), Target::kHost, kDefaultL1Budget, 1);
  run(odd(), Target::kHost, 2048, -1);
}

TEST(GlobalAvgPoolFlow, BitExactOnTheEmulator) {
  run(example(), Target::kEmu, kDefaultL1Budget, 1);
  run(odd(), Target::kEmu, 2048, -1);
}

}  // namespace
}  // namespace at
