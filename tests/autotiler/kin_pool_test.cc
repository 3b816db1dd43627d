// A conv with a fused max-pool whose input channels do not fit L1 at once is tiled over
// input channels (the conv tile's state in an L1 acc buffer across the K_in tiles, pooled by
// the last one): graphs/examples/wide_pool.yaml (128 input channels) tiles, generates and
// runs bit-exact against the reference executor in both arithmetic modes on the host and on
// gap8-emu; random pooled convs in a small L1 likewise.
#include <gtest/gtest.h>

#include <random>

#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"

namespace at {
namespace {

// graphs/examples/wide_pool.yaml: 128 x 24 x 40 input, 3x3 conv to 32 channels, ReLU,
// max-pool 2x2/2; a whole-channel tile (128 channels of 4 input rows) is larger than L1.
Graph wide_pool(Mode mode) {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(AT_SOURCE_DIR "/graphs/examples/wide_pool.yaml", &g, &err)) << err;
  return with_mode(g, mode);
}

Graph parse(const std::string& yaml) {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_text(yaml, "pooled.yaml", &g, &err)) << err;
  return g;
}

const Mode kModes[] = {Mode::kInt32, Mode::kPerInputChannel};

TEST(KinPool, TilesOverInputChannelsWithAnAccBuffer) {
  for (Mode mode : kModes) {
    SCOPED_TRACE(to_string(mode));
    const Graph g = wide_pool(mode);
    TilingOptions opt;
    NodeTiling nt;
    std::string err;
    ASSERT_TRUE(enumerate_tilings(g, 0, opt, &nt, &err)) << err;
    ASSERT_FALSE(nt.candidates.empty());
    // No tiling with whole channels fits: the smallest (one pooled row, one output channel)
    // is over the budget.
    for (const Tiling& t : nt.candidates) EXPECT_GT(t.n_kin, 1) << t.label();
    Tiling whole;
    whole.scheme = Scheme::kSpatial;
    whole.h_tile = 1;
    whole.kin_tile = 128;
    whole.kout_tile = 1;
    ASSERT_TRUE(complete_tiling(nt.nk, opt, &whole));
    EXPECT_GT(whole.l1_bytes, opt.l1_budget);
    // The best: acc holds the tile's conv rows (2 per pooled row, 40 columns), int32 sums or
    // the int16 per_input_channel state.
    const Tiling& b = nt.best;
    EXPECT_LE(b.l1_bytes, opt.l1_budget);
    const L1Buffer* acc = b.buffer("acc");
    ASSERT_NE(acc, nullptr) << b.label();
    const int64_t conv_rows = std::min(2 * b.h_tile, 24);
    EXPECT_EQ(acc->bytes, int64_t(b.kout_tile) * conv_rows * 40 * (mode == Mode::kInt32 ? 4 : 2));
  }
}

void run(const Graph& g, Target target, int64_t l1_budget, uint32_t seed, bool* split) {
  std::string why;
  if (!target_available(target, &why)) GTEST_SKIP() << why;
  RunOptions o;
  o.target = target;
  o.input_seed = seed;
  o.compile.source_name = g.name + ".yaml";
  o.compile.tiling.l1_budget = l1_budget;
  RunResult r;
  std::string err;
  ASSERT_TRUE(run_graph(g, o, &r, &err)) << err;
  const Tiling& t = r.compiled.tiling.nodes[0].best;
  *split = t.n_kin > 1;
  for (const LayerResult& l : r.layers) EXPECT_TRUE(l.match) << l.name << " " << t.label();
  EXPECT_TRUE(r.bit_exact) << t.label();
}

TEST(KinPool, WidePoolBitExactOnTheHost) {
  for (Mode mode : kModes) {
    bool split = false;
    run(wide_pool(mode), Target::kHost, kDefaultL1Budget, 7, &split);
    EXPECT_TRUE(split) << to_string(mode);
  }
}

TEST(KinPool, WidePoolBitExactOnTheEmulator) {
  for (Mode mode : kModes) {
    bool split = false;
    run(wide_pool(mode), Target::kEmu, kDefaultL1Budget, 7, &split);
    if (HasFatalFailure() || IsSkipped()) return;
    EXPECT_TRUE(split) << to_string(mode);
  }
}

// A random conv + max-pool (odd sizes, 9..70 input channels, k 1/3/5, stride 1/2, pool
// 2x2/2, 3x3/2 or 2x2/1, either mode) in an L1 small enough that most split K_in.
std::string random_pooled(uint32_t seed) {
  std::mt19937 rng(seed);
  auto pick = [&](int lo, int hi) { return lo + int(rng() % uint32_t(hi - lo + 1)); };
  const int ks[] = {1, 3, 3, 5};
  const int k = ks[pick(0, 3)], s = pick(0, 3) ? 1 : 2, pad = k / 2;
  const int pk = pick(0, 2) ? 2 : 3, ps = pick(0, 3) ? 2 : 1;
  const int cin = pick(9, 70), cout = pick(3, 29);
  const int lo = (pk - 1) * s + k;  // at least pk conv rows and columns
  const int h = pick(lo, lo + 9), w = pick(lo, lo + 13);
  const char* mode = rng() % 2 ? "int32" : "per_input_channel";
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"(name: pooled_%u
mode: %s
input: {name: x, shape: [%d, %d, %d], frac: 10}
nodes:
  - name: conv
    inputs: [x]
    output: {name: c, frac: 10}
    prologue: [set_bias]
    body: [conv: {k: %d, stride: %d, pad: %d, out: %d}]
    epilogue: [%smax_pool: {k: %d, stride: %d}]
    weights: {synthetic: {seed: %u, range: [-512, 511]}, frac: 14}
    bias: {synthetic: {seed: %u, range: [-512, 511]}, frac: 10}
outputs: [c]
)",
                seed, mode, cin, h, w, k, s, pad, cout, rng() % 2 ? "relu, " : "", pk, ps, 2 * seed,
                2 * seed + 1);
  return buf;
}

void run_random(Target target, int cases) {
  int splits = 0;
  for (int i = 0; i < cases; ++i) {
    const uint32_t seed = 900 + uint32_t(i);
    const std::string yaml = random_pooled(seed);
    SCOPED_TRACE(yaml);
    bool split = false;
    run(parse(yaml), target, 6144 + 2048 * (i % 4), seed, &split);
    if (testing::Test::HasFatalFailure() || testing::Test::IsSkipped()) return;
    splits += split;
  }
  std::printf("[ cases    ] %d random conv + max-pool graphs bit-exact (%s), %d tiled over K_in\n",
              cases, to_string(target), splits);
  EXPECT_GE(splits * 2, cases);
}

TEST(KinPool, RandomPooledConvsBitExactOnTheHost) {
  run_random(Target::kHost, 16);
}

TEST(KinPool, RandomPooledConvsBitExactOnTheEmulator) {
  run_random(Target::kEmu, 6);
}

}  // namespace
}  // namespace at
