// DroNet from graphs/dronet.yaml through the front end: the same buffers as the hand-built
// IR of dronet_ir.h, and the paper's figures for every planner.
#include <gtest/gtest.h>

#include "dronet_ir.h"
#include "front/parse.h"
#include "memory/memory_plan.h"

#ifndef AT_DRONET_YAML
#error "AT_DRONET_YAML (graphs/dronet.yaml) must be defined by CMake"
#endif

namespace at::mem {
namespace {

Graph parsed() {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(AT_DRONET_YAML, &g, &err)) << err;
  return g;
}

MemoryPlan plan(const Graph& g, const std::string& planner) {
  MemoryPlan mp;
  std::string err;
  PlanOptions opt;
  opt.planner = planner;
  EXPECT_TRUE(plan_memory(g, opt, &mp, &err)) << err;
  EXPECT_TRUE(verify_plan(mp.buffers, mp.plan, &err)) << err;
  return mp;
}

TEST(MemoryDronetYaml, SameBuffersAsTheHandBuiltIr) {
  const Graph g = parsed();
  ASSERT_EQ(g.nodes.size(), 18u);
  const MemoryPlan a = plan(g, "two-stack");
  const MemoryPlan b = plan(testing::dronet_graph(), "two-stack");
  ASSERT_EQ(a.buffers.size(), b.buffers.size());
  for (size_t i = 0; i < a.buffers.size(); ++i) {
    EXPECT_EQ(a.buffers[i].size, b.buffers[i].size) << i;
    EXPECT_EQ(a.buffers[i].first, b.buffers[i].first) << i;
    EXPECT_EQ(a.buffers[i].last, b.buffers[i].last) << i;
    EXPECT_EQ(a.buffers[i].kind, b.buffers[i].kind) << i;
  }
  EXPECT_EQ(a.l3_size, b.l3_size);
}

TEST(MemoryDronetYaml, PaperFigures) {
  const Graph g = parsed();
  const MemoryPlan two = plan(g, "two-stack");
  const MemoryPlan one = plan(g, "one-stack");
  const MemoryPlan off = plan(g, "offset");
  RecordProperty("two_stack", std::to_string(two.plan.peak));
  RecordProperty("one_stack", std::to_string(one.plan.peak));
  RecordProperty("offset", std::to_string(off.plan.peak));
  EXPECT_LE(two.plan.peak, 370 * 1024);  // the paper's 370 KB
  EXPECT_EQ(two.plan.peak, 378496);
  EXPECT_GT(one.plan.peak, 512 * 1024);  // one stack does not fit L2 (paper: 665 KB)
  EXPECT_EQ(off.plan.peak, 378496);
}

}  // namespace
}  // namespace at::mem
