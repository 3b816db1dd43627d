// plan_memory on small hand-made graphs (lifetimes, sizes, L3 image, errors) and on
// DroNet (the paper's figures).
#include <gtest/gtest.h>

#include <random>

#include "dronet_ir.h"
#include "memory/exec_order.h"
#include "memory/memory_plan.h"
#include "memory/plan_svg.h"
#include "plan_variants.h"

namespace at::mem {
namespace {

Op op(OpKind k) {
  Op o;
  o.kind = k;
  return o;
}

// input 1x4x4 -> conv (3x3, 1 out) -> relu -> add(relu, conv) -> output: the conv output
// is a bypass that lives across the relu.
Graph small_graph() {
  Graph g;
  g.name = "small";
  g.input.tensor = "in";
  g.tensors = {{"in", {1, 4, 4}, 8, {}},
               {"c", {1, 4, 4}, 11, {}},
               {"r", {1, 4, 4}, 11, {}},
               {"s", {1, 4, 4}, 11, {}}};
  Node conv;
  conv.name = "conv";
  conv.inputs = {"in"};
  conv.output = "c";
  conv.ops = {op(OpKind::kSetBias), op(OpKind::kConv)};
  conv.weights = Param{9, 12, {}};
  conv.bias = Param{1, 11, {}};
  Node relu;
  relu.name = "relu";
  relu.inputs = {"c"};
  relu.output = "r";
  relu.ops = {op(OpKind::kRelu)};
  Node add;
  add.name = "add";
  add.inputs = {"r", "c"};
  add.output = "s";
  add.ops = {op(OpKind::kAdd)};
  g.nodes = {conv, relu, add};
  g.outputs = {"s"};
  return g;
}

TEST(MemoryPlan, LifetimesSizesAndL3) {
  const Graph g = small_graph();
  MemoryPlan mp;
  std::string err;
  ASSERT_TRUE(plan_memory(g, PlanOptions{}, &mp, &err)) << err;
  ASSERT_EQ(mp.buffers.size(), 5u);
  auto at = [&](const std::string& tensor) {
    const Buffer& b = mp.buffers[mp.tensor_buffer[g.tensor(tensor) - g.tensors.data()]];
    return std::make_tuple(b.name, b.first, b.last, b.size);
  };
  EXPECT_EQ(at("in"), std::make_tuple(std::string("in"), 0, 0, int64_t(32)));
  EXPECT_EQ(at("c"), std::make_tuple(std::string("c"), 0, 2, int64_t(32)));  // bypass
  EXPECT_EQ(at("r"), std::make_tuple(std::string("r"), 1, 2, int64_t(32)));
  EXPECT_EQ(at("s"), std::make_tuple(std::string("s"), 2, 2, int64_t(32)));  // output: to the end
  ASSERT_EQ(mp.weight_buffer, (std::vector<int>{2, -1, -1}));
  const Buffer& w = mp.buffers[2];
  EXPECT_EQ(w.name, "conv.params");
  EXPECT_EQ(w.kind, BufferKind::kWeights);
  EXPECT_EQ(w.size, 24 + 8);  // 18 B of weights and 2 B of bias, each rounded to 8
  EXPECT_EQ(w.first, 0);
  EXPECT_EQ(w.last, 0);
  EXPECT_EQ(mp.bias_offset_in_buffer[0], 24);
  EXPECT_EQ(mp.buffers[0].kind, BufferKind::kInput);
  EXPECT_EQ(mp.l3[0].weights_offset, 0);
  EXPECT_EQ(mp.l3[0].weights_bytes, 18);
  EXPECT_EQ(mp.l3[0].bias_offset, 24);
  EXPECT_EQ(mp.l3[0].bias_bytes, 2);
  EXPECT_EQ(mp.l3[1].weights_offset, -1);
  EXPECT_EQ(mp.l3_input_offset, 32);
  EXPECT_EQ(mp.l3_size, 64);
  EXPECT_EQ(mp.order, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(mp.plan.lower_bound, 96);
  EXPECT_TRUE(verify_plan(mp.buffers, mp.plan, &err)) << err;
}

TEST(MemoryPlan, Errors) {
  const Graph g = small_graph();
  MemoryPlan mp;
  std::string err;
  PlanOptions opt;
  opt.planner = "best";
  EXPECT_FALSE(plan_memory(g, opt, &mp, &err));
  EXPECT_EQ(err, "unknown planner 'best' (known: two-stack, one-stack, offset)");
  opt = PlanOptions{};
  opt.l2_capacity = 64;
  EXPECT_FALSE(plan_memory(g, opt, &mp, &err));
  EXPECT_NE(err.find("capacity of 64 bytes"), std::string::npos) << err;
  opt = PlanOptions{};
  opt.align = 0;
  EXPECT_FALSE(plan_memory(g, opt, &mp, &err));
  Graph bad = g;
  bad.nodes[1].inputs = {"nowhere"};
  EXPECT_FALSE(plan_memory(bad, PlanOptions{}, &mp, &err));
  EXPECT_EQ(err, "node 'relu' reads unknown tensor 'nowhere'");
}

TEST(MemoryPlan, DescribeIsDeterministic) {
  const Graph g = small_graph();
  MemoryPlan a, b;
  std::string err;
  ASSERT_TRUE(plan_memory(g, PlanOptions{}, &a, &err));
  ASSERT_TRUE(plan_memory(g, PlanOptions{}, &b, &err));
  EXPECT_EQ(describe(g, a), describe(g, b));
  EXPECT_EQ(describe_json(g, a), describe_json(g, b));
  const std::string t = describe(g, a);
  EXPECT_NE(t.find("L2 plan (two-stack): peak "), std::string::npos) << t;
  EXPECT_NE(t.find("conv.params"), std::string::npos);
  EXPECT_NE(t.find("<- peak"), std::string::npos);
  const std::string j = describe_json(g, a);
  EXPECT_EQ(j.front(), '{');
  EXPECT_NE(j.find("\"planner\": \"two-stack\""), std::string::npos);
  EXPECT_NE(j.find("\"order\": [\n    \"conv\",\n    \"relu\",\n    \"add\"\n  ]"),
            std::string::npos)
      << j;
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(MemoryPlan, SvgHasOneRectanglePerBuffer) {
  const Graph g = small_graph();
  MemoryPlan mp;
  std::string err;
  ASSERT_TRUE(plan_memory(g, PlanOptions{}, &mp, &err));
  const std::string svg = plan_svg(g, mp);
  EXPECT_EQ(svg, plan_svg(g, mp));
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(count(svg, "<title>"), int(mp.buffers.size()));
  EXPECT_NE(svg.find("<title>conv.params: 32 B at "), std::string::npos) << svg;
  EXPECT_EQ(count(svg, "rotate(-60)"), 3);  // one node label per step
}

TEST(MemoryPlan, InplaceAddWritesOverTheDyingInput) {
  const Graph g = small_graph();
  MemoryPlan mp;
  std::string err;
  PlanOptions opt;
  opt.inplace_eltwise = true;
  ASSERT_TRUE(plan_memory(g, opt, &mp, &err)) << err;
  // relu cannot: its input c lives on into add. add overwrites r (input 0), which dies.
  EXPECT_EQ(mp.inplace, (std::vector<int>{-1, -1, 0}));
  EXPECT_EQ(mp.tensor_buffer[3], mp.tensor_buffer[2]);
  const Buffer& b = mp.buffers[mp.tensor_buffer[3]];
  EXPECT_EQ(b.name, "r+s");
  EXPECT_EQ(b.first, 1);
  EXPECT_EQ(b.last, 2);
  EXPECT_EQ(mp.buffers.size(), 4u);
  EXPECT_EQ(mp.plan.lower_bound, 96);  // step 0: in, c and the weights
}

// Random graphs (convs, ReLUs, adds with bypasses), every planner and pass combination:
// the plan is valid, each node's weights are live at its step, its inputs and output are
// live at its step and never overlap in L2 except an in-place output over its input.
TEST(MemoryPlanProperty, RandomGraphs) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 60; ++trial) {
    Graph g;
    g.name = "random";
    g.input.tensor = "t0";
    const Shape sh{1 + int(rng() % 8), 1 + int(rng() % 16), 1 + int(rng() % 16)};
    g.tensors.push_back({"t0", sh, 8, {}});
    const int n = 1 + int(rng() % 12);
    for (int i = 0; i < n; ++i) {
      Node nd;
      nd.name = "n" + std::to_string(i);
      nd.output = "t" + std::to_string(i + 1);
      const int kind = int(rng() % 3);
      auto pick = [&] { return "t" + std::to_string(i - int(rng() % std::min(i + 1, 4))); };
      if (kind == 0 || i == 0) {
        nd.inputs = {pick()};
        nd.ops = {op(OpKind::kSetBias), op(OpKind::kConv)};
        nd.weights = Param{int64_t(1 + rng() % 3000), 12, {}};
        nd.bias = Param{sh.c, 11, {}};
      } else if (kind == 1) {
        nd.inputs = {pick()};
        nd.ops = {op(OpKind::kRelu)};
      } else {
        nd.inputs = {pick(), pick()};
        nd.ops = {op(OpKind::kAdd)};
      }
      g.tensors.push_back({nd.output, sh, 11, {}});
      g.nodes.push_back(nd);
    }
    g.outputs = {g.tensors.back().name};
    for (const testing::PlanVariant& variant : testing::plan_variants(true)) {
      const PlanOptions& opt = variant.opt;
      MemoryPlan mp;
      std::string err;
      SCOPED_TRACE(variant.label + " trial " + std::to_string(trial));
      ASSERT_TRUE(plan_memory(g, opt, &mp, &err)) << err;
      ASSERT_TRUE(verify_plan(mp.buffers, mp.plan, &err)) << err;
      const std::vector<int> step = step_of_node(mp);
      std::vector<int> seen(g.nodes.size(), 0);
      for (int v : mp.order) ++seen[v];
      EXPECT_EQ(seen, std::vector<int>(g.nodes.size(), 1));
      for (size_t i = 0; i < g.nodes.size(); ++i) {
        const Node& nd = g.nodes[i];
        const int s = step[i];
        auto live = [&](int b) { return mp.buffers[b].first <= s && s <= mp.buffers[b].last; };
        const int ob = mp.tensor_buffer[g.tensor(nd.output) - g.tensors.data()];
        EXPECT_TRUE(live(ob));
        if (mp.weight_buffer[i] >= 0) {
          EXPECT_TRUE(live(mp.weight_buffer[i]));
          EXPECT_LE(mp.buffers[mp.weight_buffer[i]].first + 1, s + 1);
        }
        for (size_t k = 0; k < nd.inputs.size(); ++k) {
          const int ib = mp.tensor_buffer[g.tensor(nd.inputs[k]) - g.tensors.data()];
          EXPECT_TRUE(live(ib));
          // Producers run before consumers.
          const int p = g.producer(nd.inputs[k]);
          if (p >= 0) {
            EXPECT_LT(step[p], s);
          }
          if (ib == ob) {
            EXPECT_TRUE(opt.inplace_eltwise);
            continue;
          }
          const Placement& pi = mp.plan.place[ib];
          const Placement& po = mp.plan.place[ob];
          EXPECT_TRUE(pi.offset + mp.buffers[ib].size <= po.offset ||
                      po.offset + mp.buffers[ob].size <= pi.offset);
        }
      }
    }
  }
}

// ---- DroNet -------------------------------------------------------------------------

constexpr int64_t kPaper370KB = 370 * 1024;  // the paper's two-stack figure, 378,880 B

MemoryPlan dronet_plan(const std::string& planner, bool reorder = false, int64_t chunk = 0,
                       bool prefetch = false) {
  MemoryPlan mp;
  std::string err;
  PlanOptions opt;
  opt.planner = planner;
  opt.reorder = reorder;
  opt.weight_chunk_bytes = chunk;
  opt.prefetch_weights = prefetch;
  EXPECT_TRUE(plan_memory(testing::dronet_graph(), opt, &mp, &err)) << err;
  EXPECT_TRUE(verify_plan(mp.buffers, mp.plan, &err)) << planner << ": " << err;
  return mp;
}

TEST(MemoryPlanDronet, Buffers) {
  const MemoryPlan mp = dronet_plan("two-stack");
  EXPECT_EQ(mp.buffers.size(), 31u);  // input, 18 outputs, 12 weight buffers
  int64_t weights = 0;
  for (const Buffer& b : mp.buffers)
    if (b.kind == BufferKind::kWeights) weights += b.size;
  EXPECT_EQ(weights, 640464);  // 320,226 parameters, each layer's weights and bias aligned
  EXPECT_EQ(mp.l3_input_offset, 640464);
  EXPECT_EQ(mp.l3_size, 640464 + 80000);
  // conv1's output feeds the shortcut conv4: alive over steps 0..4.
  EXPECT_EQ(mp.buffers[mp.tensor_buffer[1]].first, 0);
  EXPECT_EQ(mp.buffers[mp.tensor_buffer[1]].last, 4);
}

TEST(MemoryPlanDronet, TwoStackWithinThePapers370KB) {
  const MemoryPlan mp = dronet_plan("two-stack");
  RecordProperty("two_stack_peak", std::to_string(mp.plan.peak));
  EXPECT_LE(mp.plan.peak, kPaper370KB);
  EXPECT_EQ(mp.plan.peak, 378496);  // = the live lower bound: conv2's step
  EXPECT_EQ(mp.plan.lower_bound, 378496);
  EXPECT_EQ(mp.plan.stack_peak[0] + mp.plan.stack_peak[1], mp.plan.peak);
  EXPECT_TRUE(mp.plan.optimal);
}

TEST(MemoryPlanDronet, OneStackAndOffset) {
  const MemoryPlan one = dronet_plan("one-stack");
  const MemoryPlan off = dronet_plan("offset");
  RecordProperty("one_stack_peak", std::to_string(one.plan.peak));
  RecordProperty("offset_peak", std::to_string(off.plan.peak));
  EXPECT_GT(one.plan.peak, 512 * 1024);  // a single stack does not fit L2 (paper: 665 KB)
  EXPECT_EQ(off.plan.peak, off.plan.lower_bound);
  EXPECT_EQ(off.plan.peak, 378496);
}

TEST(MemoryPlanDronet, ReorderRunsTheShortcutFirst) {
  const Graph g = testing::dronet_graph();
  std::vector<int> order;
  std::string err;
  ASSERT_TRUE(choose_order(g, 8, &order, &err)) << err;
  // conv4 right after conv1; and conv10 before conv9, so add2's output dies before conv9's
  // 295 KB of weights arrive (each suffix of the order has its least peak).
  EXPECT_EQ(order,
            (std::vector<int>{0, 4, 1, 2, 3, 5, 6, 7, 8, 9, 10, 11, 12, 14, 13, 15, 16, 17}));
  std::vector<int> identity(18);
  for (int i = 0; i < 18; ++i) identity[i] = i;
  EXPECT_EQ(order_live_peak(g, identity, 8), 378496);
  EXPECT_EQ(order_live_peak(g, order, 8), 360000);
  const MemoryPlan off = dronet_plan("offset", true);
  EXPECT_EQ(off.order, order);
  EXPECT_EQ(off.plan.peak, 360000);
  // The two stacks do better in the graph order; plan_memory keeps it and says so.
  const MemoryPlan two = dronet_plan("two-stack", true);
  EXPECT_EQ(two.order, identity);
  EXPECT_NE(two.plan.note.find("graph order kept"), std::string::npos) << two.plan.note;
  const Graph r = reorder_graph(g, order);
  EXPECT_EQ(r.nodes[1].name, "conv4");
  EXPECT_EQ(r.tensors[2].name, "conv4_out");
  std::vector<int> conv9_first = order;
  std::swap(conv9_first[13], conv9_first[14]);
  EXPECT_EQ(order_live_peak(g, conv9_first, 8), 360000);
}

TEST(MemoryPlanDronet, ChunkedWeights) {
  const MemoryPlan mp = dronet_plan("two-stack", false, 65536);
  const WeightStream& ws = mp.stream[13];  // conv9: 294,912 B of weights
  EXPECT_EQ(ws.chunks, 5);
  EXPECT_EQ(ws.out_channels_per_chunk, 28);
  EXPECT_EQ(ws.chunk_bytes, 28 * 2304);
  EXPECT_EQ(mp.buffers[mp.weight_buffer[13]].size, 2 * 64512 + 256);
  EXPECT_EQ(mp.bias_offset_in_buffer[13], 2 * 64512);
  EXPECT_NE(ws.reason.find("5 chunks of 28 output channels"), std::string::npos) << ws.reason;
  EXPECT_EQ(mp.stream[0].chunks, 1);   // conv1's 1,600 B stay one buffer
  EXPECT_EQ(mp.stream[16].chunks, 1);  // dense1: one output
}

// DroNet with every pass fits a 256 KB L2 budget, weight buffers included; the plan's peak
// is pinned so that a regression in any pass shows.
TEST(MemoryPlanDronet, AllPassesWithin256KB) {
  for (const std::string planner : {"offset", "two-stack"}) {
    MemoryPlan mp;
    std::string err;
    PlanOptions opt;
    opt.planner = planner;
    opt.reorder = opt.inplace_eltwise = opt.prefetch_weights = true;
    opt.weight_chunk_bytes = 65536;
    opt.l2_capacity = 256 * 1024;
    ASSERT_TRUE(plan_memory(testing::dronet_graph(), opt, &mp, &err)) << err;
    EXPECT_TRUE(verify_plan(mp.buffers, mp.plan, &err)) << err;
    EXPECT_EQ(mp.plan.peak, 258496) << planner;
    EXPECT_EQ(mp.inplace[1], 0);   // relu1 over conv1's output (conv4 ran first)
    EXPECT_EQ(mp.inplace[5], 0);   // add1 over conv3's output
    EXPECT_EQ(mp.inplace[15], 0);  // add3 over conv9's output
    EXPECT_TRUE(mp.stream[13].prefetched);
  }
}

TEST(MemoryPlanDronet, PrefetchNeverRaisesThePeak) {
  const MemoryPlan base = dronet_plan("offset");
  const MemoryPlan pf = dronet_plan("offset", false, 0, true);
  EXPECT_EQ(pf.plan.peak, base.plan.peak);
  int prefetched = 0;
  for (size_t i = 0; i < pf.stream.size(); ++i) {
    if (pf.weight_buffer[i] < 0) continue;
    EXPECT_FALSE(pf.stream[i].reason.empty()) << i;
    if (pf.stream[i].prefetched) {
      ++prefetched;
      const Buffer& w = pf.buffers[pf.weight_buffer[i]];
      EXPECT_EQ(w.first + 1, w.last);
    }
  }
  EXPECT_GT(prefetched, 0);
  EXPECT_NE(pf.stream[0].reason.find("first step"), std::string::npos);
}

}  // namespace
}  // namespace at::mem
