// int8 linear kernel vs the plain reference: both schemes (over outputs; over inputs with
// the per-core reduction), inputs fed in one or several calls, int8 and uint8 inputs, odd
// sizes and strides, 1..8 cores.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "bk/bk8.h"
#include "harness.h"
#include "ref8.h"

namespace {

using ref8::rnd;

TEST(Linear8Kernel, MatchesReference) {
  std::mt19937 rng(841);
  int cases = 0, split = 0, over_inputs = 0;
  for (int i = 0; i < 300 && !testing::Test::HasFailure(); ++i) {
    const int nin = rnd(rng, 0, 4) ? rnd(rng, 1, 300) : rnd(rng, 1, 7000), nout = rnd(rng, 1, 12);
    const int stride = nin + rnd(rng, 0, 5);
    const bool u = rnd(rng, 0, 1);
    const int cores = 1 + i % 8, scheme = (i / 8) % 2;
    int lo, hi;
    ref8::random_clamp(rng, &lo, &hi);
    std::vector<uint8_t> x(static_cast<size_t>(nin) + 3);
    for (auto& v : x) v = uint8_t(rnd(rng, 0, 255));
    std::vector<int8_t> w(static_cast<size_t>(nout) * stride + 3);
    for (auto& v : w) v = int8_t(rnd(rng, -127, 127));
    std::vector<int32_t> bias(static_cast<size_t>(nout)), m(static_cast<size_t>(nout)),
        acc(static_cast<size_t>(nout), 0x5a5a5a5a);
    std::vector<uint8_t> n(static_cast<size_t>(nout)), out(static_cast<size_t>(nout), 0x5a);
    for (auto& v : bias) v = rnd(rng, -100000, 100000);
    for (int o = 0; o < nout; ++o) ref8::random_mn(rng, &m[size_t(o)], &n[size_t(o)], 40);
    // Misaligned slices: inputs and weights start at random byte offsets.
    const int xo = rnd(rng, 0, 3), wo = rnd(rng, 0, 3);
    std::vector<int> cuts{0, nin};
    if (nin > 1 && rnd(rng, 0, 1)) cuts.insert(cuts.begin() + 1, rnd(rng, 1, nin - 1));
    for (size_t k = 0; k + 1 < cuts.size(); ++k) {
      bk8_linear_args_t a;
      std::memset(&a, 0, sizeof a);
      a.in = x.data() + xo + cuts[k];
      a.w = w.data() + wo + cuts[k];
      a.bias = bias.data();
      a.q.m = m.data(), a.q.n = n.data(), a.q.lo = int16_t(lo), a.q.hi = int16_t(hi);
      a.out = out.data();
      a.nin = uint32_t(cuts[k + 1] - cuts[k]);
      a.w_stride = uint32_t(stride);
      a.nout = uint16_t(nout);
      a.in_unsigned = u;
      a.scheme = uint8_t(scheme);
      a.first = k == 0;
      a.last = k + 2 == cuts.size();
      a.nb_cores = uint8_t(rnd(rng, 0, 1) ? cores : 8);
      a.acc = a.first && a.last ? nullptr : acc.data();
      std::vector<uint32_t> scratch(bk8_linear_buffer_size(&a) / 4 + 1);
      a.scratch = scratch.data();
      ASSERT_EQ(bk8_linear_check(&a), BK_OK);
      bktest::run_team(cores, bk8_linear, &a);
    }
    ++cases, split += cuts.size() > 2, over_inputs += scheme;
    for (int o = 0; o < nout; ++o) {
      uint32_t s = uint32_t(bias[size_t(o)]);
      for (int j = 0; j < nin; ++j) {
        const uint8_t b = x[size_t(xo + j)];
        s += uint32_t((u ? int(b) : int(int8_t(b))) * w[size_t(wo) + size_t(o) * stride + j]);
      }
      const int e = ref8::requant(int64_t(int32_t(s)) * m[size_t(o)], n[size_t(o)], lo, hi);
      const uint8_t g = out[size_t(o)];
      ASSERT_EQ(e, lo < 0 ? int(int8_t(g)) : int(g)) << "case " << i << " output " << o;
    }
  }
  std::printf(
      "[ cases    ] linear8: %d random cases vs the reference (over inputs %d; split "
      "inputs %d)\n",
      cases, over_inputs, split);
  EXPECT_GE(cases, 200);
}

}  // namespace
