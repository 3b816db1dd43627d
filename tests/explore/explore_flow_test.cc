// The glue from a compile-flow run to the exploration's input, in memory: the graph is
// compiled (tiling, L2 plan) for real, the emulator's figures are made up.
#include <gtest/gtest.h>

#include "explore/flow_input.h"
#include "explore/frame_model.h"
#include "front/parse.h"

namespace at::explore {
namespace {

TEST(ExploreFlow, InputFromRun) {
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_file(AT_EXPLORE_GRAPHS_DIR "/examples/tiny_residual.yaml", &g, &err))
      << err;
  RunResult r;
  r.target = Target::kEmu;
  ASSERT_TRUE(compile_graph(g, CompileOptions(), &r.compiled, &err)) << err;
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    LayerResult l;
    l.name = g.nodes[i].name;
    l.macs = 1000 * int64_t(i + 1);
    l.cycles = 5000 + 100 * i;
    l.l3_cycles = 200;
    l.dma_stall = 50;
    l.predicted = 4000;
    l.tiling = r.compiled.tiling.nodes[i].best.label();
    r.layers.push_back(l);
  }
  ExploreInput in;
  ASSERT_TRUE(explore_input_from_run(g, r, 50, &in, &err)) << err;
  ASSERT_EQ(in.layers.size(), g.nodes.size());
  for (size_t i = 0; i < in.layers.size(); ++i) {
    const LayerFigures& l = in.layers[i];
    EXPECT_EQ(l.cluster_cycles, int64_t(5000 + 100 * i - 200));
    EXPECT_EQ(l.l3_cycles, 200);
    EXPECT_EQ(l.l3_clock_mhz, 50);
    EXPECT_EQ(l.predicted_cycles, 4000);
    ASSERT_FALSE(l.candidates.empty()) << l.name;
    EXPECT_LE(l.candidates.size(), kReportedCandidates + 1);
    int chosen = 0;
    for (const TilingCandidate& c : l.candidates) chosen += c.chosen;
    EXPECT_EQ(chosen, 1) << l.name;
  }
  EXPECT_TRUE(in.has_l2_plan);
  EXPECT_FALSE(in.l2_plan.buffers.empty());
  // The L3 time of a run counts at the emulator's clock at every operating point.
  const PowerParams p;
  const FrameEval a = evaluate_frame(in.layers, p, {1.0, 50, 100});
  const FrameEval b = evaluate_frame(in.layers, p, {1.0, 100, 100});
  EXPECT_NEAR(a.layers[0].l3_s, 200 / 50e6, 1e-15);
  EXPECT_NEAR(b.layers[0].l3_s, 200 / 50e6, 1e-15);

  r.target = Target::kHost;
  EXPECT_FALSE(explore_input_from_run(g, r, 50, &in, &err));
  EXPECT_EQ(err, "explore needs a run on the emulator (cycles)");
}

}  // namespace
}  // namespace at::explore
