// int8 softmax vs the definition (docs/arithmetic.md), with the exponential table of a
// random input scale, over c channels at hw positions, on 1..8 cores.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "bk/bk8.h"
#include "harness.h"
#include "ref8.h"

namespace {

using ref8::rnd;

TEST(Softmax8Kernel, MatchesDefinition) {
  std::mt19937 rng(831);
  int cases = 0;
  for (int i = 0; i < 220 && !testing::Test::HasFailure(); ++i) {
    const int c = rnd(rng, 0, 9) ? rnd(rng, 1, 12) : rnd(rng, 1, 3000), hw = rnd(rng, 1, 9);
    const bool u = rnd(rng, 0, 1);
    const double s = std::ldexp(1.0, -rnd(rng, 0, 8)) * (1.0 + rnd(rng, 0, 99) / 100.0);
    uint32_t e[256];
    for (int d = 0; d < 256; ++d) e[d] = uint32_t(std::llround(65536.0 * std::exp(-s * d)));
    std::vector<uint8_t> x(static_cast<size_t>(c) * hw), z(x.size(), 0x5a);
    for (auto& v : x) v = uint8_t(rnd(rng, 0, 255));
    bk8_softmax_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = x.data(), a.out = z.data(), a.e = e, a.c = uint32_t(c), a.hw = uint32_t(hw);
    a.in_unsigned = u;
    ASSERT_EQ(bk8_softmax_check(&a), BK_OK);
    bktest::run_team(1 + i % 8, bk8_softmax, &a);
    ++cases;
    for (int p = 0; p < hw; ++p) {
      auto q = [&](int ch) {
        const uint8_t b = x[size_t(ch) * hw + p];
        return u ? int(b) : int(int8_t(b));
      };
      int m = -1000;
      for (int ch = 0; ch < c; ++ch) m = std::max(m, q(ch));
      uint64_t sum = 0;
      for (int ch = 0; ch < c; ++ch) sum += e[m - q(ch)];
      const uint64_t inv = (uint64_t(1) << 47) / sum;
      for (int ch = 0; ch < c; ++ch) {
        const uint64_t v =
            std::min<uint64_t>(255, (e[m - q(ch)] * inv + (uint64_t(1) << 38)) >> 39);
        ASSERT_EQ(v, z[size_t(ch) * hw + p]) << "case " << i << " position " << p << " c " << ch;
      }
    }
  }
  std::printf("[ cases    ] softmax8: %d random cases vs the definition\n", cases);
  EXPECT_GE(cases, 200);
}

}  // namespace
