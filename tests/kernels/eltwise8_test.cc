// int8 element-wise kernels vs the plain reference: add with two scales (and a broadcast
// per-channel constant), the unfused activations (requantise/clamp, LeakyRelu) and sigmoid,
// on 1..8 cores, in place and not.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "bk/bk8.h"
#include "harness.h"
#include "ref8.h"

namespace {

using ref8::rnd;

int val(uint8_t b, bool u) {
  return u ? int(b) : int(int8_t(b));
}

TEST(Eltwise8Kernel, AddMatchesReference) {
  std::mt19937 rng(821);
  int cases = 0, bcast = 0;
  for (int i = 0; i < 240 && !testing::Test::HasFailure(); ++i) {
    const int hw = rnd(rng, 0, 2) ? 0 : rnd(rng, 1, 40), c = rnd(rng, 1, 8);
    const int n = hw ? c * hw : rnd(rng, 1, 1000);
    const bool ua = rnd(rng, 0, 1), ub = rnd(rng, 0, 1), inplace = rnd(rng, 0, 3) == 0 && !hw;
    int lo, hi;
    ref8::random_clamp(rng, &lo, &hi);
    // multiplier_shift2: the larger ratio's multiplier in [2^30, 2^31), the other at most it.
    const int32_t mx = int32_t((1u << 30) + uint32_t(rnd(rng, 0, (1 << 30) - 1)));
    const int32_t my = rnd(rng, 0, 3) ? rnd(rng, 0, mx) : mx;
    const int32_t ma = rnd(rng, 0, 1) ? mx : my, mb = ma == mx ? my : mx;
    const int sh = rnd(rng, 0, 9) ? rnd(rng, 30, 33) : rnd(rng, 0, 62);
    std::vector<uint8_t> x(static_cast<size_t>(n)), y(static_cast<size_t>(hw ? c : n));
    std::vector<uint8_t> z(static_cast<size_t>(n), 0x5a);
    for (auto& v : x) v = uint8_t(rnd(rng, 0, 255));
    for (auto& v : y) v = uint8_t(rnd(rng, 0, 255));
    const std::vector<uint8_t> x0 = x;
    bk8_add_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = x.data(), a.in2 = y.data(), a.out = inplace ? x.data() : z.data(), a.n = uint32_t(n);
    a.hw = uint32_t(hw), a.in_unsigned = ua, a.in2_unsigned = ub, a.ma = ma, a.mb = mb;
    a.sh = uint8_t(sh), a.lo = int16_t(lo), a.hi = int16_t(hi);
    ASSERT_EQ(bk8_add_check(&a), BK_OK);
    bktest::run_team(1 + i % 8, bk8_add, &a);
    ++cases, bcast += hw > 0;
    const uint8_t* got = inplace ? x.data() : z.data();
    for (int j = 0; j < n; ++j) {
      const int e = ref8::requant(
          int64_t(val(x0[size_t(j)], ua)) * ma + int64_t(val(y[size_t(hw ? j / hw : j)], ub)) * mb,
          sh, lo, hi);
      ASSERT_EQ(e, val(got[size_t(j)], lo >= 0)) << "case " << i << " element " << j;
    }
  }
  std::printf("[ cases    ] add8: %d random cases vs the reference (broadcast constant %d)\n",
              cases, bcast);
  EXPECT_GE(cases, 200);
}

TEST(Eltwise8Kernel, ActivationsMatchReference) {
  std::mt19937 rng(822);
  int cases = 0, leaky = 0;
  for (int i = 0; i < 240 && !testing::Test::HasFailure(); ++i) {
    const int n = rnd(rng, 1, 700);
    const bool u = rnd(rng, 0, 1), is_leaky = i % 2, neg = rnd(rng, 0, 1);
    int lo, hi;
    ref8::random_clamp(rng, &lo, &hi);
    int32_t m, mn;
    uint8_t sh, shn;
    ref8::random_mn(rng, &m, &sh, 30);
    ref8::random_mn(rng, &mn, &shn, 32);
    std::vector<uint8_t> x(static_cast<size_t>(n)), z(static_cast<size_t>(n), 0x5a);
    for (auto& v : x) v = uint8_t(rnd(rng, 0, 255));
    bk8_act_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = x.data(), a.out = z.data(), a.n = uint32_t(n);
    a.kind = is_leaky ? BK8_ACT_LEAKY : BK8_ACT_REQUANT, a.in_unsigned = u, a.neg_negate = neg;
    a.m = m, a.mn = mn, a.sh = sh, a.shn = shn, a.lo = int16_t(lo), a.hi = int16_t(hi);
    ASSERT_EQ(bk8_act_check(&a), BK_OK);
    bktest::run_team(1 + i % 8, bk8_act, &a);
    ++cases, leaky += is_leaky;
    for (int j = 0; j < n; ++j) {
      const int q = val(x[size_t(j)], u);
      int e;
      if (is_leaky && q < 0) {
        int64_t v = int64_t(q) * mn;
        if (shn > 0) v = (v + (int64_t(1) << (shn - 1))) >> shn;
        if (neg) v = -v;
        e = int(std::clamp<int64_t>(v, lo, hi));
      } else {
        e = ref8::requant(int64_t(q) * m, sh, lo, hi);
      }
      ASSERT_EQ(e, val(z[size_t(j)], lo >= 0)) << "case " << i << " element " << j;
    }
  }
  std::printf("[ cases    ] act8: %d random cases vs the reference (LeakyRelu %d)\n", cases, leaky);
  EXPECT_GE(cases, 200);
}

TEST(Eltwise8Kernel, SigmoidMatchesTable) {
  std::mt19937 rng(823);
  int cases = 0;
  for (int i = 0; i < 220 && !testing::Test::HasFailure(); ++i) {
    const int n = rnd(rng, 1, 600);
    const bool u = rnd(rng, 0, 1), inplace = rnd(rng, 0, 1);
    uint8_t table[256];
    for (auto& t : table) t = uint8_t(rnd(rng, 0, 255));
    std::vector<uint8_t> x(static_cast<size_t>(n)), z(static_cast<size_t>(n), 0x5a);
    for (auto& v : x) v = uint8_t(rnd(rng, 0, 255));
    const std::vector<uint8_t> x0 = x;
    bk8_sigmoid_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = x.data(), a.out = inplace ? x.data() : z.data(), a.table = table, a.n = uint32_t(n);
    a.in_unsigned = u;
    ASSERT_EQ(bk8_sigmoid_check(&a), BK_OK);
    bktest::run_team(1 + i % 8, bk8_sigmoid, &a);
    ++cases;
    for (int j = 0; j < n; ++j) {
      const int q = val(x0[size_t(j)], u);
      ASSERT_EQ(table[size_t(u ? q : q + 128)], (inplace ? x : z)[size_t(j)]) << "case " << i;
    }
  }
  std::printf("[ cases    ] sigmoid8: %d random cases vs the table\n", cases);
  EXPECT_GE(cases, 200);
}

}  // namespace
