// Max-pool kernel vs the reference op on random tiles (a tile of pooled rows reads its own
// input rows, no padding), any core count, both schemes, with and without ReLU.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "bk/bk.h"
#include "harness.h"
#include "ref/ops.h"

namespace {
using bktest::rnd;

TEST(MaxPool, MatchesReference) {
  std::mt19937 rng(99);
  int ran = 0;
  for (int i = 0; i < 300 && !HasFailure(); ++i, ++ran) {
    const int k = rnd(rng, 0, 2) ? rnd(rng, 2, 3) : rnd(rng, 1, 5);
    const int s = rnd(rng, 0, 2) ? 2 : rnd(rng, 1, 4);
    const at::Shape is{rnd(rng, 1, 9), rnd(rng, k, k + 13), rnd(rng, k, k + 13)};
    const bool relu = rnd(rng, 0, 1);
    const int cores = 1 + i % 8, scheme = (i / 8) % 2;
    SCOPED_TRACE(testing::Message()
                 << "k " << k << " s " << s << " " << at::to_string(is) << " relu " << relu
                 << " cores " << cores << " scheme " << scheme);
    auto in = bktest::random_vec(rng, size_t(is.elems()), 32767);
    at::Shape os;
    auto ref = at::ref::max_pool(in, is, k, s, &os);
    if (relu) ref = at::ref::relu(ref);
    // Tile: pooled rows [r0, r1), all channels from c0, full width.
    const int r0 = rnd(rng, 0, os.h - 1), r1 = rnd(rng, r0 + 1, os.h);
    const int c0 = rnd(rng, 0, is.c - 1), tc = is.c - c0;
    const int ir0 = r0 * s, th = (r1 - 1) * s + k - ir0;
    std::vector<int16_t> tin(size_t(tc) * th * is.w);
    for (int c = 0; c < tc; ++c)
      std::memcpy(&tin[size_t(c) * th * is.w], &in[(size_t(c0 + c) * is.h + ir0) * is.w],
                  sizeof(int16_t) * size_t(th) * is.w);
    std::vector<int16_t> out(size_t(tc) * (r1 - r0) * os.w, 0x5a5a);
    bk_maxpool_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = tin.data();
    a.out = out.data();
    a.c = uint16_t(tc);
    a.in_h = uint16_t(th);
    a.in_w = uint16_t(is.w);
    a.out_h = uint16_t(r1 - r0);
    a.out_w = uint16_t(os.w);
    a.k = uint8_t(k);
    a.stride = uint8_t(s);
    a.relu = relu;
    a.scheme = uint8_t(scheme);
    ASSERT_EQ(bk_maxpool_check(&a), BK_OK);
    bktest::run_team(cores, bk_maxpool_q16, &a);
    for (int c = 0; c < tc; ++c)
      for (int y = 0; y < r1 - r0; ++y)
        for (int x = 0; x < os.w; ++x)
          ASSERT_EQ(out[(size_t(c) * (r1 - r0) + y) * os.w + x],
                    ref[(size_t(c0 + c) * os.h + r0 + y) * os.w + x])
              << "c " << c << " y " << y << " x " << x;
  }
  std::printf("[ cases    ] max-pool: %d random cases vs the reference (cores 1..8)\n", ran);
  EXPECT_GE(ran, 200);
}

TEST(MaxPool, CheckRejectsBadArguments) {
  int16_t buf[16] = {0};
  bk_maxpool_args_t a;
  std::memset(&a, 0, sizeof a);
  a.in = a.out = buf;
  a.c = 1;
  a.in_h = a.in_w = 4;
  a.out_h = a.out_w = 2;
  a.k = a.stride = 2;
  EXPECT_EQ(bk_maxpool_check(&a), BK_OK);
  a.out_h = 3;
  EXPECT_EQ(bk_maxpool_check(&a), BK_ERR_SHAPE);
  a.out_h = 2;
  a.stride = 0;
  EXPECT_EQ(bk_maxpool_check(&a), BK_ERR_PARAM);
}
}  // namespace
