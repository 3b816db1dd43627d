// Concat by placement in the memory plan (ops/placement.h, memory_plan.h): placed inputs are
// views into the concat's one buffer, every other input keeps its own buffer and is copied;
// with every planner and pass, tensors live at the same step never share bytes unless one
// is a slice of the other or a node writes over its input in place.
#include <gtest/gtest.h>

#include <random>

#include "memory/memory_plan.h"
#include "plan_variants.h"

namespace at::mem {
namespace {

Op op(OpKind k) {
  Op o;
  o.kind = k;
  return o;
}

Node conv(const std::string& name, const std::string& in, const std::string& out) {
  Node n;
  n.name = name;
  n.inputs = {in};
  n.output = out;
  n.ops = {op(OpKind::kConv)};
  n.weights = Param{36, 12, {}};
  return n;
}

Node node(const std::string& name, OpKind k, std::vector<std::string> ins, const std::string& out) {
  Node n;
  n.name = name;
  n.inputs = std::move(ins);
  n.output = out;
  n.ops = {op(k)};
  return n;
}

int ti(const Graph& g, const std::string& name) {
  return int(g.tensor(name) - g.tensors.data());
}

// in 4x4x4 -> a (2 channels), b (3 channels) -> cat = concat(a, b) -> y.
Graph branches() {
  Graph g;
  g.name = "branches";
  g.input.tensor = "in";
  g.tensors = {{"in", {4, 4, 4}, 8, {}},
               {"a", {2, 4, 4}, 8, {}},
               {"b", {3, 4, 4}, 8, {}},
               {"cat", {5, 4, 4}, 8, {}},
               {"y", {1, 4, 4}, 8, {}}};
  g.nodes = {conv("ca", "in", "a"), conv("cb", "in", "b"),
             node("cat", OpKind::kConcat, {"a", "b"}, "cat"), conv("cy", "cat", "y")};
  g.outputs = {"y"};
  return g;
}

TEST(ConcatPlacement, PlaceableConcatHoldsNoCopy) {
  const Graph g = branches();
  for (const std::string& planner : planner_names()) {
    SCOPED_TRACE(planner);
    PlanOptions opt;
    opt.planner = planner;
    MemoryPlan mp;
    std::string err;
    ASSERT_TRUE(plan_memory(g, opt, &mp, &err)) << err;
    ASSERT_TRUE(verify_plan(mp.buffers, mp.plan, &err)) << err;
    // One buffer holds a, b and cat: the inputs are its slices, nothing else is allocated.
    const int cb = mp.tensor_buffer[size_t(ti(g, "cat"))];
    EXPECT_EQ(mp.tensor_buffer[size_t(ti(g, "a"))], cb);
    EXPECT_EQ(mp.tensor_buffer[size_t(ti(g, "b"))], cb);
    EXPECT_EQ(mp.tensor_offset[size_t(ti(g, "a"))], 0);
    EXPECT_EQ(mp.tensor_offset[size_t(ti(g, "b"))], 64);  // 2 x 4 x 4 int16
    EXPECT_EQ(mp.slice_of[size_t(ti(g, "a"))], ti(g, "cat"));
    EXPECT_EQ(mp.slice_of[size_t(ti(g, "cat"))], -1);
    for (const Buffer& b : mp.buffers) EXPECT_TRUE(b.name != "a" && b.name != "b") << b.name;
    EXPECT_EQ(mp.buffers[size_t(cb)].size, 160);
    EXPECT_EQ(mp.buffers[size_t(cb)].first, 0);  // a's producer
    EXPECT_EQ(mp.buffers[size_t(cb)].last, 3);   // cat's reader
    EXPECT_TRUE(placed_entirely(mp, 2));
    ASSERT_EQ(mp.placement[2].size(), 2u);
    EXPECT_TRUE(mp.placement[2][0].placed && mp.placement[2][1].placed);
    EXPECT_TRUE(mp.placement[0].empty());
    // At the concat's step only its one buffer is live: the L2 peak is not above the inputs'
    // and the output's bytes together, as a copy would need them at that step.
    int64_t live = 0;
    for (const Buffer& b : mp.buffers)
      if (b.first <= 2 && 2 <= b.last) live += b.size;
    EXPECT_EQ(live, 160);
    EXPECT_LE(mp.plan.peak, 128 + 64 + 96 + 160);
    EXPECT_EQ(tensor_address(mp, ti(g, "b")), mp.plan.place[size_t(cb)].offset + 64);
  }
}

TEST(ConcatPlacement, FallbackCopiesWhatCannotBePlaced) {
  Graph g;
  g.name = "fallback";
  g.input.tensor = "in";
  g.tensors = {{"in", {2, 4, 4}, 8, {}}, {"a", {2, 4, 4}, 8, {}}, {"cat", {6, 4, 4}, 8, {}}};
  g.nodes = {node("r", OpKind::kRelu, {"in"}, "a"),
             node("cat", OpKind::kConcat, {"in", "a", "a"}, "cat")};
  g.outputs = {"cat"};
  MemoryPlan mp;
  std::string err;
  ASSERT_TRUE(plan_memory(g, PlanOptions{}, &mp, &err)) << err;
  ASSERT_TRUE(verify_plan(mp.buffers, mp.plan, &err)) << err;
  const std::vector<InputPlacement>& p = mp.placement[1];
  ASSERT_EQ(p.size(), 3u);
  EXPECT_FALSE(p[0].placed);
  EXPECT_EQ(p[0].why, "the network input");
  EXPECT_TRUE(p[1].placed);
  EXPECT_EQ(p[1].offset, 64);
  EXPECT_FALSE(p[2].placed);
  EXPECT_EQ(p[2].why, "the same tensor as input 1");
  EXPECT_EQ(p[2].offset, 128);
  EXPECT_FALSE(placed_entirely(mp, 1));
  // The input keeps a buffer of its own; a is a slice of cat's.
  EXPECT_NE(mp.tensor_buffer[size_t(ti(g, "in"))], mp.tensor_buffer[size_t(ti(g, "cat"))]);
  EXPECT_EQ(mp.tensor_buffer[size_t(ti(g, "a"))], mp.tensor_buffer[size_t(ti(g, "cat"))]);
  EXPECT_EQ(mp.tensor_offset[size_t(ti(g, "a"))], 64);
  const std::string d = describe(g, mp);
  EXPECT_NE(d.find("concat by placement"), std::string::npos) << d;
  EXPECT_NE(d.find("copied (the network input)"), std::string::npos) << d;
  EXPECT_NE(d.find("copied (the same tensor as input 1)"), std::string::npos) << d;
  EXPECT_NE(describe_json(g, mp).find("\"placement\""), std::string::npos);
}

TEST(ConcatPlacement, NestedConcatsShareTheOuterBuffer) {
  Graph g;
  g.name = "nested";
  g.input.tensor = "in";
  g.tensors = {{"in", {1, 2, 2}, 8, {}}, {"a", {1, 2, 2}, 8, {}}, {"b", {2, 2, 2}, 8, {}},
               {"c1", {3, 2, 2}, 8, {}}, {"d", {1, 2, 2}, 8, {}}, {"c2", {4, 2, 2}, 8, {}},
               {"c3", {2, 2, 2}, 8, {}}};
  g.nodes = {conv("na", "in", "a"),
             conv("nb", "in", "b"),
             node("c1", OpKind::kConcat, {"a", "b"}, "c1"),
             conv("nd", "in", "d"),
             node("c2", OpKind::kConcat, {"c1", "d"}, "c2"),
             node("c3", OpKind::kConcat, {"a", "d"}, "c3")};
  g.outputs = {"c2", "c3"};
  MemoryPlan mp;
  std::string err;
  ASSERT_TRUE(plan_memory(g, PlanOptions{}, &mp, &err)) << err;
  ASSERT_TRUE(verify_plan(mp.buffers, mp.plan, &err)) << err;
  const int root = mp.tensor_buffer[size_t(ti(g, "c2"))];
  for (const char* t : {"a", "b", "c1", "d"}) {
    EXPECT_EQ(mp.tensor_buffer[size_t(ti(g, t))], root) << t;
    EXPECT_EQ(mp.slice_of[size_t(ti(g, t))], ti(g, "c2")) << t;
  }
  EXPECT_EQ(mp.tensor_offset[size_t(ti(g, "a"))], 0);
  EXPECT_EQ(mp.tensor_offset[size_t(ti(g, "b"))], 8);
  EXPECT_EQ(mp.tensor_offset[size_t(ti(g, "d"))], 24);
  // a and d are slices of c2 already: c3 copies both.
  ASSERT_EQ(mp.placement[5].size(), 2u);
  EXPECT_EQ(mp.placement[5][0].why, "already a slice of 'c1'");
  EXPECT_EQ(mp.placement[5][1].why, "already a slice of 'c2'");
  EXPECT_NE(mp.tensor_buffer[size_t(ti(g, "c3"))], root);
  // The outer buffer lives from a's producer to the end (c2 is an output).
  EXPECT_EQ(mp.buffers[size_t(root)].first, 0);
  EXPECT_EQ(mp.buffers[size_t(root)].last, 5);
}

TEST(ConcatPlacement, Int8InputsOfAnotherTypeOrScaleAreCopied) {
  Graph g;
  g.name = "int8";
  g.input.tensor = "in";
  auto t8 = [](const char* name, int c, DType d, float scale) {
    Tensor t(name, {c, 2, 2}, 0);
    t.dtype = d;
    t.scale = scale;
    return t;
  };
  g.tensors = {t8("in", 1, DType::kUint8, 0.5f), t8("a", 1, DType::kUint8, 0.25f),
               t8("b", 1, DType::kInt8, 0.25f), t8("c", 1, DType::kInt8, 0.125f),
               t8("cat", 3, DType::kInt8, 0.25f)};
  g.nodes = {node("na", OpKind::kRelu, {"in"}, "a"), node("nb", OpKind::kRelu, {"in"}, "b"),
             node("nc", OpKind::kRelu, {"in"}, "c"),
             node("cat", OpKind::kConcat, {"a", "b", "c"}, "cat")};
  g.outputs = {"cat"};
  MemoryPlan mp;
  std::string err;
  ASSERT_TRUE(plan_memory(g, PlanOptions{}, &mp, &err)) << err;
  const std::vector<InputPlacement>& p = mp.placement[3];
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].why, "uint8 scale 0.25, the output int8 scale 0.25");
  EXPECT_TRUE(p[1].placed);
  EXPECT_EQ(p[1].offset, 4);  // one byte a value
  EXPECT_EQ(p[2].why, "int8 scale 0.125, the output int8 scale 0.25");
}

TEST(ConcatPlacement, InPlaceNeverWritesOverASlice) {
  Graph g;
  g.name = "inplace";
  g.input.tensor = "in";
  g.tensors = {{"in", {2, 4, 4}, 8, {}},
               {"a", {2, 4, 4}, 8, {}},
               {"r", {2, 4, 4}, 8, {}},
               {"cat", {4, 4, 4}, 8, {}},
               {"y", {4, 4, 4}, 8, {}}};
  g.nodes = {conv("na", "in", "a"), node("nr", OpKind::kRelu, {"a"}, "r"),
             node("cat", OpKind::kConcat, {"a", "r"}, "cat"),
             node("ny", OpKind::kRelu, {"cat"}, "y")};
  g.outputs = {"y"};
  PlanOptions opt;
  opt.inplace_eltwise = true;
  MemoryPlan mp;
  std::string err;
  ASSERT_TRUE(plan_memory(g, opt, &mp, &err)) << err;
  // r is a slice next to a, not a copy over it; y may take the whole concat's buffer.
  EXPECT_EQ(mp.inplace[1], -1);
  EXPECT_EQ(mp.tensor_offset[size_t(ti(g, "r"))], 64);
  EXPECT_EQ(mp.inplace[3], 0);
  EXPECT_EQ(mp.tensor_buffer[size_t(ti(g, "y"))], mp.tensor_buffer[size_t(ti(g, "cat"))]);
}

// Random graphs of conv, relu, add and concat, every planner and pass: at every step, two
// live tensors share no byte unless one is a slice of the other, or an in-place pair.
TEST(ConcatPlacementProperty, LiveTensorsNeverOverlap) {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 60; ++trial) {
    Graph g;
    g.name = "random";
    g.input.tensor = "t0";
    const int h = 1 + int(rng() % 6), w = 1 + int(rng() % 6);
    g.tensors.push_back({"t0", {1 + int(rng() % 4), h, w}, 8, {}});
    const int n = 2 + int(rng() % 10);
    for (int i = 0; i < n; ++i) {
      const std::string out = "t" + std::to_string(i + 1);
      auto pick = [&] { return g.tensors[rng() % g.tensors.size()]; };
      const int kind = int(rng() % 4);
      Node nd;
      Shape s = pick().shape;
      if (kind == 0) {
        nd = conv("n" + std::to_string(i), pick().name, out);
        s.c = 1 + int(rng() % 4);
      } else if (kind == 1) {
        const Tensor a = pick();
        nd = node("n" + std::to_string(i), OpKind::kRelu, {a.name}, out);
        s = a.shape;
      } else if (kind == 2) {
        const Tensor a = pick();
        std::vector<std::string> same;
        for (const Tensor& t : g.tensors)
          if (t.shape == a.shape) same.push_back(t.name);
        nd = node("n" + std::to_string(i), OpKind::kAdd, {a.name, same[rng() % same.size()]}, out);
        s = a.shape;
      } else {
        std::vector<std::string> ins;
        s.c = 0;
        const int k = 2 + int(rng() % 3);
        for (int j = 0; j < k; ++j) {
          const Tensor t = pick();
          ins.push_back(t.name);
          s.c += t.shape.c;
        }
        nd = node("n" + std::to_string(i), OpKind::kConcat, ins, out);
      }
      g.tensors.push_back({out, s, 8, {}});
      g.nodes.push_back(nd);
    }
    g.outputs = {g.tensors.back().name};
    for (const testing::PlanVariant& variant : testing::plan_variants(false)) {
      const PlanOptions& opt = variant.opt;
      MemoryPlan mp;
      std::string err;
      SCOPED_TRACE(variant.label + " trial " + std::to_string(trial));
      ASSERT_TRUE(plan_memory(g, opt, &mp, &err)) << err;
      ASSERT_TRUE(verify_plan(mp.buffers, mp.plan, &err)) << err;
      const std::vector<int> step = step_of_node(mp);
      const int nt = int(g.tensors.size());
      // Tensor lifetimes, the parent of each slice, the in-place pairs.
      std::vector<int> first(size_t(nt), 0), last(size_t(nt), 0), parent(size_t(nt), -1);
      std::vector<std::pair<int, int>> inplace;
      for (size_t i = 0; i < g.nodes.size(); ++i) {
        const Node& nd = g.nodes[i];
        const int o = ti(g, nd.output);
        first[size_t(o)] = last[size_t(o)] = step[i];
        if (mp.inplace[i] >= 0) inplace.push_back({o, ti(g, nd.inputs[size_t(mp.inplace[i])])});
        for (size_t k = 0; k < mp.placement[i].size(); ++k)
          if (mp.placement[i][k].placed) {
            const int t = ti(g, nd.inputs[k]);
            parent[size_t(t)] = o;
            EXPECT_EQ(tensor_address(mp, t), tensor_address(mp, o) + mp.placement[i][k].offset);
          }
      }
      for (size_t i = 0; i < g.nodes.size(); ++i)
        for (const std::string& in : g.nodes[i].inputs)
          last[size_t(ti(g, in))] = std::max(last[size_t(ti(g, in))], step[i]);
      for (const std::string& o : g.outputs) last[size_t(ti(g, o))] = int(g.nodes.size()) - 1;
      auto inside = [&](int t, int u) {  // t a slice of u, at any depth
        for (int p = parent[size_t(t)]; p >= 0; p = parent[size_t(p)])
          if (p == u) return true;
        return false;
      };
      for (int t = 0; t < nt; ++t)
        for (int u = t + 1; u < nt; ++u) {
          if (last[size_t(t)] < first[size_t(u)] || last[size_t(u)] < first[size_t(t)]) continue;
          if (inside(t, u) || inside(u, t)) continue;
          bool pair = false;
          for (const auto& p : inplace)
            pair = pair || (p.first == t && p.second == u) || (p.first == u && p.second == t);
          if (pair) continue;
          const int64_t t0 = tensor_address(mp, t), u0 = tensor_address(mp, u);
          EXPECT_TRUE(t0 + g.tensors[size_t(t)].bytes() <= u0 ||
                      u0 + g.tensors[size_t(u)].bytes() <= t0)
              << g.tensors[size_t(t)].name << " and " << g.tensors[size_t(u)].name;
        }
    }
  }
}

}  // namespace
}  // namespace at::mem
