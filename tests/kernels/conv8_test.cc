// int8 convolution kernel vs the plain reference (ref8.h): each case is a random layer
// (kh x kw, strides, asymmetric padding, int8 or uint8 input, depthwise or not, fused
// max-pool) and a random tile of it with the padding of the borders it touches, run on
// 1..8 cores in both schemes, input channels in one or several calls, packed or unpacked
// weights; the tile's output must equal the crop of the reference output, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "bk/bk8.h"
#include "harness.h"
#include "ref8.h"

namespace {

using ref8::rnd;

struct Range {
  int lo, hi;
};

void input_range(Range out, int k, int s, int pad_lo, int size, Range* in, int* plo, int* phi) {
  const int a = out.lo * s - pad_lo, b = (out.hi - 1) * s - pad_lo + k;
  *plo = std::max(0, -a);
  *phi = std::max(0, b - size);
  *in = Range{std::max(0, a), std::min(size, b)};
}

struct Case {
  ref8::Conv c;
  bool in_unsigned;
  int pk, ps;
  int cores, scheme, nb_cores;
  bool packed;
  bool pool_split = false;  // with pooling: input channels in 2..4 calls
};

struct Coverage {
  int cases = 0, feature = 0, pooled = 0, split = 0, one_pixel = 0, padded = 0, packed = 0;
  int uns = 0, dw = 0, dw_mult = 0, cin1 = 0, slow_n = 0, by_cores[9] = {0};
  long outputs = 0, inside = 0;  // compared outputs, and those strictly inside the clamp
  void print(const char* what) const {
    std::printf(
        "[ cases    ] %s: %d random cases vs the reference (feature %d, spatial %d; fused pool "
        "%d; K_in split %d; 1-pixel tiles %d; border padding %d; packed %d; uint8 input %d; "
        "depthwise %d (channel multiplier > 1: %d); one input channel %d; a shift below 33 %d; "
        "cores "
        "1..8:",
        what, cases, feature, cases - feature, pooled, split, one_pixel, padded, packed, uns, dw,
        dw_mult, cin1, slow_n);
    for (int n = 1; n <= 8; ++n) std::printf(" %d", by_cores[n]);
    std::printf("; %ld outputs, %ld strictly inside the clamp)\n", outputs, inside);
  }
};

void run_case(std::mt19937& rng, const Case& k, Coverage* cov) {
  const ref8::Conv& c = k.c;
  SCOPED_TRACE(testing::Message() << "cin " << c.cin << " cout " << c.cout << " map " << c.h << "x"
                                  << c.w << " k " << c.kh << "x" << c.kw << " s " << c.sh << "x"
                                  << c.sw << " pad " << c.pt << "," << c.pb << "," << c.pl << ","
                                  << c.pr << " dw " << c.depthwise << " u8 " << k.in_unsigned
                                  << " pool " << k.pk << "/" << k.ps << " cores " << k.cores
                                  << " scheme " << k.scheme);
  std::vector<int> x(size_t(c.cin) * c.h * c.w);
  for (auto& v : x) v = k.in_unsigned ? rnd(rng, 0, 255) : rnd(rng, -128, 127);
  const int wc = c.depthwise ? 1 : c.cin;
  std::vector<int8_t> w(size_t(c.cout) * wc * c.kh * c.kw);
  for (auto& v : w) v = int8_t(rnd(rng, -127, 127));
  std::vector<int32_t> bias(size_t(c.cout));
  const int brange = rnd(rng, 0, 4) == 0 ? 1 << 30 : 1 << rnd(rng, 0, 16);
  for (auto& v : bias) v = rnd(rng, -brange, brange);
  const auto sums = ref8::conv_sums(c, x, w, bias);
  int64_t amax = 1;
  for (int32_t s : sums) amax = std::max<int64_t>(amax, std::llabs(s));
  const int typical_n = int(std::ceil(std::log2(double(amax) + 1))) + 24;
  std::vector<int32_t> m(size_t(c.cout));
  std::vector<uint8_t> n(size_t(c.cout));
  for (int co = 0; co < c.cout; ++co)
    ref8::random_mn(rng, &m[size_t(co)], &n[size_t(co)], typical_n);
  int lo, hi;
  ref8::random_clamp(rng, &lo, &hi);
  const int oh = c.oh(), ow = c.ow();
  std::vector<int> ref(sums.size());
  for (int co = 0; co < c.cout; ++co)
    for (int i = 0; i < oh * ow; ++i) {
      const size_t j = size_t(co) * oh * ow + size_t(i);
      ref[j] = ref8::requant(int64_t(sums[j]) * m[size_t(co)], n[size_t(co)], lo, hi);
    }
  int fh = oh, fw = ow;
  if (k.pk) ref = ref8::max_pool(ref, c.cout, oh, ow, k.pk, k.ps, &fh, &fw);

  // A third of the tiles are whole maps (long runs of 4x4 steps), the others random boxes.
  const bool whole = rnd(rng, 0, 2) == 0;
  const int r0 = whole ? 0 : rnd(rng, 0, fh - 1), r1 = whole ? fh : rnd(rng, r0 + 1, fh);
  const int q0 = whole ? 0 : rnd(rng, 0, fw - 1), q1 = whole ? fw : rnd(rng, q0 + 1, fw);
  // Depthwise tiles hold whole groups of the channel multiplier m.
  const int dm = c.depthwise ? c.cout / c.cin : 1;
  const int g0 = whole ? 0 : rnd(rng, 0, c.cout / dm - 1);
  const int g1 = whole ? c.cout / dm : rnd(rng, g0 + 1, c.cout / dm);
  const int co0 = dm * g0, co1 = dm * g1;
  Range cr{r0, r1}, cq{q0, q1};
  if (k.pk) {
    cr = Range{r0 * k.ps, (r1 - 1) * k.ps + k.pk};
    cq = Range{q0 * k.ps, (q1 - 1) * k.ps + k.pk};
  }
  Range ir, iq;
  int pt, pb, pl, pr;
  input_range(cr, c.kh, c.sh, c.pt, c.h, &ir, &pt, &pb);
  input_range(cq, c.kw, c.sw, c.pl, c.w, &iq, &pl, &pr);
  const int th = ir.hi - ir.lo, tw = iq.hi - iq.lo, tco = co1 - co0;
  // Depthwise tiles take the same input channels as their outputs.
  const int tci0 = c.depthwise ? g0 : 0, tcin = c.depthwise ? g1 - g0 : c.cin;

  std::vector<int> cuts{0, tcin};
  if ((!k.pk || k.pool_split) && !c.depthwise && c.cin > 1) {
    const int nc = rnd(rng, k.pool_split ? 1 : 0, std::min(k.pool_split ? 3 : 2, c.cin - 1));
    for (int i = 0; i < nc; ++i) cuts.push_back(rnd(rng, 1, c.cin - 1));
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  }
  const int toh = cr.hi - cr.lo, tow = cq.hi - cq.lo, fth = r1 - r0, ftw = q1 - q0;
  ++cov->cases;
  cov->feature += k.scheme == BK_SCHEME_FEATURE;
  cov->pooled += k.pk > 0;
  cov->split += cuts.size() > 2;
  cov->one_pixel += fth == 1 && ftw == 1;
  cov->padded += pt + pb + pl + pr > 0;
  cov->packed += k.packed;
  cov->uns += k.in_unsigned;
  cov->dw += c.depthwise;
  cov->dw_mult += c.depthwise && c.cout > c.cin;
  cov->cin1 += c.cin == 1;
  cov->slow_n += std::any_of(n.begin() + co0, n.begin() + co1, [](uint8_t v) { return v < 33; });
  ++cov->by_cores[k.cores];

  std::vector<uint8_t> out(size_t(tco) * fth * ftw, 0x5a);
  std::vector<int32_t> acc(size_t(tco) * toh * tow, 0x5a5a5a5a);
  for (size_t ck = 0; ck + 1 < cuts.size(); ++ck) {
    const int ci0 = cuts[ck], cin = cuts[ck + 1] - ci0;
    std::vector<uint8_t> tin(size_t(cin) * th * tw);
    for (int ci = 0; ci < cin; ++ci)
      for (int y = 0; y < th; ++y)
        for (int xx = 0; xx < tw; ++xx)
          tin[(size_t(ci) * th + y) * tw + xx] =
              uint8_t(x[(size_t(tci0 + ci0 + ci) * c.h + ir.lo + y) * c.w + iq.lo + xx]);
    const int twc = c.depthwise ? 1 : cin;
    std::vector<int8_t> tw8(size_t(tco) * twc * c.kh * c.kw);
    for (int co = 0; co < tco; ++co)
      for (int j = 0; j < twc; ++j)
        std::memcpy(&tw8[(size_t(co) * twc + j) * c.kh * c.kw],
                    &w[((size_t(co0 + co) * wc + (c.depthwise ? 0 : ci0 + j)) * c.kh) * c.kw],
                    size_t(c.kh) * c.kw);
    bk8_conv_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = tin.data();
    a.w = tw8.data();
    a.bias = bias.data() + co0;
    a.q.m = m.data() + co0;
    a.q.n = n.data() + co0;
    a.q.lo = int16_t(lo);
    a.q.hi = int16_t(hi);
    a.out = out.data();
    a.cin = uint16_t(cin);
    a.in_h = uint16_t(th);
    a.in_w = uint16_t(tw);
    a.cout = uint16_t(tco);
    a.out_h = uint16_t(toh);
    a.out_w = uint16_t(tow);
    a.kh = uint8_t(c.kh);
    a.kw = uint8_t(c.kw);
    a.stride_h = uint8_t(c.sh);
    a.stride_w = uint8_t(c.sw);
    a.pad_top = uint8_t(pt);
    a.pad_bottom = uint8_t(pb);
    a.pad_left = uint8_t(pl);
    a.pad_right = uint8_t(pr);
    a.in_unsigned = k.in_unsigned;
    a.depthwise = c.depthwise;
    a.scheme = uint8_t(k.scheme);
    a.first = ck == 0;
    a.last = ck + 2 == cuts.size();
    a.pool_k = uint8_t(k.pk);
    a.pool_stride = uint8_t(k.ps);
    a.nb_cores = uint8_t(k.nb_cores);
    a.acc = (a.first && a.last) ? nullptr : acc.data();
    std::vector<uint32_t> packed;
    if (k.packed) {
      packed.resize((bk8_conv_packed_weights_size(&a) + 3) / 4);
      ASSERT_EQ(bk8_conv_pack_weights(&a, tw8.data(), reinterpret_cast<int8_t*>(packed.data())),
                BK_OK);
      a.w = reinterpret_cast<const int8_t*>(packed.data());
      a.w_packed = 1;
    }
    std::vector<uint32_t> scratch(bk8_conv_buffer_size(&a) / 4 + 1);
    a.scratch = bk8_conv_buffer_size(&a) ? scratch.data() : nullptr;
    ASSERT_EQ(bk8_conv_check(&a), BK_OK);
    ASSERT_LE(bk8_conv_acc_size(&a), acc.size() * sizeof(int32_t));
    bktest::run_team(k.cores, bk8_conv, &a);
  }
  int bad = 0;
  for (int co = 0; co < tco && bad < 5; ++co)
    for (int y = 0; y < fth && bad < 5; ++y)
      for (int xx = 0; xx < ftw && bad < 5; ++xx) {
        const int e = ref[(size_t(co0 + co) * fh + r0 + y) * fw + q0 + xx];
        const uint8_t g = out[(size_t(co) * fth + y) * ftw + xx];
        const int gv = lo < 0 ? int(int8_t(g)) : int(g);
        ++cov->outputs;
        cov->inside += e > lo && e < hi;
        if (e != gv) {
          ++bad;
          ADD_FAILURE() << "co " << co << " y " << y << " x " << xx << ": expected " << e << " got "
                        << gv << " (tile rows " << r0 << ".." << r1 << " cols " << q0 << ".." << q1
                        << " co " << co0 << ".." << co1 << ", " << cuts.size() - 1
                        << " cin chunks; m " << m[size_t(co0 + co)] << " n "
                        << int(n[size_t(co0 + co)]) << ")";
        }
      }
}

// kind 0: any; 1: kernel 1, 3 or 5 square; 2: one input channel (first layer); 3: depthwise.
Case random_case(std::mt19937& rng, int i, int kind) {
  Case k;
  ref8::Conv& c = k.c;
  const int ks[] = {1, 3, 5};
  if (kind == 0) {
    c.kh = rnd(rng, 1, 7);
    c.kw = rnd(rng, 0, 2) ? c.kh : rnd(rng, 1, 7);
  } else {
    c.kh = c.kw = kind == 1   ? ks[i % 3]
                  : kind == 2 ? (rnd(rng, 0, 2) ? 5 : rnd(rng, 1, 7))
                              : (rnd(rng, 0, 3) ? 3 : rnd(rng, 1, 5));
  }
  c.sh = rnd(rng, 0, 4) == 0 ? 3 : rnd(rng, 1, 2);
  c.sw = rnd(rng, 0, 3) == 0 ? rnd(rng, 1, 3) : c.sh;
  if (kind == 2 && rnd(rng, 0, 1)) c.sh = c.sw = 2;
  auto pad = [&](int kk) { return rnd(rng, 0, 2) ? (kk - 1) / 2 : rnd(rng, 0, kk - 1); };
  c.pt = pad(c.kh), c.pb = rnd(rng, 0, 1) ? c.pt : pad(c.kh);
  c.pl = pad(c.kw), c.pr = rnd(rng, 0, 1) ? c.pl : pad(c.kw);
  c.depthwise = kind == 3;
  c.cin = kind == 2 ? 1 : rnd(rng, 1, 11);
  c.cout = c.depthwise ? c.cin * (rnd(rng, 0, 3) ? 1 : rnd(rng, 2, 3)) : rnd(rng, 1, 11);
  const int loh = std::max(1, c.kh - c.pt - c.pb), low = std::max(1, c.kw - c.pl - c.pr);
  c.h = rnd(rng, loh, loh + (kind == 2 ? 16 : 11));
  c.w = rnd(rng, low, low + (kind == 2 ? 45 : 13));
  k.in_unsigned = kind == 2 ? rnd(rng, 0, 3) != 0 : rnd(rng, 0, 1);
  k.pk = k.ps = 0;
  if (rnd(rng, 0, kind == 2 ? 1 : 3) == 0 && c.oh() >= 3 && c.ow() >= 3) {
    k.pk = rnd(rng, 0, 2) ? 2 : 3;
    k.ps = rnd(rng, 0, 2) ? 2 : rnd(rng, 1, 3);
  }
  k.cores = 1 + i % 8;
  k.scheme = (i / 8) % 2;
  k.nb_cores = rnd(rng, 0, 2) ? k.cores : 8;
  k.packed = rnd(rng, 0, 1);
  return k;
}

// kind 4: fused max-pool with the input channels in 2..4 calls (the sums in acc, pooled by
// the last call), several input channels.
Case pool_split_case(std::mt19937& rng, int i) {
  Case k = random_case(rng, i, 1);
  ref8::Conv& c = k.c;
  c.cin = rnd(rng, 2, 13);
  k.pk = rnd(rng, 0, 2) ? 2 : 3;
  k.ps = rnd(rng, 0, 2) ? 2 : rnd(rng, 1, 3);
  // Conv outputs of at least pool_k rows and columns.
  while (c.oh() < k.pk) ++c.h;
  while (c.ow() < k.pk) ++c.w;
  k.pool_split = true;
  return k;
}

void run_family(int kind, unsigned seed, const char* what, int count) {
  std::mt19937 rng(seed);
  Coverage cov;
  for (int i = 0; i < count; ++i) {
    run_case(rng, kind == 4 ? pool_split_case(rng, i) : random_case(rng, i, kind), &cov);
    if (testing::Test::HasFailure()) break;
  }
  cov.print(what);
  if (kind == 4) {
    EXPECT_EQ(cov.pooled, cov.cases);
    EXPECT_EQ(cov.split, cov.cases);
    EXPECT_GT(cov.one_pixel, 0);
    for (int n = 1; n <= 8; ++n) EXPECT_GT(cov.by_cores[n], 0) << n << " cores";
  }
  EXPECT_GE(cov.cases, 200);
  // The multipliers put many results inside the clamp: a wrong sum shows.
  EXPECT_GE(cov.inside * 3, cov.outputs);
}

TEST(Conv8Kernel, AnyKernelMatchesReference) {
  run_family(0, 801, "conv8 any kh x kw", 260);
}
TEST(Conv8Kernel, Kernels135MatchReference) {
  run_family(1, 802, "conv8 1x1 / 3x3 / 5x5", 260);
}
TEST(Conv8Kernel, OneInputChannelMatchesReference) {
  run_family(2, 803, "conv8 one input channel", 260);
}
TEST(Conv8Kernel, DepthwiseMatchesReference) {
  run_family(3, 804, "conv8 depthwise", 240);
}

TEST(Conv8Kernel, PooledKinSplitMatchesReference) {
  run_family(4, 805, "conv8 + pool, K_in split", 260);
}

TEST(Conv8Kernel, ChecksArguments) {
  int8_t w[9] = {0};
  uint8_t in[16] = {0}, out[16];
  int32_t m[1] = {1 << 30};
  uint8_t n[1] = {40};
  bk8_conv_args_t a;
  std::memset(&a, 0, sizeof a);
  a.in = in, a.w = w, a.out = out, a.q.m = m, a.q.n = n, a.q.lo = -128, a.q.hi = 127;
  a.cin = a.cout = 1, a.in_h = a.in_w = 4, a.out_h = a.out_w = 2;
  a.kh = a.kw = 3, a.stride_h = a.stride_w = 1, a.first = a.last = 1;
  std::vector<uint32_t> scratch(bk8_conv_buffer_size(&a) / 4 + 1);
  a.scratch = scratch.data();
  EXPECT_EQ(bk8_conv_check(&a), BK_OK);
  a.q.hi = 200;  // int8 low bound with a uint8 high bound
  EXPECT_EQ(bk8_conv_check(&a), BK_ERR_PARAM);
  a.q.hi = 127, n[0] = 63;
  EXPECT_EQ(bk8_conv_check(&a), BK_ERR_PARAM);
  n[0] = 40, a.out_h = 3;
  EXPECT_EQ(bk8_conv_check(&a), BK_ERR_SHAPE);
  a.out_h = 2, a.pad_left = 3;
  EXPECT_EQ(bk8_conv_check(&a), BK_ERR_PARAM);
  a.pad_left = 0, a.scratch = nullptr;
  EXPECT_EQ(bk8_conv_check(&a), BK_ERR_SCRATCH);
  a.scratch = scratch.data(), a.first = 0;
  EXPECT_EQ(bk8_conv_check(&a), BK_ERR_NULL);  // a K_in split needs acc
  EXPECT_EQ(bk8_conv_acc_size(&a), 4u * 2 * 2);
  a.first = 1, a.cin = 60000, a.in_w = 60000, a.in_h = 60000;  // a scratch no L1 could hold
  EXPECT_EQ(bk8_conv_check(&a), BK_ERR_SHAPE);
}

}  // namespace
