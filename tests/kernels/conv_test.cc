// Convolution kernel vs the reference op: each case is a random layer and a random tile of
// it (border or inner, with the padding of the sides it touches), run on 1..8 cores in
// both schemes and modes, with input channels fed in one or several calls; the tile's
// expected output is the crop of the reference output of the whole layer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "bk/bk.h"
#include "harness.h"
#include "ref/ops.h"

namespace {

using bktest::rnd;

struct Range {
  int lo, hi;  // [lo, hi)
};

// Input rows (or cols) a range of conv outputs reads, clipped to the map, and the virtual
// padding beyond the clip on each side.
void input_range(Range out, int k, int s, int pad, int size, Range* in, int* pad_lo, int* pad_hi) {
  const int a = out.lo * s - pad, b = (out.hi - 1) * s - pad + k;
  *pad_lo = std::max(0, -a);
  *pad_hi = std::max(0, b - size);
  *in = Range{std::max(0, a), std::min(size, b)};
}

struct Case {
  int cin, cout, h, w, k, s, pad, shift;
  at::Mode mode;
  bool relu;
  int pk, ps;  // 0: no pooling
  int cores;
  int scheme;
  int nb_cores;             // what the scratch is sized for (>= cores)
  bool packed;              // weights packed by bk_conv_pack_weights()
  bool pool_split = false;  // with pooling: input channels in 2..4 calls
};

// What the random cases covered, printed by each test so that the counts can be checked.
struct Coverage {
  int cases = 0, int32 = 0, feature = 0, pooled = 0, split = 0, one_pixel = 0, padded = 0;
  int packed = 0, by_cores[9] = {0}, by_path[5] = {0};
  void print(const char* what) const {
    std::printf(
        "[ cases    ] %s: %d random cases vs the reference (int32 %d, per_input_channel %d;"
        " feature %d, spatial %d; fused pool %d; K_in split %d; 1-pixel tiles %d; border"
        " padding %d; packed weights %d; cores 1..8:",
        what, cases, int32, cases - int32, feature, cases - feature, pooled, split, one_pixel,
        padded, packed);
    for (int n = 1; n <= 8; ++n) std::printf(" %d", by_cores[n]);
    std::printf(")\n");
  }
};

// Runs one random case; returns false (after recording failures) on a mismatch.
void run_case(std::mt19937& rng, const Case& c, Coverage* cov = nullptr) {
  SCOPED_TRACE(testing::Message() << "cin " << c.cin << " cout " << c.cout << " map " << c.h << "x"
                                  << c.w << " k " << c.k << " s " << c.s << " pad " << c.pad
                                  << " shift " << c.shift << " mode " << at::to_string(c.mode)
                                  << " relu " << c.relu << " pool " << c.pk << "/" << c.ps
                                  << " cores " << c.cores << " scheme " << c.scheme);
  const int range = rnd(rng, 0, 3) == 0 ? 32767 : rnd(rng, 1, 600);
  const at::Shape is{c.cin, c.h, c.w};
  auto in = bktest::random_vec(rng, size_t(is.elems()), range);
  auto w = bktest::random_vec(rng, size_t(c.cout) * c.cin * c.k * c.k, range);
  auto bias = bktest::random_vec(rng, size_t(c.cout), range);
  at::ref::ConvParams p;
  p.k = c.k;
  p.stride = c.s;
  p.pad = c.pad;
  p.shift = c.shift;
  p.mode = c.mode;
  at::Shape os;
  auto ref = at::ref::conv(in, is, w.data(), bias.data(), c.cout, p, &os);
  if (c.relu) ref = at::ref::relu(ref);
  at::Shape fs = os;
  if (c.pk) ref = at::ref::max_pool(ref, os, c.pk, c.ps, &fs);

  // The tile: a random box of the final output.
  const int r0 = rnd(rng, 0, fs.h - 1), r1 = rnd(rng, r0 + 1, fs.h);
  const int q0 = rnd(rng, 0, fs.w - 1), q1 = rnd(rng, q0 + 1, fs.w);
  const int co0 = rnd(rng, 0, c.cout - 1), co1 = rnd(rng, co0 + 1, c.cout);
  Range cr{r0, r1}, cq{q0, q1};  // conv outputs the tile computes
  if (c.pk) {
    cr = Range{r0 * c.ps, (r1 - 1) * c.ps + c.pk};
    cq = Range{q0 * c.ps, (q1 - 1) * c.ps + c.pk};
  }
  Range ir, iq;
  int pt, pb, pl, pr;
  input_range(cr, c.k, c.s, c.pad, c.h, &ir, &pt, &pb);
  input_range(cq, c.k, c.s, c.pad, c.w, &iq, &pl, &pr);
  const int th = ir.hi - ir.lo, tw = iq.hi - iq.lo, tco = co1 - co0;

  // Input-channel chunks (several calls): without pooling, or with it when asked for.
  std::vector<int> cuts{0, c.cin};
  if (c.pool_split && c.pk && c.cin > 1) {
    int n = rnd(rng, 1, std::min(3, c.cin - 1));
    for (int i = 0; i < n; ++i) cuts.push_back(rnd(rng, 1, c.cin - 1));
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  } else if (!c.pk && c.cin > 1) {
    int n = rnd(rng, 0, std::min(2, c.cin - 1));
    for (int i = 0; i < n; ++i) cuts.push_back(rnd(rng, 1, c.cin - 1));
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  }

  const int oh = cr.hi - cr.lo, ow = cq.hi - cq.lo;
  const int fh = r1 - r0, fw = q1 - q0;
  if (cov) {
    ++cov->cases;
    cov->int32 += c.mode == at::Mode::kInt32;
    cov->feature += c.scheme == BK_SCHEME_FEATURE;
    cov->pooled += c.pk > 0;
    cov->split += cuts.size() > 2;
    cov->one_pixel += fh == 1 && fw == 1;
    cov->padded += pt + pb + pl + pr > 0;
    cov->packed += c.packed;
    ++cov->by_cores[c.cores];
  }
  std::vector<int16_t> out(size_t(tco) * fh * fw, int16_t(0x5a5a));
  std::vector<int32_t> acc(size_t(tco) * oh * ow, 0x5a5a5a5a);
  for (size_t ck = 0; ck + 1 < cuts.size(); ++ck) {
    const int ci0 = cuts[ck], cin = cuts[ck + 1] - ci0;
    std::vector<int16_t> tin(size_t(cin) * th * tw);
    for (int ci = 0; ci < cin; ++ci)
      for (int y = 0; y < th; ++y)
        for (int x = 0; x < tw; ++x)
          tin[(size_t(ci) * th + y) * tw + x] =
              in[(size_t(ci0 + ci) * c.h + ir.lo + y) * c.w + iq.lo + x];
    std::vector<int16_t> tw8(size_t(tco) * cin * c.k * c.k);
    for (int co = 0; co < tco; ++co)
      std::memcpy(&tw8[size_t(co) * cin * c.k * c.k],
                  &w[(size_t(co0 + co) * c.cin + ci0) * c.k * c.k],
                  sizeof(int16_t) * size_t(cin) * c.k * c.k);
    bk_conv_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = tin.data();
    a.w = tw8.data();
    a.bias = bias.data() + co0;
    a.out = out.data();
    a.cin = uint16_t(cin);
    a.in_h = uint16_t(th);
    a.in_w = uint16_t(tw);
    a.cout = uint16_t(tco);
    a.out_h = uint16_t(oh);
    a.out_w = uint16_t(ow);
    a.k = uint8_t(c.k);
    a.stride = uint8_t(c.s);
    a.pad_top = uint8_t(pt);
    a.pad_bottom = uint8_t(pb);
    a.pad_left = uint8_t(pl);
    a.pad_right = uint8_t(pr);
    a.shift = uint8_t(c.shift);
    a.mode = c.mode == at::Mode::kInt32 ? BK_MODE_INT32 : BK_MODE_PER_INPUT_CHANNEL;
    a.scheme = uint8_t(c.scheme);
    a.first = ck == 0;
    a.last = ck + 2 == cuts.size();
    a.relu = c.relu;
    a.pool_k = uint8_t(c.pk);
    a.pool_stride = uint8_t(c.ps);
    a.nb_cores = uint8_t(c.nb_cores);
    a.acc = (a.first && a.last) ? nullptr : acc.data();
    // Half of the calls get weights packed ahead of time, as generated code does.
    std::vector<int16_t> packed;
    if (c.packed) {
      packed.resize(bk_conv_packed_weights_size(&a));
      ASSERT_EQ(bk_conv_pack_weights(&a, tw8.data(), packed.data()), BK_OK);
      a.w = packed.data();
      a.w_packed = 1;
    }
    std::vector<uint8_t> scratch(bk_conv_buffer_size(&a) + 1);
    a.scratch = bk_conv_buffer_size(&a) ? scratch.data() : nullptr;
    ASSERT_EQ(bk_conv_check(&a), BK_OK);
    ASSERT_LE(bk_conv_acc_size(&a), acc.size() * sizeof(int32_t));
    if (cov && ck == 0) ++cov->by_path[bk_conv_path(&a)];
    bktest::run_team(c.cores, bk_conv_q16, &a);
  }
  int bad = 0;
  for (int co = 0; co < tco && bad < 5; ++co)
    for (int y = 0; y < fh && bad < 5; ++y)
      for (int x = 0; x < fw && bad < 5; ++x) {
        int16_t e = ref[(size_t(co0 + co) * fs.h + r0 + y) * fs.w + q0 + x];
        int16_t g = out[(size_t(co) * fh + y) * fw + x];
        if (e != g) {
          ++bad;
          ADD_FAILURE() << "co " << co << " y " << y << " x " << x << ": expected " << e << " got "
                        << g << " (tile rows " << r0 << ".." << r1 << " cols " << q0 << ".." << q1
                        << " co " << co0 << ".." << co1 << ", " << cuts.size() - 1
                        << " cin chunks)";
        }
      }
}

Case random_case(std::mt19937& rng, int i, int k_choice) {
  Case c;
  c.k = k_choice ? k_choice : rnd(rng, 1, 7);
  c.s = rnd(rng, 0, 4) == 0 ? 3 : rnd(rng, 1, 2);
  c.pad = rnd(rng, 0, 2) ? (c.k - 1) / 2 : rnd(rng, 0, c.k - 1);
  const int lo = std::max(1, c.k - 2 * c.pad);
  c.h = rnd(rng, lo, lo + 11);
  c.w = rnd(rng, lo, lo + 11);
  if (rnd(rng, 0, 9) == 0) c.h = lo;  // 1-row outputs
  c.cin = rnd(rng, 1, 9);
  c.cout = rnd(rng, 1, 11);
  c.shift = rnd(rng, 0, 9) == 0 ? rnd(rng, 0, 31) : rnd(rng, 0, 16);
  c.mode = (i & 1) ? at::Mode::kInt32 : at::Mode::kPerInputChannel;
  c.relu = rnd(rng, 0, 1);
  c.pk = c.ps = 0;
  const int oh = (c.h + 2 * c.pad - c.k) / c.s + 1, ow = (c.w + 2 * c.pad - c.k) / c.s + 1;
  if (rnd(rng, 0, 3) == 0) {
    c.pk = rnd(rng, 2, 3);
    c.ps = rnd(rng, 0, 3) ? 2 : rnd(rng, 1, 3);
    if (c.pk > oh || c.pk > ow) c.pk = c.ps = 0;
  }
  c.cores = 1 + i % 8;
  c.scheme = (i / 8) % 2;
  c.nb_cores = rnd(rng, 0, 3) ? c.cores : 8;
  c.packed = rnd(rng, 0, 1);
  return c;
}

class ConvRandom : public testing::TestWithParam<int> {};

TEST_P(ConvRandom, MatchesReference) {
  std::mt19937 rng(1234u + unsigned(GetParam()));
  Coverage cov;
  for (int i = 0; i < 240; ++i) {
    run_case(rng, random_case(rng, i, GetParam()), &cov);
    if (HasFailure()) return;
  }
  const std::string what = GetParam() ? "conv k=" + std::to_string(GetParam()) : "conv k=1..7";
  cov.print(what.c_str());
  EXPECT_GE(cov.cases, 200);
  EXPECT_GT(cov.one_pixel, 0);
  EXPECT_GT(cov.split, 0);
  if (GetParam() != 1) {  // a 1x1 conv has no padding
    EXPECT_GT(cov.padded, 0);
  }
  for (int n = 1; n <= 8; ++n) EXPECT_GT(cov.by_cores[n], 0) << n << " cores";
}

// 0 = any kernel size 1..7; the sizes with specialised paths get their own runs.
INSTANTIATE_TEST_SUITE_P(K, ConvRandom, testing::Values(0, 1, 3, 5));

// One input channel with an even stride: k 3/5/7, stride 2 and 4, odd and even widths, wide
// enough maps for runs of blocks, most cases pooled. 5x5/2 with the 2x2/2 pool is DroNet's
// first layer (conv_c1.c), the others take the kx pairs of conv_hwc.c.
Case random_c1_case(std::mt19937& rng, int i) {
  Case c;
  const bool dronet = rnd(rng, 0, 2) != 0;  // 5x5/2 + pool 2x2/2
  const int ks[] = {5, 3, 7};
  c.k = dronet ? 5 : ks[rnd(rng, 0, 2)];
  c.s = dronet || rnd(rng, 0, 1) ? 2 : 4;
  c.pad = rnd(rng, 0, 2) ? (c.k - 1) / 2 : rnd(rng, 0, c.k - 1);
  const int lo = std::max(1, c.k - 2 * c.pad);
  c.h = rnd(rng, lo, lo + 24);
  c.w = rnd(rng, lo, lo + 48);
  c.cin = 1;
  c.cout = rnd(rng, 1, 12);
  c.shift = rnd(rng, 0, 9) == 0 ? rnd(rng, 0, 31) : rnd(rng, 0, 16);
  c.mode = (i & 1) ? at::Mode::kInt32 : at::Mode::kPerInputChannel;
  c.relu = rnd(rng, 0, 1);
  c.pk = c.ps = 0;
  const int oh = (c.h + 2 * c.pad - c.k) / c.s + 1, ow = (c.w + 2 * c.pad - c.k) / c.s + 1;
  const int pool = rnd(rng, 0, 9);
  if (dronet || pool < 4) {
    c.pk = c.ps = 2;
  } else if (pool < 8) {
    c.pk = rnd(rng, 2, 3);
    c.ps = rnd(rng, 1, 3);
  }
  if (c.pk > oh || c.pk > ow) c.pk = c.ps = 0;
  c.cores = 1 + i % 8;
  c.scheme = (i / 8) % 2;
  c.nb_cores = rnd(rng, 0, 3) ? c.cores : 8;
  c.packed = rnd(rng, 0, 1);
  return c;
}

TEST(Conv, OneInputChannelMatchesReference) {
  std::mt19937 rng(4321u);
  Coverage cov;
  int k5s2p2 = 0, stride4 = 0, odd_w = 0, by_k[8] = {0};
  for (int i = 0; i < 400; ++i) {
    const Case c = random_c1_case(rng, i);
    k5s2p2 += c.k == 5 && c.s == 2 && c.pk == 2 && c.ps == 2;
    stride4 += c.s == 4;
    odd_w += c.w & 1;
    ++by_k[c.k];
    run_case(rng, c, &cov);
    if (HasFailure()) return;
  }
  cov.print("conv cin=1, even stride");
  std::printf(
      "[ cases    ] of which 5x5/2 + pool 2x2/2 (conv_c1.c) %d, stride 4 %d, odd widths %d,"
      " k 3/5/7: %d %d %d\n",
      k5s2p2, stride4, odd_w, by_k[3], by_k[5], by_k[7]);
  EXPECT_GE(cov.cases, 200);
  EXPECT_GT(cov.padded, 0);
  EXPECT_GT(cov.one_pixel, 0);
  EXPECT_GE(k5s2p2, 200);
  EXPECT_GT(stride4, 0);
  EXPECT_GT(by_k[3], 0);
  EXPECT_GT(by_k[7], 0);
  for (int n = 1; n <= 8; ++n) EXPECT_GT(cov.by_cores[n], 0) << n << " cores";
}

TEST(Conv, DroNetShapes) {
  // Tile shapes close to the real layers, one random tile each, 8 and 3 cores.
  std::mt19937 rng(7);
  struct L {
    int cin, cout, h, k, s, pad, shift, pk;
  } ls[] = {{1, 8, 24, 5, 2, 2, 9, 2},
            {16, 8, 12, 3, 2, 1, 14, 0},
            {16, 16, 9, 3, 1, 1, 14, 0},
            {16, 16, 10, 1, 2, 0, 7, 0}};
  int i = 0;
  for (const L& l : ls)
    for (int cores : {8, 3})
      for (int mode = 0; mode < 2; ++mode) {
        Case c{l.cin,    l.cout,  l.h,
               l.h,      l.k,     l.s,
               l.pad,    l.shift, mode ? at::Mode::kInt32 : at::Mode::kPerInputChannel,
               true,     l.pk,    l.pk,
               cores,    i % 2,   cores,
               i % 4 < 2};
        run_case(rng, c);
        ++i;
      }
}

// Fused pooling with the input channels in 2 to 4 calls: the state of the conv tile in acc
// (int32 sums, or the per_input_channel int16 state), pooled by the last call. Every path
// but the one-channel ones: int32 (HWC), per_input_channel 1x1 (P1X1), N 1..15 (CHW2),
// other N (direct).
TEST(Conv, PooledKinSplitMatchesReference) {
  std::mt19937 rng(97531u);
  Coverage cov;
  int mult4 = 0;
  for (int i = 0; i < 320; ++i) {
    Case c;
    c.k = rnd(rng, 0, 3) == 0 ? 1 : rnd(rng, 0, 2) ? 3 : rnd(rng, 2, 5);
    c.s = rnd(rng, 0, 3) == 0 ? 2 : 1;
    c.pad = rnd(rng, 0, 2) ? (c.k - 1) / 2 : rnd(rng, 0, c.k - 1);
    c.pk = rnd(rng, 2, 3);
    c.ps = rnd(rng, 0, 3) ? 2 : rnd(rng, 1, 3);
    // Conv outputs of at least pool_k, so the pooled map has a row and a column.
    const int lo = (c.pk - 1) * c.s + c.k - 2 * c.pad;
    c.h = rnd(rng, std::max(1, lo), std::max(1, lo) + 9);
    c.w = rnd(rng, std::max(1, lo), std::max(1, lo) + 13);
    if (rnd(rng, 0, 9) == 0) c.h = std::max(1, lo);  // one pooled row
    c.cin = rnd(rng, 2, 13);
    c.cout = rnd(rng, 1, 11);
    c.shift = rnd(rng, 0, 7) == 0 ? (rnd(rng, 0, 1) ? 0 : rnd(rng, 16, 31)) : rnd(rng, 1, 15);
    c.mode = (i & 1) ? at::Mode::kInt32 : at::Mode::kPerInputChannel;
    c.relu = rnd(rng, 0, 1);
    c.cores = 1 + i % 8;
    c.scheme = (i / 8) % 2;
    c.nb_cores = rnd(rng, 0, 3) ? c.cores : 8;
    c.packed = rnd(rng, 0, 1);
    c.pool_split = true;
    const int oh = (c.h + 2 * c.pad - c.k) / c.s + 1, ow = (c.w + 2 * c.pad - c.k) / c.s + 1;
    ASSERT_GE(oh, c.pk);
    ASSERT_GE(ow, c.pk);
    mult4 += c.cin % 4 == 0;
    run_case(rng, c, &cov);
    if (HasFailure()) return;
  }
  cov.print("conv + pool, K_in split");
  std::printf(
      "[ cases    ] of which paths direct %d, HWC %d, CHW2 %d, 1x1 %d; input channels a multiple "
      "of 4: %d\n",
      cov.by_path[0], cov.by_path[1], cov.by_path[2], cov.by_path[3], mult4);
  EXPECT_GE(cov.cases, 200);
  EXPECT_EQ(cov.pooled, cov.cases);
  EXPECT_GE(cov.split, 200);
  EXPECT_GT(cov.one_pixel, 0);
  EXPECT_GT(cov.padded, 0);
  for (int p = 0; p < 4; ++p) EXPECT_GT(cov.by_path[p], 0) << "path " << p;
  for (int n = 1; n <= 8; ++n) EXPECT_GT(cov.by_cores[n], 0) << n << " cores";
}

TEST(Conv, CheckRejectsBadArguments) {
  int16_t buf[64] = {0};
  bk_conv_args_t a;
  std::memset(&a, 0, sizeof a);
  a.in = buf;
  a.w = buf;
  a.bias = buf;
  a.out = buf;
  a.cin = a.cout = 1;
  a.in_h = a.in_w = 3;
  a.out_h = a.out_w = 1;
  a.k = 3;
  a.stride = 1;
  a.first = a.last = 1;
  a.nb_cores = 1;
  a.shift = 7;  // N = 0 takes the direct path, which needs no scratch
  EXPECT_EQ(bk_conv_check(&a), BK_ERR_SCRATCH);  // the SIMD paths re-lay the tile out
  alignas(4) static uint8_t scratch[4096];
  ASSERT_LE(bk_conv_buffer_size(&a), sizeof scratch);
  a.scratch = scratch + 2;
  EXPECT_EQ(bk_conv_check(&a), BK_ERR_SCRATCH);  // not word-aligned
  a.scratch = scratch;
  EXPECT_EQ(bk_conv_check(&a), BK_OK);
  bk_conv_args_t b = a;
  b.out_h = 2;
  EXPECT_EQ(bk_conv_check(&b), BK_ERR_SHAPE);
  b = a;
  b.k = 0;
  EXPECT_EQ(bk_conv_check(&b), BK_ERR_PARAM);
  b = a;
  b.pad_left = 3;
  EXPECT_EQ(bk_conv_check(&b), BK_ERR_PARAM);
  b = a;
  b.in = nullptr;
  EXPECT_EQ(bk_conv_check(&b), BK_ERR_NULL);
  b = a;
  b.mode = BK_MODE_INT32;
  b.last = 0;
  EXPECT_EQ(bk_conv_check(&b), BK_ERR_NULL);
  b = a;
  b.pool_k = 2;
  b.pool_stride = 2;
  EXPECT_EQ(bk_conv_check(&b), BK_ERR_SHAPE);  // 1x1 output cannot be pooled 2x2
  b = a;
  b.shift = 32;
  EXPECT_EQ(bk_conv_check(&b), BK_ERR_PARAM);
  // Pooling over a K_in split keeps the conv tile's state in acc, in both modes.
  b = a;
  b.in_h = b.in_w = 4;
  b.out_h = b.out_w = 2;
  b.pool_k = b.pool_stride = 2;
  b.last = 0;
  EXPECT_EQ(bk_conv_acc_size(&b), 2u * 2 * 2);  // the int16 state
  EXPECT_EQ(bk_conv_check(&b), BK_ERR_NULL);
  int32_t acc[4];
  b.acc = acc;
  EXPECT_EQ(bk_conv_check(&b), BK_OK);
  b.mode = BK_MODE_INT32;
  EXPECT_EQ(bk_conv_acc_size(&b), 4u * 2 * 2);
  b.pool_k = b.pool_stride = 0;
  b.mode = BK_MODE_PER_INPUT_CHANNEL;
  EXPECT_EQ(bk_conv_acc_size(&b), 0u);  // the state lives in out
  b.last = 1;
  b.mode = BK_MODE_INT32;
  EXPECT_EQ(bk_conv_acc_size(&b), 0u);
  EXPECT_EQ(bk_conv_check(nullptr), BK_ERR_NULL);
}

// int32, spatial scheme: the team splits the (block of 4 output channels, pixel) plane, so
// shares start and end inside blocks and rows. Few output rows, up to 40 output channels
// (partial last blocks), 2..8 cores, K_in split.
TEST(Conv, Int32SpatialSharesMatchReference) {
  std::mt19937 rng(2468u);
  Coverage cov;
  int partial_block = 0, rows_lt_cores = 0;
  for (int i = 0; i < 240; ++i) {
    Case c;
    c.k = rnd(rng, 0, 2) ? 3 : 1;
    c.s = rnd(rng, 1, 2);
    c.pad = c.k == 3 && rnd(rng, 0, 3) ? 1 : 0;
    const int lo = std::max(1, c.k - 2 * c.pad);
    c.h = rnd(rng, lo, lo + 6);
    c.w = rnd(rng, lo, lo + 40);
    c.cin = rnd(rng, 1, 9);
    c.cout = rnd(rng, 1, 40);
    c.shift = rnd(rng, 0, 16);
    c.mode = at::Mode::kInt32;
    c.relu = rnd(rng, 0, 1);
    c.pk = c.ps = 0;
    c.cores = 2 + i % 7;
    c.scheme = BK_SCHEME_SPATIAL;
    c.nb_cores = rnd(rng, 0, 3) ? c.cores : 8;
    c.packed = rnd(rng, 0, 1);
    partial_block += c.cout % 4 != 0;
    rows_lt_cores += (c.h + 2 * c.pad - c.k) / c.s + 1 < c.cores;
    run_case(rng, c, &cov);
    if (HasFailure()) return;
  }
  cov.print("conv int32 spatial shares");
  std::printf("[ cases    ] of which partial last block %d, fewer output rows than cores %d\n",
              partial_block, rows_lt_cores);
  EXPECT_GE(cov.cases, 200);
  EXPECT_GT(cov.split, 0);
  EXPECT_GT(partial_block, 0);
  EXPECT_GT(rows_lt_cores, 0);
}

}  // namespace
