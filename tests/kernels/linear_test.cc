// Linear kernel vs the reference op: both parallel schemes, 1..8 cores, inputs fed in one
// or several calls (first/last with the int32 sums in acc), weight rows with a stride.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "bk/bk.h"
#include "harness.h"
#include "ref/ops.h"

namespace {
using bktest::rnd;

TEST(Linear, MatchesReference) {
  std::mt19937 rng(11);
  int ran = 0;
  for (int i = 0; i < 300 && !HasFailure(); ++i, ++ran) {
    const int nin = rnd(rng, 0, 3) ? rnd(rng, 1, 60) : rnd(rng, 60, 7000);
    const int nout = rnd(rng, 1, 12);
    const int shift = rnd(rng, 0, 5) ? rnd(rng, 0, 16) : rnd(rng, 0, 31);
    const int range = rnd(rng, 0, 2) ? 32767 : 300;
    const bool relu = rnd(rng, 0, 1);
    const int cores = 1 + i % 8, scheme = (i / 8) % 2;
    SCOPED_TRACE(testing::Message() << "nin " << nin << " nout " << nout << " shift " << shift
                                    << " cores " << cores << " scheme " << scheme);
    auto in = bktest::random_vec(rng, size_t(nin), range);
    auto w = bktest::random_vec(rng, size_t(nin) * nout, range);
    auto bias = bktest::random_vec(rng, size_t(nout), range);
    auto ref = at::ref::linear(in, w.data(), bias.data(), nout, shift);
    if (relu) ref = at::ref::relu(ref);
    std::vector<int> cuts{0, nin};
    for (int n = rnd(rng, 0, std::min(3, nin - 1)); n > 0; --n)
      cuts.push_back(rnd(rng, 1, nin - 1));
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    std::vector<int16_t> out(size_t(nout), 0x5a5a);
    std::vector<int32_t> acc(size_t(nout), 0x5a5a5a5a);
    for (size_t k = 0; k + 1 < cuts.size(); ++k) {
      bk_linear_args_t a;
      std::memset(&a, 0, sizeof a);
      a.in = in.data() + cuts[k];
      a.w = w.data() + cuts[k];  // rows of nin weights, this call's slice first
      a.w_stride = uint32_t(nin);
      a.bias = bias.data();
      a.out = out.data();
      a.nin = uint32_t(cuts[k + 1] - cuts[k]);
      a.nout = uint16_t(nout);
      a.shift = uint8_t(shift);
      a.scheme = uint8_t(scheme);
      a.first = k == 0;
      a.last = k + 2 == cuts.size();
      a.relu = relu;
      a.nb_cores = uint8_t(rnd(rng, 0, 2) ? cores : 8);
      a.acc = (a.first && a.last) ? nullptr : acc.data();
      std::vector<uint8_t> scratch(bk_linear_buffer_size(&a) + 4);
      a.scratch = bk_linear_buffer_size(&a) ? scratch.data() : nullptr;
      ASSERT_EQ(bk_linear_check(&a), BK_OK);
      bktest::run_team(cores, bk_linear_q16, &a);
    }
    ASSERT_EQ(out, ref);
  }
  std::printf("[ cases    ] linear: %d random cases vs the reference (cores 1..8)\n", ran);
  EXPECT_GE(ran, 200);
}

TEST(Linear, CheckRejectsBadArguments) {
  int16_t v[4] = {0};
  bk_linear_args_t a;
  std::memset(&a, 0, sizeof a);
  a.in = a.w = a.bias = a.out = v;
  a.nin = 4;
  a.w_stride = 4;
  a.nout = 1;
  a.first = a.last = 1;
  EXPECT_EQ(bk_linear_check(&a), BK_OK);
  a.scheme = BK_LINEAR_OVER_INPUTS;
  EXPECT_EQ(bk_linear_check(&a), BK_ERR_SCRATCH);
  a.scheme = 0;
  a.w_stride = 3;
  EXPECT_EQ(bk_linear_check(&a), BK_ERR_SHAPE);
}
}  // namespace
