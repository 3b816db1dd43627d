// Set-bias, ReLU, add and add + ReLU vs the reference ops: random lengths (odd, 1, large),
// any core count, in place and out of place.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "bk/bk.h"
#include "harness.h"
#include "ref/ops.h"

namespace {
using bktest::rnd;

size_t random_len(std::mt19937& rng) {
  switch (rnd(rng, 0, 3)) {
    case 0:
      return size_t(rnd(rng, 1, 9));
    case 1:
      return size_t(rnd(rng, 10, 200));
    default:
      return size_t(rnd(rng, 200, 3000));
  }
}

TEST(Relu, MatchesReference) {
  std::mt19937 rng(5);
  int ran = 0;
  for (int i = 0; i < 250 && !HasFailure(); ++i, ++ran) {
    const size_t n = random_len(rng);
    auto in = bktest::random_vec(rng, n, 32767);
    auto ref = at::ref::relu(in);
    std::vector<int16_t> out(n, 0x5a5a);
    const bool inplace = i & 1;
    bk_eltwise_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = in.data();
    a.out = inplace ? in.data() : out.data();
    a.n = uint32_t(n);
    ASSERT_EQ(bk_relu_check(&a), BK_OK);
    bktest::run_team(1 + i % 8, bk_relu_q16, &a);
    ASSERT_EQ(inplace ? in : out, ref) << "n " << n << " cores " << 1 + i % 8;
  }
  std::printf("[ cases    ] relu: %d random cases vs the reference (cores 1..8)\n", ran);
  EXPECT_GE(ran, 200);
}

TEST(Add, MatchesReference) {
  std::mt19937 rng(6);
  int ran = 0;
  for (int i = 0; i < 250 && !HasFailure(); ++i, ++ran) {
    const size_t n = random_len(rng);
    auto x = bktest::random_vec(rng, n, 32767);
    auto y = bktest::random_vec(rng, n, rnd(rng, 0, 1) ? 32767 : 100);
    const bool relu = (i / 8) & 1, inplace = i & 1;
    auto ref = at::ref::add(x, y);
    if (relu) ref = at::ref::relu(ref);
    std::vector<int16_t> out(n, 0x5a5a);
    bk_eltwise_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = x.data();
    a.in2 = y.data();
    a.out = inplace ? y.data() : out.data();
    a.n = uint32_t(n);
    a.relu = relu;
    ASSERT_EQ(bk_add_check(&a), BK_OK);
    bktest::run_team(1 + i % 8, bk_add_q16, &a);
    ASSERT_EQ(inplace ? y : out, ref) << "n " << n << " relu " << relu;
  }
  std::printf("[ cases    ] add (+relu): %d random cases vs the reference (cores 1..8)\n", ran);
  EXPECT_GE(ran, 200);
}

TEST(SetBias, FillsChannels) {
  std::mt19937 rng(8);
  int ran = 0;
  for (int i = 0; i < 250 && !HasFailure(); ++i, ++ran) {
    const int c = rnd(rng, 1, 12);
    const uint32_t hw = uint32_t(rnd(rng, 0, 3) ? rnd(rng, 1, 9) : rnd(rng, 10, 700));
    auto bias = bktest::random_vec(rng, size_t(c), 32767);
    std::vector<int16_t> out(size_t(c) * hw, 0x5a5a), ref(out.size());
    for (int k = 0; k < c; ++k)
      for (uint32_t j = 0; j < hw; ++j) ref[size_t(k) * hw + j] = bias[size_t(k)];
    bk_setbias_args_t a{out.data(), bias.data(), uint16_t(c), hw};
    ASSERT_EQ(bk_setbias_check(&a), BK_OK);
    bktest::run_team(1 + i % 8, bk_setbias_q16, &a);
    ASSERT_EQ(out, ref) << "c " << c << " hw " << hw << " cores " << 1 + i % 8;
  }
  std::printf("[ cases    ] set-bias: %d random cases vs the reference (cores 1..8)\n", ran);
  EXPECT_GE(ran, 200);
}

TEST(Eltwise, CheckRejectsBadArguments) {
  int16_t v[2] = {0, 0};
  bk_eltwise_args_t a;
  std::memset(&a, 0, sizeof a);
  a.in = a.out = v;
  a.n = 2;
  EXPECT_EQ(bk_relu_check(&a), BK_OK);
  EXPECT_EQ(bk_add_check(&a), BK_ERR_NULL);
  a.n = 0;
  EXPECT_EQ(bk_relu_check(&a), BK_ERR_SHAPE);
  bk_setbias_args_t b{v, nullptr, 1, 1};
  EXPECT_EQ(bk_setbias_check(&b), BK_ERR_NULL);
}
}  // namespace
