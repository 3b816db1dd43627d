// Memory plans through the whole flow: DroNet with every planner and with weight streaming
// (prefetch of the next layer's weights, chunks in step with the output-channel tiles) stays
// bit-exact against the reference executor, on the host (fast) and on gap8-emu (slow label);
// random graphs with tiny weight chunks on the host. Plus the generated text itself.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <random>

#include "../autotiler/random_graph.h"
#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"

namespace at {
namespace {

const uint32_t kReleaseChecksums[18] = {3583346007u, 33640519u, 3054757u, 969723858u, 733574305u,
                                        961234035u,  5702624u,  800684u,  568751660u, 536587146u,
                                        562176438u,  2426322u,  310799u,  400248723u, 382744684u,
                                        34510u,      193u,      59518u};

bool have_data() {
  struct stat sb;
  return stat(AT_SHARED_DIR "/pulp-dronet-v1/weights", &sb) == 0 &&
         stat(AT_SHARED_DIR "/pulp-dronet-v1/frame_22.pgm", &sb) == 0;
}

// One memory configuration, as the CLI flags would set it.
struct Variant {
  const char* name;
  const char* planner;
  bool reorder, inplace, prefetch;
  int64_t chunk_bytes, capacity;  // capacity 0: the flow's default
  bool host_only = false;         // needs more L2 than the emulated program can allocate
};

const Variant kVariants[] = {
    {"two_stack", "two-stack", false, false, false, 0, 0},
    // The paper's single stack needs more than L2 for DroNet (948,416 B); with the passes
    // and streaming about 460 KB (depending on the tiling's K_out tiles), more than the GAP8
    // program's L2 heap; the host's L2 arena is the whole 512 KB. The emulator runs one-stack
    // plans of random graphs instead (StreamingRandom).
    {"one_stack_stream", "one-stack", true, true, true, 16384, RT_L2_SIZE, true},
    {"offset", "offset", false, false, false, 0, 0},
    {"two_stack_stream", "two-stack", false, false, true, 16384, 0},
    {"offset_stream_256k", "offset", true, true, true, 16384, 262144},
};

mem::PlanOptions plan_options(const Variant& v) {
  mem::PlanOptions po;
  po.planner = v.planner;
  po.l2_capacity = v.capacity > 0 ? v.capacity : kDefaultL2Capacity;
  po.reorder = v.reorder;
  po.inplace_eltwise = v.inplace;
  po.prefetch_weights = v.prefetch;
  po.weight_chunk_bytes = v.chunk_bytes;
  return po;
}

Graph dronet() {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(AT_SOURCE_DIR "/graphs/dronet.yaml", &g, &err)) << err;
  return g;
}

const std::string& source_of(const Compiled& c) {
  for (const GeneratedFile& f : c.files)
    if (f.name == "dronet.c") return f.text;
  static const std::string none;
  return none;
}

// The generated network function follows the streaming plan; output is deterministic.
TEST(StreamingCodegen, DroNetText) {
  const Graph g = dronet();
  CompileOptions o;
  o.memory = plan_options(kVariants[4]);
  Compiled a, b;
  std::string err;
  ASSERT_TRUE(compile_graph(g, o, &a, &err)) << err;
  ASSERT_TRUE(compile_graph(g, o, &b, &err)) << err;
  const std::string& src = source_of(a);
  EXPECT_EQ(src, source_of(b));
  EXPECT_NE(src.find("rt_l3_read_async"), std::string::npos);
  EXPECT_NE(src.find("pre[0] = rt_l3_read_async"), std::string::npos) << "no prefetch emitted";
  EXPECT_NE(src.find("net_chunk("), std::string::npos) << "no chunked weight fetch";
  EXPECT_NE(src.find("rt_cluster_call_async"), std::string::npos);
  EXPECT_LE(a.memory.plan.peak, 262144);
  int chunked = 0, prefetched = 0;
  for (const mem::WeightStream& ws : a.memory.stream) {
    chunked += ws.chunks > 1;
    prefetched += ws.prefetched;
  }
  EXPECT_GT(chunked, 0);
  EXPECT_GT(prefetched, 0);
  // Without streaming options the paper's blocking sequence is emitted.
  Compiled plain;
  ASSERT_TRUE(compile_graph(g, CompileOptions{}, &plain, &err)) << err;
  EXPECT_EQ(source_of(plain).find("rt_l3_read_async"), std::string::npos);
  EXPECT_EQ(source_of(plain).find("net_chunk"), std::string::npos);
}

// Chunks must follow K_out tiles of a tiling that fetches weights per tile: a node whose
// tiling keeps its weights resident in L1 is never chunked, and the emitter refuses a plan
// that does so anyway.
TEST(StreamingCodegen, ResidentWeightsAreNotChunked) {
  const Graph g = dronet();
  CompileOptions o;
  o.memory = plan_options(kVariants[4]);
  o.memory.weight_chunk_bytes = 256;  // every conv over it (chunked unless two slots hold all)
  Compiled c;
  std::string err;
  ASSERT_TRUE(compile_graph(g, o, &c, &err)) << err;
  int resident = -1;
  for (size_t n = 0; n < c.tiling.nodes.size(); ++n) {
    if (c.tiling.nodes[n].nk.kind != OpKind::kConv) continue;
    if (c.tiling.nodes[n].best.wmode == WeightsMode::kResident) {
      EXPECT_EQ(c.memory.stream[n].chunks, 1) << g.nodes[n].name;
      resident = int(n);
    } else if (c.memory.stream[n].chunks > 1) {
      EXPECT_EQ(c.memory.stream[n].out_channels_per_chunk % c.tiling.nodes[n].best.kout_tile, 0);
    }
  }
  // The emitter refuses chunks where the tile loops cannot follow them: a resident conv
  // (if the tiling has one) and DroNet's two linear nodes (one output each, so no three
  // chunks of whole output tiles).
  for (size_t n = 0; n < c.tiling.nodes.size(); ++n) {
    const OpKind k = c.tiling.nodes[n].nk.kind;
    if (int(n) != resident && k != OpKind::kLinear) continue;
    mem::MemoryPlan bad = c.memory;
    bad.stream[n].chunks = 3;
    bad.stream[n].out_channels_per_chunk = 1;
    std::vector<GeneratedFile> files;
    EXPECT_FALSE(emit_network(g, c.tiling, bad, EmitOptions{}, &files, &err)) << g.nodes[n].name;
    const bool res = c.tiling.nodes[n].best.wmode == WeightsMode::kResident;
    EXPECT_NE(err.find(res ? "resident" : "do not hold whole K_out tiles"), std::string::npos)
        << err;
  }
}

void run_dronet(Target target, const Variant& v) {
  if (!have_data()) GTEST_SKIP() << "../shared/pulp-dronet-v1 not found: DroNet data test skipped";
  std::string why;
  if (!target_available(target, &why)) GTEST_SKIP() << why;
  if (target == Target::kEmu && v.host_only)
    GTEST_SKIP() << v.name << " needs more L2 than the GAP8 program's heap";
  const Graph g = dronet();
  RunOptions o;
  o.target = target;
  o.weights_dir = AT_SHARED_DIR "/pulp-dronet-v1/weights";
  o.input_path = AT_SHARED_DIR "/pulp-dronet-v1/frame_22.pgm";
  o.compile.source_name = "graphs/dronet.yaml";
  o.compile.memory = plan_options(v);
  RunResult r;
  std::string err;
  const bool ok = run_graph(g, o, &r, &err);
  // A single stack's leaks follow the tiling's K_out tiles (chunk sizes); when the plan
  // exceeds even the host's whole L2 there is nothing to run.
  if (!ok && v.host_only && err.find("more than the capacity") != std::string::npos)
    GTEST_SKIP() << v.name << ": " << err;
  ASSERT_TRUE(ok) << v.name << ": " << err;
  ASSERT_EQ(r.layers.size(), 18u);
  for (size_t i = 0; i < 18; ++i) {
    EXPECT_EQ(r.layers[i].checksum, kReleaseChecksums[i]) << v.name << " layer " << i;
    EXPECT_TRUE(r.layers[i].match) << v.name << " layer " << i;
  }
  EXPECT_TRUE(r.bit_exact) << v.name;
  std::cout << v.name << " (" << to_string(target) << "): L2 " << r.compiled.memory.plan.peak
            << " B, frame " << r.total_cycles << " cycles, L3 not hidden " << r.l3_cycles
            << " cycles\n";
}

class DroNetPlans : public ::testing::TestWithParam<Variant> {};

TEST_P(DroNetPlans, Host) {
  run_dronet(Target::kHost, GetParam());
}
TEST_P(DroNetPlans, Emu) {
  run_dronet(Target::kEmu, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Memory, DroNetPlans, ::testing::ValuesIn(kVariants),
                         [](const ::testing::TestParamInfo<Variant>& i) {
                           return std::string(i.param.name);
                         });

// A chain of 2 to 4 convs (3x3 or 1x1, optional ReLU) with 8 to 40 channels on a small map.
std::string conv_chain(uint32_t seed) {
  std::mt19937 rng(seed);
  auto pick = [&](int lo, int hi) { return lo + int(rng() % uint32_t(hi - lo + 1)); };
  int c = pick(4, 24);
  const int h = pick(6, 14), w = pick(6, 14);
  std::string y = "name: chain_" + std::to_string(seed) +
                  "\nmode: " + (rng() % 2 ? "int32" : "per_input_channel") +
                  "\ninput: {name: x, shape: [" + std::to_string(c) + ", " + std::to_string(h) +
                  ", " + std::to_string(w) + "], frac: 10}\nnodes:\n";
  std::string prev = "x";
  const int n = pick(2, 4);
  for (int i = 0; i < n; ++i) {
    const int out = pick(8, 40), k = rng() % 3 ? 3 : 1;
    const std::string t = "t" + std::to_string(i);
    y += "  - name: n" + std::to_string(i) + "\n    inputs: [" + prev +
         "]\n    output: {name: " + t +
         ", frac: 10}\n    prologue: [set_bias]\n    body: [conv: {k: " + std::to_string(k) +
         ", stride: 1, pad: " + std::to_string(k / 2) + ", out: " + std::to_string(out) + "}]\n";
    if (rng() % 2) y += "    epilogue: [relu]\n";
    y += "    weights: {synthetic: {seed: " + std::to_string(seed * 10 + 2 * i) +
         ", range: [-256, 255]}, frac: 14}\n    bias: {synthetic: {seed: " +
         std::to_string(seed * 10 + 2 * i + 1) + ", range: [-256, 255]}, frac: 10}\n";
    prev = t;
    c = out;
  }
  return y + "outputs: [" + prev + "]\n";
}

// Random graphs with every planner, prefetch and tiny weight chunks (so most convs stream),
// checked against the reference executor.
void run_random(Target target, int cases) {
  std::string why;
  if (!target_available(target, &why)) GTEST_SKIP() << why;
  const char* planners[] = {"two-stack", "one-stack", "offset"};
  int done = 0, chunked = 0;
  for (uint32_t seed = 500; done < cases && seed < 500 + 10 * uint32_t(cases); ++seed) {
    // Odd seeds: the flow's random graphs (small convs, weights resident in L1); even
    // seeds: conv chains wide enough that weights go to L1 per K_out tile or per step.
    const test::RandomCase rc =
        seed % 2 ? test::random_case(seed) : test::RandomCase{seed, conv_chain(seed), 8192, 8};
    Graph g;
    std::string err;
    ASSERT_TRUE(parse_graph_text(rc.yaml, "random.yaml", &g, &err)) << err << rc.yaml;
    RunOptions o;
    o.target = target;
    o.input_seed = seed;
    // A small L1 budget makes convs fetch weights per K_out tile or per step, which is
    // what chunks follow (resident weights are never chunked).
    o.compile.tiling.l1_budget = std::min<int64_t>(rc.l1_budget, 3072 + 1024 * (seed % 4));
    o.compile.tiling.cores = rc.cores;
    o.compile.source_name = "random.yaml";
    o.compile.memory.planner = planners[seed % 3];
    o.compile.memory.reorder = seed % 2 == 0;
    o.compile.memory.inplace_eltwise = seed % 4 < 2;
    o.compile.memory.prefetch_weights = true;
    o.compile.memory.weight_chunk_bytes = 8 << (seed % 3);  // random weights are small
    RunResult r;
    if (!run_graph(g, o, &r, &err)) {
      if (err.find("fits no tiling") != std::string::npos) continue;
      ADD_FAILURE() << "seed " << seed << ": " << err << "\n" << rc.yaml;
      continue;
    }
    for (const mem::WeightStream& ws : r.compiled.memory.stream) chunked += ws.chunks > 1;
    EXPECT_TRUE(r.bit_exact) << "seed " << seed << " (" << o.compile.memory.planner << ")\n"
                             << layer_table(r) << rc.yaml;
    ++done;
  }
  std::cout << to_string(target) << ": " << done << " graphs bit-exact, " << chunked
            << " nodes streamed in chunks\n";
  EXPECT_EQ(done, cases);
  EXPECT_GT(chunked, 0) << "no random graph streamed its weights in chunks";
}

// graphs/examples/big_linear.yaml: a 4096 x 128 linear layer, 1 MB of Fixed16 weights, more
// than L2. Without streaming the plan overflows L2 and names --stream; with --stream's
// options (prefetch, 16 KB chunks) the weights come from L3 in chunks of whole output tiles
// (the flow picks a tiling whose output tiles allow that), two slots in L2, and the program
// is bit-exact against the reference executor.
Graph big_linear() {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(AT_SOURCE_DIR "/graphs/examples/big_linear.yaml", &g, &err)) << err;
  return g;
}

CompileOptions stream_options() {
  CompileOptions o;
  o.source_name = "big_linear.yaml";
  o.memory.prefetch_weights = true;
  o.memory.weight_chunk_bytes = 16 * 1024;  // --stream
  return o;
}

TEST(StreamingLinear, WeightsLargerThanL2StreamInChunksOfOutputTiles) {
  const Graph g = big_linear();
  Compiled c;
  std::string err;
  EXPECT_FALSE(compile_graph(g, CompileOptions{}, &c, &err));
  EXPECT_NE(err.find("try --stream"), std::string::npos) << err;
  const CompileOptions o = stream_options();
  ASSERT_TRUE(compile_graph(g, o, &c, &err)) << err;
  const Tiling& t = c.tiling.nodes[0].best;
  const mem::WeightStream& ws = c.memory.stream[0];
  EXPECT_NE(t.wmode, WeightsMode::kResident);
  EXPECT_GE(ws.chunks, 3) << ws.reason;
  EXPECT_EQ(ws.out_channels_per_chunk % t.kout_tile, 0) << t.label();
  EXPECT_EQ(ws.chunk_bytes, int64_t(ws.out_channels_per_chunk) * 4096 * 2);
  EXPECT_LE(ws.chunk_bytes, o.memory.weight_chunk_bytes);
  EXPECT_LE(c.memory.plan.peak, o.memory.l2_capacity);
  const std::string& src = [&]() -> const std::string& {
    for (const GeneratedFile& f : c.files)
      if (f.name == "big_linear.c") return f.text;
    static const std::string none;
    return none;
  }();
  EXPECT_NE(src.find("net_chunk(o0 / "), std::string::npos) << "no chunked weight fetch";
  EXPECT_NE(src.find("rt_cluster_call_async"), std::string::npos);
  Compiled again;
  ASSERT_TRUE(compile_graph(g, o, &again, &err)) << err;
  ASSERT_EQ(again.files.size(), c.files.size());
  for (size_t i = 0; i < c.files.size(); ++i) EXPECT_EQ(again.files[i].text, c.files[i].text);
}

// l1_budget 12000: the best tiling has output tiles of 32 rows (two 256 KB chunk slots would
// not fit L2), so the flow takes output tiles of 2 and the inputs in several tiles.
void run_big_linear(Target target, int64_t l1_budget) {
  std::string why;
  if (!target_available(target, &why)) GTEST_SKIP() << why;
  const Graph g = big_linear();
  RunOptions o;
  o.target = target;
  o.input_seed = 11;
  o.compile = stream_options();
  o.compile.tiling.l1_budget = l1_budget;
  RunResult r;
  std::string err;
  ASSERT_TRUE(run_graph(g, o, &r, &err)) << err;
  EXPECT_GE(r.compiled.memory.stream[0].chunks, 3);
  EXPECT_LE(r.compiled.memory.stream[0].chunk_bytes, o.compile.memory.weight_chunk_bytes);
  if (l1_budget < kDefaultL1Budget) {
    EXPECT_GT(r.compiled.tiling.nodes[0].best.n_kin, 1);
  }
  ASSERT_EQ(r.layers.size(), 1u);
  EXPECT_TRUE(r.layers[0].match);
  EXPECT_TRUE(r.bit_exact);
  std::cout << "big_linear (" << to_string(target) << ", "
            << r.compiled.tiling.nodes[0].best.label()
            << "): " << r.compiled.memory.stream[0].reason << "; L2 " << r.compiled.memory.plan.peak
            << " B, " << r.total_cycles << " cycles, L3 not hidden " << r.l3_cycles << "\n";
}

TEST(StreamingLinear, BitExactOnTheHost) {
  run_big_linear(Target::kHost, kDefaultL1Budget);
  run_big_linear(Target::kHost, 12000);
}
TEST(StreamingLinear, BitExactOnTheEmulator) {
  run_big_linear(Target::kEmu, kDefaultL1Budget);
  run_big_linear(Target::kEmu, 12000);
}

TEST(StreamingRandom, Host) {
  run_random(Target::kHost, 12);
}
TEST(StreamingRandom, Emu) {
  run_random(Target::kEmu, 4);
}

}  // namespace
}  // namespace at
