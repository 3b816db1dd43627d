// Global average pool kernel vs the reference op, bit for bit: random maps and channel
// tiles, any core count, and the edges of the arithmetic (halves, the largest n, the int16
// extremes).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "bk/bk.h"
#include "harness.h"
#include "ref/ops.h"

namespace {
using bktest::rnd;

std::vector<int16_t> run_kernel(const std::vector<int16_t>& in, int c, uint32_t n, int cores) {
  std::vector<int16_t> out(size_t(c), 0x5a5a);
  bk_global_avgpool_args_t a;
  std::memset(&a, 0, sizeof a);
  a.in = in.data();
  a.out = out.data();
  a.c = uint16_t(c);
  a.n = n;
  EXPECT_EQ(bk_global_avgpool_check(&a), BK_OK);
  EXPECT_EQ(bk_global_avgpool_buffer_size(&a), 0u);
  bktest::run_team(cores, bk_global_avgpool_q16, &a);
  return out;
}

TEST(GlobalAvgPool, MatchesReference) {
  std::mt19937 rng(131);
  int ran = 0;
  for (int i = 0; i < 300 && !HasFailure(); ++i, ++ran) {
    const at::Shape is{rnd(rng, 1, 40), rnd(rng, 1, 24), rnd(rng, 1, 24)};
    const int cores = 1 + i % 8;
    SCOPED_TRACE(testing::Message() << at::to_string(is) << " cores " << cores);
    // Small ranges make halves and exact multiples frequent.
    const int range = i % 3 == 0 ? 3 : 32767;
    const auto in = bktest::random_vec(rng, size_t(is.elems()), range);
    const auto ref = at::ref::global_avg_pool(in, is);
    const auto out = run_kernel(in, is.c, uint32_t(is.h) * is.w, cores);
    ASSERT_EQ(out, ref);
  }
  std::printf("[ cases    ] global avg pool: %d random cases vs the reference (cores 1..8)\n", ran);
  EXPECT_GE(ran, 300);
}

TEST(GlobalAvgPool, RoundsHalvesUp) {
  // Per channel of in: means 1.5, -1.5, -0.5 and 2.
  const std::vector<int16_t> in = {1, 2, -1, -2, 0, -1, 2, 2};
  EXPECT_EQ(run_kernel({1, 2}, 1, 2, 1), std::vector<int16_t>{2});
  EXPECT_EQ(run_kernel({-1, -2}, 1, 2, 1), std::vector<int16_t>{-1});
  EXPECT_EQ(run_kernel({0, -1, 0, 0}, 1, 4, 1), std::vector<int16_t>{0});
  EXPECT_EQ(run_kernel({0, -1, -1, 0}, 1, 4, 1), std::vector<int16_t>{0});
  EXPECT_EQ(run_kernel({0, -1, -1, -1}, 1, 4, 1), std::vector<int16_t>{-1});
  EXPECT_EQ(at::ref::global_avg_pool(in, at::Shape{4, 1, 2}), (std::vector<int16_t>{2, -1, 0, 2}));
  EXPECT_EQ(run_kernel(in, 4, 2, 3), (std::vector<int16_t>{2, -1, 0, 2}));
}

TEST(GlobalAvgPool, LargestMapAndExtremes) {
  const uint32_t n = BK_GLOBAL_AVGPOOL_MAX_N;
  std::vector<int16_t> in(size_t(n) * 2);
  for (uint32_t i = 0; i < n; ++i) {
    in[i] = INT16_MAX;
    in[n + i] = INT16_MIN;
  }
  const auto out = run_kernel(in, 2, n, 8);
  EXPECT_EQ(out, (std::vector<int16_t>{INT16_MAX, INT16_MIN}));
  EXPECT_EQ(out, at::ref::global_avg_pool(in, at::Shape{2, 256, 256}));
}

TEST(GlobalAvgPool, CheckRejectsBadArguments) {
  int16_t buf[4] = {0};
  bk_global_avgpool_args_t a;
  std::memset(&a, 0, sizeof a);
  EXPECT_EQ(bk_global_avgpool_check(&a), BK_ERR_NULL);
  a.in = a.out = buf;
  a.c = 1;
  a.n = 4;
  EXPECT_EQ(bk_global_avgpool_check(&a), BK_OK);
  a.n = 0;
  EXPECT_EQ(bk_global_avgpool_check(&a), BK_ERR_SHAPE);
  a.n = BK_GLOBAL_AVGPOOL_MAX_N + 1;
  EXPECT_EQ(bk_global_avgpool_check(&a), BK_ERR_SHAPE);
  a.n = 4;
  a.c = 0;
  EXPECT_EQ(bk_global_avgpool_check(&a), BK_ERR_SHAPE);
}

}  // namespace
