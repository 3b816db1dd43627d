// int8 pooling kernels vs the plain reference: max and average pooling (any kh x kw window,
// stride, padding of the tile's borders, ceil_mode, count_include_pad, int8 and uint8) and the
// global average pool, on 1..8 cores in both schemes.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "bk/bk8.h"
#include "harness.h"
#include "ref8.h"

namespace {

using ref8::rnd;

TEST(Pool8Kernel, MaxAndAverageMatchReference) {
  std::mt19937 rng(811);
  int cases = 0, avg = 0, padded = 0, ceiled = 0, non_square = 0, uns = 0, by_cores[9] = {0};
  for (int i = 0; i < 300 && !testing::Test::HasFailure(); ++i) {
    // Square windows of one stride in half the cases, else any kh x kw and strides.
    const int kh = rnd(rng, 1, 4), sh = rnd(rng, 1, 3), c = rnd(rng, 1, 6);
    const bool sq = rnd(rng, 0, 1);
    const int kw = sq ? kh : rnd(rng, 1, 4), sw = sq ? sh : rnd(rng, 1, 3);
    const int pt = rnd(rng, 0, kh - 1), pb = rnd(rng, 0, kh - 1), pl = rnd(rng, 0, kw - 1),
              pr = rnd(rng, 0, kw - 1);
    const int h = rnd(rng, std::max(1, kh - pt - pb), 12),
              w = rnd(rng, std::max(1, kw - pl - pr), 13);
    // ceil_mode: one more window where the last one hangs over, if it starts in the map.
    const bool ceil = rnd(rng, 0, 2) == 0;
    auto dim = [&](int n, int k, int s, int p0, int p1, bool up) {
      int o = up ? (n + p0 + p1 - k + s - 1) / s + 1 : (n + p0 + p1 - k) / s + 1;
      if (up && (o - 1) * s >= n + p0) --o;
      return o;
    };
    const int oh = dim(h, kh, sh, pt, pb, ceil), ow = dim(w, kw, sw, pl, pr, ceil);
    const bool is_avg = i % 2, u = rnd(rng, 0, 1), cip = rnd(rng, 0, 1);
    const int cores = 1 + i % 8;
    int lo, hi;
    ref8::random_clamp(rng, &lo, &hi);
    std::vector<uint8_t> in(static_cast<size_t>(c) * h * w);
    for (auto& v : in) v = uint8_t(rnd(rng, 0, 255));
    std::vector<int32_t> m(size_t(kh * kw + 1));
    std::vector<uint8_t> n(size_t(kh * kw + 1));
    for (int j = 1; j <= kh * kw; ++j) ref8::random_mn(rng, &m[size_t(j)], &n[size_t(j)], 33);
    std::vector<uint8_t> out(static_cast<size_t>(c) * oh * ow, 0x5a);
    bk8_pool_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = in.data(), a.out = out.data(), a.c = uint16_t(c), a.in_h = uint16_t(h);
    a.in_w = uint16_t(w), a.out_h = uint16_t(oh), a.out_w = uint16_t(ow), a.kh = uint8_t(kh);
    a.kw = uint8_t(kw), a.sh = uint8_t(sh), a.sw = uint8_t(sw);
    a.pad_top = uint8_t(pt), a.pad_bottom = uint8_t(pb);
    a.pad_left = uint8_t(pl), a.pad_right = uint8_t(pr);
    a.kind = is_avg ? BK8_POOL_AVG : BK8_POOL_MAX, a.count_include_pad = cip;
    a.in_unsigned = u, a.scheme = uint8_t((i / 8) % 2);
    a.q.m = m.data(), a.q.n = n.data(), a.q.lo = int16_t(lo), a.q.hi = int16_t(hi);
    ASSERT_EQ(bk8_pool_check(&a), BK_OK);
    bktest::run_team(cores, bk8_pool, &a);
    ++cases, avg += is_avg, padded += pt + pb + pl + pr > 0, uns += u, ++by_cores[cores];
    ceiled += ceil && (oh != dim(h, kh, sh, pt, pb, false) || ow != dim(w, kw, sw, pl, pr, false));
    non_square += kh != kw || sh != sw;
    for (int ch = 0; ch < c; ++ch)
      for (int y = 0; y < oh; ++y)
        for (int x = 0; x < ow; ++x) {
          int mx = -1000, sum = 0, taps = 0, padded_taps = 0;
          for (int ky = 0; ky < kh; ++ky)
            for (int kx = 0; kx < kw; ++kx) {
              const int iy = y * sh - pt + ky, ix = x * sw - pl + kx;
              padded_taps += iy >= -pt && iy < h + pb && ix >= -pl && ix < w + pr;
              if (iy < 0 || iy >= h || ix < 0 || ix >= w) continue;
              const uint8_t b = in[(static_cast<size_t>(ch) * h + iy) * w + ix];
              const int v = u ? int(b) : int(int8_t(b));
              mx = std::max(mx, v), sum += v, ++taps;
            }
          const int cnt = cip ? padded_taps : taps;
          const int e = is_avg
                            ? ref8::requant(int64_t(sum) * m[size_t(cnt)], n[size_t(cnt)], lo, hi)
                            : std::clamp(mx, lo, hi);
          const uint8_t g = out[(static_cast<size_t>(ch) * oh + y) * ow + x];
          ASSERT_EQ(e, lo < 0 ? int(int8_t(g)) : int(g))
              << "case " << i << " k " << kh << "x" << kw << " s " << sh << "x" << sw << " avg "
              << is_avg << " c " << ch << " y " << y << " x " << x;
        }
  }
  std::printf(
      "[ cases    ] pool8: %d random cases vs the reference (average %d, max %d; border "
      "padding %d; a ceil_mode window over the border %d; non-square %d; uint8 input %d; cores "
      "1..8:",
      cases, avg, cases - avg, padded, ceiled, non_square, uns);
  for (int j = 1; j <= 8; ++j) std::printf(" %d", by_cores[j]);
  std::printf(")\n");
  EXPECT_GE(cases, 200);
  EXPECT_GE(ceiled, 20);
  EXPECT_GE(non_square, 50);
}

TEST(Pool8Kernel, GlobalAverageMatchesReference) {
  std::mt19937 rng(812);
  int cases = 0;
  for (int i = 0; i < 220 && !testing::Test::HasFailure(); ++i) {
    const int c = rnd(rng, 1, 9), n = rnd(rng, 0, 3) ? rnd(rng, 1, 60) : rnd(rng, 1, 3000);
    const bool u = rnd(rng, 0, 1);
    int lo, hi;
    ref8::random_clamp(rng, &lo, &hi);
    int32_t m;
    uint8_t sh;
    ref8::random_mn(rng, &m, &sh, 38);
    std::vector<uint8_t> in(static_cast<size_t>(c) * n), out(static_cast<size_t>(c), 0x5a);
    for (auto& v : in) v = uint8_t(rnd(rng, 0, 255));
    bk8_global_avgpool_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = in.data(), a.out = out.data(), a.c = uint16_t(c), a.n = uint32_t(n), a.in_unsigned = u;
    a.m = m, a.sh = sh, a.lo = int16_t(lo), a.hi = int16_t(hi);
    ASSERT_EQ(bk8_global_avgpool_check(&a), BK_OK);
    bktest::run_team(1 + i % 8, bk8_global_avgpool, &a);
    ++cases;
    for (int ch = 0; ch < c; ++ch) {
      int64_t sum = 0;
      for (int j = 0; j < n; ++j) {
        const uint8_t b = in[size_t(ch) * n + j];
        sum += u ? int(b) : int(int8_t(b));
      }
      const int e = ref8::requant(sum * m, sh, lo, hi);
      ASSERT_EQ(e, lo < 0 ? int(int8_t(out[size_t(ch)])) : int(out[size_t(ch)])) << "case " << i;
    }
  }
  std::printf("[ cases    ] global_avgpool8: %d random cases vs the reference\n", cases);
  EXPECT_GE(cases, 200);
}

}  // namespace
