// int8 max and average pools with padding per side, ceil_mode and count_include_pad through
// the code generator (ops/int8/pool8.cc): random square windows over random maps, quantised
// to int8 from random calibration inputs, tiled (small L1 budgets force several row tiles,
// so the first tile pads the top and the last the bottom or hangs over it), planned,
// generated, built and run bit-exact with the integer reference on the host and gap8-emu.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "flow/run.h"
#include "flow/toolchain.h"
#include "int8_graph_case.h"
#include "tiling/tiling.h"

namespace at::quant {
namespace {

struct PoolCase {
  std::string yaml;
  int64_t l1_budget = kDefaultL1Budget;
  bool padded = false, ceil_over = false, cip = false;
};

int rnd(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// One pool node (its input uint8 behind a relu in some), a square window of one stride.
PoolCase pool_case(uint32_t seed) {
  std::mt19937 rng(seed);
  PoolCase pc;
  const bool avg = seed % 2 == 0, ceil = rnd(rng, 0, 1);
  // ceil_mode: a stride of 2 or 3 and a map the windows do not cover exactly, mostly.
  const int k = rnd(rng, 1, 5), s = ceil ? rnd(rng, 2, 3) : rnd(rng, 1, 3);
  const int pt = rnd(rng, 0, k - 1), pl = rnd(rng, 0, k - 1), pb = rnd(rng, 0, k - 1),
            pr = rnd(rng, 0, k - 1);
  const int c = rnd(rng, 1, 4);
  int h = 0, w = 0;
  for (int tries = 0; tries < 8; ++tries) {
    h = rnd(rng, std::max(1, k - pt - pb), 40), w = rnd(rng, std::max(1, k - pl - pr), 24);
    if (!ceil || ((h + pt + pb - k) % s && (w + pl + pr - k) % s)) break;
  }
  pc.padded = pt || pl || pb || pr;
  pc.ceil_over =
      ceil && (Op::window_dim(h, k, s, pt, pb, true) != Op::window_dim(h, k, s, pt, pb, false) ||
               Op::window_dim(w, k, s, pl, pr, true) != Op::window_dim(w, k, s, pl, pr, false));
  pc.cip = avg && rnd(rng, 0, 1);
  // Two cases in three: an L1 budget of two output rows of one channel (its input and
  // output tiles double-buffered, the multipliers, alignment), so the map is cut in row
  // tiles (the first pads the top, the last the bottom).
  const int ow = int(Op::window_dim(w, k, s, pl, pr, ceil));
  if (rnd(rng, 0, 2)) pc.l1_budget = 2 * (s + k) * w + 4 * ow + 5 * (k * k + 1) + 64;
  const bool relu = rnd(rng, 0, 2) == 0;
  std::string attrs = "k: " + std::to_string(k) + ", stride: " + std::to_string(s) + ", pad: [" +
                      std::to_string(pt) + ", " + std::to_string(pl) + ", " + std::to_string(pb) +
                      ", " + std::to_string(pr) + "]";
  if (ceil) attrs += ", ceil_mode: true";
  if (pc.cip) attrs += ", count_include_pad: true";
  std::string y = "name: pool\ndtype: float32\ninput:\n  name: x\n  shape: [" + std::to_string(c) +
                  ", " + std::to_string(h) + ", " + std::to_string(w) + "]\nnodes:\n";
  if (relu) y += "  - name: r\n    inputs: [x]\n    output: xr\n    body: [relu]\n";
  y += "  - name: p\n    inputs: [" + std::string(relu ? "xr" : "x") + "]\n    output: y\n";
  y += "    body: [" + std::string(avg ? "avg_pool" : "max_pool") + ": {" + attrs + "}]\n";
  pc.yaml = y;
  return pc;
}

void quantized(const std::string& yaml, uint32_t seed, Quantized* q, std::vector<int16_t>* x) {
  std::string err;
  ASSERT_TRUE(test::quantize_graph_text(yaml, "pool.yaml", seed, 3, q, x, &err)) << err;
}

void run_cases(Target target, uint32_t cases) {
  int padded_tiles = 0, ceil_over = 0, cip = 0, ran = 0;
  for (uint32_t seed = 1; seed <= cases; ++seed) {
    const PoolCase pc = pool_case(seed);
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + pc.yaml);
    Quantized q;
    std::vector<int16_t> x;
    quantized(pc.yaml, seed, &q, &x);
    if (::testing::Test::HasFatalFailure()) return;
    RunOptions o;
    o.target = target;
    o.input = &x;
    o.weights = &q.w;
    o.compile.tiling.l1_budget = pc.l1_budget;
    RunResult r;
    std::string err;
    ASSERT_TRUE(run_graph(q.g, o, &r, &err)) << err;
    EXPECT_TRUE(r.reference_checked);
    EXPECT_TRUE(r.bit_exact) << r.mismatches << " mismatches\n" << layer_table(r);
    ++ran;
    const Tiling& t = r.compiled.tiling.nodes.back().best;
    padded_tiles += pc.padded && t.n_h > 1;
    ceil_over += pc.ceil_over;
    cip += pc.cip;
  }
  std::printf(
      "[ cases    ] int8 pools (%s): %d graphs; padded in several row tiles %d, a ceil_mode "
      "window over the border %d, count_include_pad %d\n",
      to_string(target), ran, padded_tiles, ceil_over, cip);
  EXPECT_GE(padded_tiles, int(cases) / 8);
  EXPECT_GE(ceil_over, int(cases) / 8);
  EXPECT_GE(cip, int(cases) / 8);
}

TEST(Int8PoolCodegen, PaddedAndCeilPoolsBitExactOnTheHost) {
  run_cases(Target::kHost, 48);
}

TEST(Int8PoolCodegen, PaddedAndCeilPoolsBitExactOnGap8Emu) {
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  run_cases(Target::kEmu, 16);
}

// A window the kernel does not take is a located error of the tiling, not a crash.
TEST(Int8PoolCodegen, NonSquareWindowIsALocatedError) {
  Quantized q;
  std::vector<int16_t> x;
  quantized(
      "name: pool\ndtype: float32\ninput:\n  name: x\n  shape: [2, 8, 8]\nnodes:\n"
      "  - name: p\n    inputs: [x]\n    output: y\n    body: [max_pool: {k: [3, 2]}]\n",
      1, &q, &x);
  if (::testing::Test::HasFatalFailure()) return;
  TilingPlan tp;
  std::string err;
  EXPECT_FALSE(tile_graph(q.g, TilingOptions{}, &tp, &err));
  EXPECT_EQ(err,
            "pool.yaml:7:11: error: node 'p': op 'max_pool' with window 3x2, stride 3x2 on int8 "
            "tensors is not supported by the GAP8 code generator yet (it takes square windows "
            "up to 255, one stride)")
      << err;
}

}  // namespace
}  // namespace at::quant
