// int8 max and average pools with padding per side, ceil_mode and count_include_pad through
// the code generator (ops/int8/pool8.cc): random windows and strides over random maps, quantised
// to int8 from random calibration inputs, tiled (small L1 budgets force several row tiles,
// so the first tile pads the top and the last the bottom or hangs over it), planned,
// generated, built and run bit-exact with the integer reference on the host and gap8-emu.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "flow/run.h"
#include "flow/toolchain.h"
#include "quantize_random.h"
#include "tiling/tiling.h"

namespace at::quant {
namespace {

struct PoolCase {
  std::string yaml;
  int64_t l1_budget = kDefaultL1Budget;
  bool padded = false, ceil_over = false, cip = false, non_square = false;
};

int rnd(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// One pool node (its input uint8 behind a relu in some), square windows of one stride in
// half the cases.
PoolCase pool_case(uint32_t seed) {
  std::mt19937 rng(seed);
  PoolCase pc;
  const bool avg = seed % 2 == 0, ceil = rnd(rng, 0, 1), square = rnd(rng, 0, 1);
  // ceil_mode: strides of 2 or 3 and a map the windows do not cover exactly, mostly.
  const int kh = rnd(rng, 1, 5), sh = ceil ? rnd(rng, 2, 3) : rnd(rng, 1, 3);
  const int kw = square ? kh : rnd(rng, 1, 5),
            sw = square ? sh : (ceil ? rnd(rng, 2, 3) : rnd(rng, 1, 3));
  const int pt = rnd(rng, 0, kh - 1), pl = rnd(rng, 0, kw - 1), pb = rnd(rng, 0, kh - 1),
            pr = rnd(rng, 0, kw - 1);
  const int c = rnd(rng, 1, 4);
  int h = 0, w = 0;
  for (int tries = 0; tries < 8; ++tries) {
    h = rnd(rng, std::max(1, kh - pt - pb), 40), w = rnd(rng, std::max(1, kw - pl - pr), 24);
    if (!ceil || ((h + pt + pb - kh) % sh && (w + pl + pr - kw) % sw)) break;
  }
  pc.padded = pt || pl || pb || pr;
  pc.non_square = !square && (kh != kw || sh != sw);
  pc.ceil_over =
      ceil &&
      (Op::window_dim(h, kh, sh, pt, pb, true) != Op::window_dim(h, kh, sh, pt, pb, false) ||
       Op::window_dim(w, kw, sw, pl, pr, true) != Op::window_dim(w, kw, sw, pl, pr, false));
  pc.cip = avg && rnd(rng, 0, 1);
  // Two cases in three: an L1 budget of two output rows of one channel (its input and
  // output tiles double-buffered, the multipliers, alignment), so the map is cut in row
  // tiles (the first pads the top, the last the bottom).
  const int ow = int(Op::window_dim(w, kw, sw, pl, pr, ceil));
  if (rnd(rng, 0, 2)) pc.l1_budget = 2 * (sh + kh) * w + 4 * ow + 5 * (kh * kw + 1) + 64;
  const bool relu = rnd(rng, 0, 2) == 0;
  auto pair = [](int a, int b) { return "[" + std::to_string(a) + ", " + std::to_string(b) + "]"; };
  std::string attrs = "k: " + pair(kh, kw) + ", stride: " + pair(sh, sw) + ", pad: [" +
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
  int padded_tiles = 0, ceil_over = 0, cip = 0, non_square = 0, ran = 0;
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
    non_square += pc.non_square;
  }
  std::printf(
      "[ cases    ] int8 pools (%s): %d graphs; padded in several row tiles %d, a ceil_mode "
      "window over the border %d, count_include_pad %d, non-square %d\n",
      to_string(target), ran, padded_tiles, ceil_over, cip, non_square);
  EXPECT_GE(padded_tiles, int(cases) / 8);
  EXPECT_GE(ceil_over, int(cases) / 8);
  EXPECT_GE(cip, int(cases) / 8);
  EXPECT_GE(non_square, int(cases) / 8);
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
TEST(Int8PoolCodegen, WindowOverTheKernelsLimitIsALocatedError) {
  Quantized q;
  std::vector<int16_t> x;
  quantized(
      "name: pool\ndtype: float32\ninput:\n  name: x\n  shape: [1, 256, 2]\nnodes:\n"
      "  - name: p\n    inputs: [x]\n    output: y\n    body: [max_pool: {k: [256, 1]}]\n",
      1, &q, &x);
  if (::testing::Test::HasFatalFailure()) return;
  TilingPlan tp;
  std::string err;
  EXPECT_FALSE(tile_graph(q.g, TilingOptions{}, &tp, &err));
  EXPECT_EQ(err,
            "pool.yaml:7:11: error: node 'p': op 'max_pool' with window 256x1, stride 256x1 on "
            "int8 tensors is not supported by the GAP8 code generator yet (it takes windows and "
            "strides up to 255)")
      << err;
}

}  // namespace
}  // namespace at::quant
