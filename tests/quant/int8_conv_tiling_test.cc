// int8 convs whose input channels do not fit L1 at once are tiled over input channels (the
// tile's int32 sums in an L1 acc buffer between the K_in tiles, a fused max-pool pooling the
// whole conv tile's sums in the last one), and grouped convs (neither dense nor depthwise)
// run as dense convs per group: float graphs quantised to int8, tiled, generated and run
// bit-exact against the integer reference on the host and on gap8-emu, with the weights in
// L2 whole or streamed from L3 in chunks.
#include <gtest/gtest.h>

#include <random>

#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"
#include "quantize_random.h"
#include "ref/int8_executor.h"

namespace at::quant {
namespace {

// A float graph quantised to int8 from random calibration inputs, and an int8 input.
struct Case {
  Quantized q;
  std::vector<int16_t> input;
};

void quantized(const std::string& yaml, uint32_t seed, Case* c) {
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_text(yaml, "conv.yaml", &g, &err)) << err;
  std::mt19937 rng(seed);
  std::vector<float> x;
  ASSERT_TRUE(test::quantize_random(g, 2, &rng, &c->q, &x, &err)) << err;
  const std::vector<int32_t> xq = ref::quantize_input(x, *c->q.g.tensor(c->q.g.input.tensor));
  c->input.assign(xq.begin(), xq.end());
}

// One conv node (+ relu, + max-pool) over a cin x h x w input.
std::string conv_graph(int cin, int h, int w, int k, int s, int pad, int cout, int group, bool relu,
                       int pool_k, int pool_s, uint32_t seed) {
  std::string epi;
  if (relu) epi += "relu";
  if (pool_k)
    epi += std::string(epi.empty() ? "" : ", ") + "max_pool: {k: " + std::to_string(pool_k) +
           ", stride: " + std::to_string(pool_s) + "}";
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"(name: conv_%u
dtype: float32
input: {name: x, shape: [%d, %d, %d]}
nodes:
  - name: conv
    inputs: [x]
    output: y
    prologue: [set_bias]
    body: [conv: {k: %d, stride: %d, pad: %d, out: %d, group: %d}]
%s    weights: {synthetic: {seed: %u, range: [-64, 64]}}
    bias: {synthetic: {seed: %u, range: [-256, 255]}}
outputs: [y]
)",
                seed, cin, h, w, k, s, pad, cout, group,
                epi.empty() ? "" : ("    epilogue: [" + epi + "]\n").c_str(), 2 * seed,
                2 * seed + 1);
  return buf;
}

struct Ran {
  Tiling t;
  bool chunked = false;
};

void run(const Case& c, Target target, int64_t l1_budget, int64_t chunk_bytes, Ran* out) {
  std::string why;
  if (!target_available(target, &why)) GTEST_SKIP() << why;
  RunOptions o;
  o.target = target;
  o.input = &c.input;
  o.weights = &c.q.w;
  o.compile.tiling.l1_budget = l1_budget;
  o.compile.memory.weight_chunk_bytes = chunk_bytes;
  RunResult r;
  std::string err;
  ASSERT_TRUE(run_graph(c.q.g, o, &r, &err)) << err;
  out->t = r.compiled.tiling.nodes[0].best;
  out->chunked = r.compiled.memory.stream[0].chunks > 1;
  EXPECT_TRUE(r.reference_checked);
  EXPECT_TRUE(r.bit_exact) << r.mismatches << " mismatches, " << out->t.label() << "\n"
                           << layer_table(r);
}

// The issue's cliff: a conv + max-pool over 128 input channels whose whole-channel tile (128
// channels of the 4 input rows of one pooled row) with its HWC re-layout is over L1.
const char* kWidePool = "wide";
std::string wide_pool() {
  return conv_graph(128, 24, 64, 3, 1, 1, 32, 1, true, 2, 2, 5);
}
// A 3x3 conv with 512 input channels on a 25x25 map.
std::string wide_conv() {
  return conv_graph(512, 25, 25, 3, 1, 1, 16, 1, false, 0, 0, 6);
}
// A grouped one, 2 groups of 255 input channels (odd) and 5 output channels.
std::string wide_grouped() {
  return conv_graph(510, 25, 25, 3, 1, 1, 10, 2, true, 0, 0, 8);
}

TEST(Int8KinSplit, WidePoolFitsOnlyWithAnAccBuffer) {
  Case c;
  quantized(wide_pool(), 5, &c);
  if (HasFatalFailure()) return;
  TilingOptions opt;
  NodeTiling nt;
  std::string err;
  ASSERT_TRUE(enumerate_tilings(c.q.g, 0, opt, &nt, &err)) << err;
  ASSERT_FALSE(nt.candidates.empty());
  for (const Tiling& t : nt.candidates)
    EXPECT_GT(t.n_kin, 1) << t.label() << " (" << kWidePool << ")";
  const Tiling& b = nt.best;
  EXPECT_LE(b.l1_bytes, opt.l1_budget);
  const L1Buffer* acc = b.buffer("acc");
  ASSERT_NE(acc, nullptr) << b.label();
  // The int32 sums of the tile's conv rows (2 per pooled row), 64 columns.
  const int64_t conv_rows = std::min(2 * b.h_tile, 24);
  EXPECT_EQ(acc->bytes, int64_t(b.kout_tile) * conv_rows * 64 * 4) << b.label();
  EXPECT_EQ(b.kin_tile % 4, 0) << b.label();
}

TEST(Int8KinSplit, WideConvFitsOnlySplit) {
  Case c;
  quantized(wide_conv(), 6, &c);
  if (HasFatalFailure()) return;
  TilingOptions opt;
  NodeTiling nt;
  std::string err;
  ASSERT_TRUE(enumerate_tilings(c.q.g, 0, opt, &nt, &err)) << err;
  for (const Tiling& t : nt.candidates) EXPECT_GT(t.n_kin, 1) << t.label();
  EXPECT_NE(nt.best.buffer("acc"), nullptr) << nt.best.label();
}

void run_wide(Target target) {
  for (const std::string& yaml : {wide_pool(), wide_conv(), wide_grouped()}) {
    SCOPED_TRACE(yaml);
    Case c;
    quantized(yaml, 7, &c);
    if (testing::Test::HasFatalFailure()) return;
    Ran r;
    run(c, target, kDefaultL1Budget, 0, &r);
    if (testing::Test::HasFatalFailure() || testing::Test::IsSkipped()) return;
    EXPECT_GT(r.t.n_kin, 1) << r.t.label();
  }
}

TEST(Int8KinSplit, WideConvsBitExactOnTheHost) {
  run_wide(Target::kHost);
}

TEST(Int8KinSplit, WideConvsBitExactOnTheEmulator) {
  run_wide(Target::kEmu);
}

// A random conv (odd sizes; k 1, 3 or 5 by 1 or 3; stride 1 or 2; sometimes relu and a
// max-pool), dense with 9..90 input channels or grouped (groups 2..8, odd channel counts per
// group), in an L1 small enough that most dense ones split K_in (half of the grouped ones in
// 8 KB); every third with its weights streamed in chunks.
struct Drawn {
  std::string yaml;
  int64_t l1 = 0, chunk = 0;
  bool grouped = false;
};
Drawn draw(uint32_t seed, bool grouped) {
  std::mt19937 rng(seed);
  auto pick = [&](int lo, int hi) { return lo + int(rng() % uint32_t(hi - lo + 1)); };
  const int ks[] = {1, 3, 3, 5};
  const int kh = ks[pick(0, 3)], kw = pick(0, 3) ? kh : (kh == 1 ? 3 : 1);
  const int s = pick(0, 3) ? 1 : 2;
  const bool pool = pick(0, 2) == 0;
  const int pk = pool ? 2 : 0, ps = pool ? 2 : 0;
  int group = 1, cin, cout;
  if (grouped) {
    group = pick(2, 8);
    cin = group * (2 * pick(1, 6) + 1);  // odd channels per group, at least 3
    cout = group * pick(1, 9);
  } else {
    cin = pick(9, 90);
    cout = pick(3, 29);
  }
  const int lo = std::max(kh, kw) + (pool ? s + 1 : 0);
  const int h = pick(lo, lo + 9), w = pick(lo, lo + 13);
  Drawn d;
  d.grouped = grouped;
  // Weights of k x k taps over pads of k / 2: the conv keeps its map at stride 1.
  std::string yaml = conv_graph(cin, h, w, kh, s, 0, cout, group, pick(0, 1), pk, ps, seed);
  if (kh != kw) {
    const std::string from = "k: " + std::to_string(kh) + ",";
    yaml.replace(yaml.find(from), from.size(),
                 "k: [" + std::to_string(kh) + ", " + std::to_string(kw) + "],");
  }
  const std::string pad = "pad: 0";
  yaml.replace(yaml.find(pad), pad.size(),
               "pad: [" + std::to_string(kh / 2) + ", " + std::to_string(kw / 2) + "]");
  d.yaml = yaml;
  d.l1 = grouped ? (seed % 2 ? kDefaultL1Budget : 8192) : 3072 + 1024 * (seed % 4);
  d.chunk = seed % 3 == 0 ? 256 : 0;
  return d;
}

void run_random(Target target, bool grouped, int cases) {
  int splits = 0, chunked = 0;
  for (int i = 0; i < cases; ++i) {
    const uint32_t seed = (grouped ? 700 : 500) + uint32_t(i);
    const Drawn d = draw(seed, grouped);
    SCOPED_TRACE(d.yaml);
    Case c;
    quantized(d.yaml, seed, &c);
    if (testing::Test::HasFatalFailure()) return;
    Ran r;
    run(c, target, d.l1, d.chunk, &r);
    if (testing::Test::HasFatalFailure() || testing::Test::IsSkipped()) return;
    splits += r.t.n_kin > 1;
    chunked += r.chunked;
  }
  std::printf(
      "[ cases    ] %d random %s int8 convs bit-exact (%s), %d tiled over K_in, %d with "
      "streamed weights\n",
      cases, grouped ? "grouped" : "dense", to_string(target), splits, chunked);
  if (!grouped) {
    EXPECT_GE(splits * 2, cases);
  }
  EXPECT_GE(chunked, 1);
}

TEST(Int8KinSplit, RandomConvsBitExactOnTheHost) {
  run_random(Target::kHost, false, 24);
}

TEST(Int8KinSplit, RandomConvsBitExactOnTheEmulator) {
  run_random(Target::kEmu, false, 6);
}

TEST(Int8Grouped, RandomConvsBitExactOnTheHost) {
  run_random(Target::kHost, true, 24);
}

TEST(Int8Grouped, RandomConvsBitExactOnTheEmulator) {
  run_random(Target::kEmu, true, 6);
}

// A grouped conv's K_out tiles lie inside one group; its steps read their group's channels.
TEST(Int8Grouped, KoutTilesInsideAGroup) {
  Case c;
  quantized(conv_graph(15, 9, 11, 3, 1, 1, 20, 5, false, 0, 0, 3), 3, &c);
  if (HasFatalFailure()) return;
  TilingOptions opt;
  NodeTiling nt;
  std::string err;
  ASSERT_TRUE(enumerate_tilings(c.q.g, 0, opt, &nt, &err)) << err;
  for (const Tiling& t : nt.candidates) EXPECT_EQ(4 % t.kout_tile, 0) << t.label();
  EXPECT_TRUE(nt.nk.group == 5 && !nt.nk.depthwise);
}

}  // namespace
}  // namespace at::quant
