// The int8 kernels against the integer reference executor's ops (autotiler/ref/int8_ops.h,
// the definition of docs/arithmetic.md), with multipliers and tables built by
// autotiler/quant/ from random real ratios and scales, as a quantised graph holds them:
// whole layers as one tile (the tiled cases are in conv8_test.cc and the other *8_test.cc
// files, against tests/kernels/ref8.h), on 1..8 cores in both schemes, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "bk/bk8.h"
#include "harness.h"
#include "quant/multiplier.h"
#include "quant/tables.h"
#include "ref/int8_ops.h"
#include "ref8.h"

namespace {

namespace i8 = at::ref::int8;
using ref8::rnd;

double rnd_ratio(std::mt19937& rng) {  // a requantisation ratio, 2^-20 .. 2^1
  return std::ldexp(1.0 + rnd(rng, 0, 999) / 1000.0, -rnd(rng, 0, 20));
}

i8::Clamp rnd_clamp(std::mt19937& rng) {
  i8::Clamp c = i8::type_clamp(rnd(rng, 0, 1));
  if (rnd(rng, 0, 2) == 0) c = i8::with_relu(c);
  if (rnd(rng, 0, 3) == 0)
    c = i8::with_clip(c, -float(rnd(rng, 0, 3)), float(rnd(rng, 1, 6)), 0.05);
  return c;
}

std::vector<uint8_t> bytes(const i8::Values& v) {
  std::vector<uint8_t> b(v.size());
  for (size_t i = 0; i < v.size(); ++i) b[i] = uint8_t(v[i]);
  return b;
}

i8::Values random_values(std::mt19937& rng, size_t n, bool u) {
  i8::Values v(n);
  for (auto& x : v) x = u ? rnd(rng, 0, 255) : rnd(rng, -128, 127);
  return v;
}

int value(uint8_t b, const i8::Clamp& c) {
  return c.lo < 0 ? int(int8_t(b)) : int(b);
}

TEST(Int8Reference, ConvMatches) {
  std::mt19937 rng(851);
  int cases = 0, dw = 0, pooled = 0;
  for (int i = 0; i < 240 && !testing::Test::HasFailure(); ++i) {
    at::ref::Window win;
    win.kh = rnd(rng, 1, 5), win.kw = rnd(rng, 0, 2) ? win.kh : rnd(rng, 1, 5);
    win.sh = rnd(rng, 1, 2), win.sw = rnd(rng, 0, 3) ? win.sh : rnd(rng, 1, 2);
    win.pad_top = rnd(rng, 0, win.kh - 1), win.pad_bottom = rnd(rng, 0, win.kh - 1);
    win.pad_left = rnd(rng, 0, win.kw - 1), win.pad_right = rnd(rng, 0, win.kw - 1);
    const bool depthwise = i % 4 == 3, u = rnd(rng, 0, 1);
    const int cin = i % 4 == 2 ? 1 : rnd(rng, 1, 10);
    const int cout = depthwise ? cin * rnd(rng, 1, 2) : rnd(rng, 1, 10);
    const int h = rnd(rng, std::max(1, win.kh - win.pad_top - win.pad_bottom), 14);
    const int w = rnd(rng, std::max(1, win.kw - win.pad_left - win.pad_right), 20);
    const at::Shape is{cin, h, w};
    const auto in = random_values(rng, size_t(is.elems()), u);
    std::vector<int8_t> wt(size_t(cout) * (depthwise ? 1 : cin) * win.kh * win.kw);
    for (auto& x : wt) x = int8_t(rnd(rng, -127, 127));
    std::vector<int32_t> bias(static_cast<size_t>(cout));
    for (auto& x : bias) x = rnd(rng, -20000, 20000);
    std::vector<at::quant::Multiplier> mult(static_cast<size_t>(cout));
    for (auto& m : mult) m = at::quant::multiplier_shift(rnd_ratio(rng) * 0.01);
    const i8::Clamp c = rnd_clamp(rng);
    at::Shape os;
    i8::Values ref =
        i8::conv(in, is, wt.data(), bias.data(), cout, win, depthwise ? cin : 1, mult, c, &os);
    const bool pool = os.h >= 2 && os.w >= 2 && rnd(rng, 0, 2) == 0;
    at::Shape fs = os;
    if (pool) ref = i8::max_pool(ref, os, at::ref::square_window(2, 2, 0), c, &fs);
    std::vector<int32_t> m(static_cast<size_t>(cout));
    std::vector<uint8_t> n(static_cast<size_t>(cout));
    for (int co = 0; co < cout; ++co)
      m[size_t(co)] = mult[size_t(co)].m, n[size_t(co)] = uint8_t(mult[size_t(co)].n);
    const auto x = bytes(in);
    std::vector<uint8_t> out(size_t(fs.elems()), 0x5a);
    bk8_conv_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = x.data(), a.w = wt.data(), a.bias = bias.data(), a.out = out.data();
    a.q.m = m.data(), a.q.n = n.data(), a.q.lo = int16_t(c.lo), a.q.hi = int16_t(c.hi);
    a.cin = uint16_t(cin), a.in_h = uint16_t(h), a.in_w = uint16_t(w);
    a.cout = uint16_t(cout), a.out_h = uint16_t(os.h), a.out_w = uint16_t(os.w);
    a.kh = uint8_t(win.kh), a.kw = uint8_t(win.kw), a.stride_h = uint8_t(win.sh);
    a.stride_w = uint8_t(win.sw), a.pad_top = uint8_t(win.pad_top);
    a.pad_bottom = uint8_t(win.pad_bottom), a.pad_left = uint8_t(win.pad_left);
    a.pad_right = uint8_t(win.pad_right), a.in_unsigned = u, a.depthwise = depthwise;
    a.scheme = uint8_t((i / 8) % 2), a.first = a.last = 1;
    a.pool_k = a.pool_stride = pool ? 2 : 0;
    const int cores = 1 + i % 8;
    a.nb_cores = uint8_t(cores);
    std::vector<uint32_t> scratch(bk8_conv_buffer_size(&a) / 4 + 1);
    a.scratch = scratch.data();
    ASSERT_EQ(bk8_conv_check(&a), BK_OK) << "case " << i;
    bktest::run_team(cores, bk8_conv, &a);
    ++cases, dw += depthwise, pooled += pool;
    for (size_t j = 0; j < ref.size(); ++j)
      ASSERT_EQ(ref[j], value(out[j], c)) << "case " << i << " output " << j << " k " << win.kh
                                          << "x" << win.kw << " cin " << cin << " cout " << cout;
  }
  std::printf("[ cases    ] conv8 vs int8_ops: %d whole layers (depthwise %d, fused pool %d)\n",
              cases, dw, pooled);
  EXPECT_GE(cases, 200);
}

TEST(Int8Reference, PoolsMatch) {
  std::mt19937 rng(852);
  int cases = 0;
  for (int i = 0; i < 240 && !testing::Test::HasFailure(); ++i) {
    const int k = rnd(rng, 1, 4), s = rnd(rng, 1, 3), ch = rnd(rng, 1, 5);
    at::ref::Window win = at::ref::square_window(k, s, 0);
    if (rnd(rng, 0, 1)) win.kw = rnd(rng, 1, 4), win.sw = rnd(rng, 1, 3);
    win.pad_top = rnd(rng, 0, k - 1), win.pad_bottom = rnd(rng, 0, k - 1);
    win.pad_left = rnd(rng, 0, win.kw - 1), win.pad_right = rnd(rng, 0, win.kw - 1);
    win.ceil_mode = rnd(rng, 0, 1);
    const int h = rnd(rng, std::max(1, k - win.pad_top - win.pad_bottom), 12);
    const int w = rnd(rng, std::max(1, win.kw - win.pad_left - win.pad_right), 12);
    const bool u = rnd(rng, 0, 1), avg = i % 2, cip = rnd(rng, 0, 1);
    const at::Shape is{ch, h, w};
    const auto in = random_values(rng, size_t(is.elems()), u);
    const i8::Clamp c = avg ? rnd_clamp(rng) : (u ? i8::type_clamp(true) : rnd_clamp(rng));
    const double ratio = rnd_ratio(rng) * 4;
    at::Shape os;
    const i8::Values ref =
        avg ? i8::avg_pool(in, is, win, cip, ratio, c, &os) : i8::max_pool(in, is, win, c, &os);
    std::vector<int32_t> m(static_cast<size_t>(k * win.kw + 1));
    std::vector<uint8_t> n(static_cast<size_t>(k * win.kw + 1));
    for (int cnt = 1; cnt <= k * win.kw; ++cnt) {
      const auto pm = i8::pool_multiplier(ratio, cnt);
      m[size_t(cnt)] = pm.m, n[size_t(cnt)] = uint8_t(pm.n);
    }
    const auto x = bytes(in);
    std::vector<uint8_t> out(size_t(os.elems()), 0x5a);
    bk8_pool_args_t a;
    std::memset(&a, 0, sizeof a);
    a.in = x.data(), a.out = out.data(), a.c = uint16_t(ch), a.in_h = uint16_t(h);
    a.in_w = uint16_t(w), a.out_h = uint16_t(os.h), a.out_w = uint16_t(os.w), a.kh = uint8_t(k);
    a.kw = uint8_t(win.kw), a.sh = uint8_t(s), a.sw = uint8_t(win.sw),
    a.pad_top = uint8_t(win.pad_top), a.pad_bottom = uint8_t(win.pad_bottom);
    a.pad_left = uint8_t(win.pad_left), a.pad_right = uint8_t(win.pad_right);
    a.kind = avg ? BK8_POOL_AVG : BK8_POOL_MAX, a.count_include_pad = cip, a.in_unsigned = u;
    a.scheme = uint8_t((i / 8) % 2), a.q.m = m.data(), a.q.n = n.data();
    a.q.lo = int16_t(c.lo), a.q.hi = int16_t(c.hi);
    ASSERT_EQ(bk8_pool_check(&a), BK_OK) << "case " << i;
    bktest::run_team(1 + i % 8, bk8_pool, &a);
    ++cases;
    for (size_t j = 0; j < ref.size(); ++j)
      ASSERT_EQ(ref[j], value(out[j], c)) << "case " << i << " avg " << avg << " output " << j;
    // The global average pool of the same map.
    const i8::Values gref = i8::global_avg_pool(in, is, ratio, c);
    const auto gm = i8::pool_multiplier(ratio, int64_t(h) * w);
    std::vector<uint8_t> gout(static_cast<size_t>(ch), 0x5a);
    bk8_global_avgpool_args_t g;
    std::memset(&g, 0, sizeof g);
    g.in = x.data(), g.out = gout.data(), g.c = uint16_t(ch), g.n = uint32_t(h * w);
    g.in_unsigned = u, g.m = gm.m, g.sh = uint8_t(gm.n), g.lo = int16_t(c.lo), g.hi = int16_t(c.hi);
    ASSERT_EQ(bk8_global_avgpool_check(&g), BK_OK);
    bktest::run_team(1 + i % 8, bk8_global_avgpool, &g);
    for (int j = 0; j < ch; ++j)
      ASSERT_EQ(gref[size_t(j)], value(gout[size_t(j)], c)) << "case " << i;
  }
  std::printf("[ cases    ] pool8 / global_avgpool8 vs int8_ops: %d maps\n", cases);
  EXPECT_GE(cases, 200);
}

TEST(Int8Reference, ElementwiseLinearAndTablesMatch) {
  std::mt19937 rng(853);
  int cases = 0;
  for (int i = 0; i < 240 && !testing::Test::HasFailure(); ++i) {
    const int cores = 1 + i % 8, ch = rnd(rng, 1, 6), hw = rnd(rng, 1, 40);
    const at::Shape s{ch, 1, hw};
    const bool ua = rnd(rng, 0, 1), ub = rnd(rng, 0, 1), bcast = rnd(rng, 0, 3) == 0;
    const auto va = random_values(rng, size_t(s.elems()), ua);
    const auto vb = random_values(rng, bcast ? size_t(ch) : size_t(s.elems()), ub);
    const auto xa = bytes(va), xb = bytes(vb);
    // add
    {
      const i8::Clamp c = rnd_clamp(rng);
      const auto m2 = at::quant::multiplier_shift2(rnd_ratio(rng), rnd_ratio(rng));
      const i8::Values ref = i8::add(va, vb, s, m2, c);
      std::vector<uint8_t> out(va.size());
      bk8_add_args_t a;
      std::memset(&a, 0, sizeof a);
      a.in = xa.data(), a.in2 = xb.data(), a.out = out.data(), a.n = uint32_t(va.size());
      a.hw = bcast ? uint32_t(hw) : 0u, a.in_unsigned = ua, a.in2_unsigned = ub;
      a.ma = m2.ma, a.mb = m2.mb, a.sh = uint8_t(m2.n), a.lo = int16_t(c.lo), a.hi = int16_t(c.hi);
      ASSERT_EQ(bk8_add_check(&a), BK_OK);
      bktest::run_team(cores, bk8_add, &a);
      for (size_t j = 0; j < ref.size(); ++j) ASSERT_EQ(ref[j], value(out[j], c)) << "add " << i;
    }
    // requantize and leaky_relu
    {
      const i8::Clamp c = rnd_clamp(rng);
      const auto pos = at::quant::multiplier_shift(rnd_ratio(rng));
      const auto neg = at::quant::multiplier_shift(rnd_ratio(rng) * 0.1);
      const bool leaky = rnd(rng, 0, 1), negate = rnd(rng, 0, 1);
      const i8::Values ref =
          leaky ? i8::leaky_relu(va, pos, neg, negate, c) : i8::requantize(va, pos, c);
      std::vector<uint8_t> out(va.size());
      bk8_act_args_t a;
      std::memset(&a, 0, sizeof a);
      a.in = xa.data(), a.out = out.data(), a.n = uint32_t(va.size());
      a.kind = leaky ? BK8_ACT_LEAKY : BK8_ACT_REQUANT, a.in_unsigned = ua, a.neg_negate = negate;
      a.m = pos.m, a.sh = uint8_t(pos.n), a.mn = neg.m, a.shn = uint8_t(neg.n);
      a.lo = int16_t(c.lo), a.hi = int16_t(c.hi);
      ASSERT_EQ(bk8_act_check(&a), BK_OK);
      bktest::run_team(cores, bk8_act, &a);
      for (size_t j = 0; j < ref.size(); ++j) ASSERT_EQ(ref[j], value(out[j], c)) << "act " << i;
    }
    // sigmoid and softmax with the quantiser's tables
    {
      const double sc = rnd_ratio(rng) * 0.2;
      const auto table = at::quant::sigmoid_table(sc, ua);
      const i8::Values ref = i8::sigmoid(va, table, ua);
      std::vector<uint8_t> out(va.size());
      bk8_sigmoid_args_t a = {xa.data(), out.data(), table.data(), uint32_t(va.size()),
                              uint8_t(ua)};
      bktest::run_team(cores, bk8_sigmoid, &a);
      for (size_t j = 0; j < ref.size(); ++j) ASSERT_EQ(ref[j], int(out[j])) << "sigmoid " << i;
      const auto e = at::quant::softmax_exp_table(sc);
      const i8::Values sref = i8::softmax(va, s, e);
      bk8_softmax_args_t sm = {xa.data(),    out.data(),   e.data(),
                               uint32_t(ch), uint32_t(hw), uint8_t(ua)};
      bktest::run_team(cores, bk8_softmax, &sm);
      for (size_t j = 0; j < sref.size(); ++j) ASSERT_EQ(sref[j], int(out[j])) << "softmax " << i;
    }
    // linear over the map flattened
    {
      const int nout = rnd(rng, 1, 9), nin = int(va.size());
      std::vector<int8_t> wt(size_t(nout) * nin);
      for (auto& x : wt) x = int8_t(rnd(rng, -127, 127));
      std::vector<int32_t> bias(static_cast<size_t>(nout)), m(static_cast<size_t>(nout));
      for (auto& x : bias) x = rnd(rng, -30000, 30000);
      std::vector<at::quant::Multiplier> mult(static_cast<size_t>(nout));
      std::vector<uint8_t> n(static_cast<size_t>(nout)), out(static_cast<size_t>(nout));
      for (int o = 0; o < nout; ++o) {
        mult[size_t(o)] = at::quant::multiplier_shift(rnd_ratio(rng) * 0.01);
        m[size_t(o)] = mult[size_t(o)].m, n[size_t(o)] = uint8_t(mult[size_t(o)].n);
      }
      const i8::Clamp c = rnd_clamp(rng);
      const i8::Values ref = i8::linear(va, wt.data(), bias.data(), nout, mult, c);
      bk8_linear_args_t a;
      std::memset(&a, 0, sizeof a);
      a.in = xa.data(), a.w = wt.data(), a.bias = bias.data(), a.out = out.data();
      a.q.m = m.data(), a.q.n = n.data(), a.q.lo = int16_t(c.lo), a.q.hi = int16_t(c.hi);
      a.nin = uint32_t(nin), a.w_stride = uint32_t(nin), a.nout = uint16_t(nout);
      a.in_unsigned = ua, a.scheme = uint8_t((i / 8) % 2), a.first = a.last = 1;
      a.nb_cores = uint8_t(cores);
      std::vector<uint32_t> scratch(bk8_linear_buffer_size(&a) / 4 + 1);
      a.scratch = scratch.data();
      ASSERT_EQ(bk8_linear_check(&a), BK_OK);
      bktest::run_team(cores, bk8_linear, &a);
      for (int o = 0; o < nout; ++o)
        ASSERT_EQ(ref[size_t(o)], value(out[size_t(o)], c)) << "linear " << i;
    }
    ++cases;
  }
  std::printf("[ cases    ] add8, act8, sigmoid8, softmax8, linear8 vs int8_ops: %d cases each\n",
              cases);
  EXPECT_GE(cases, 200);
}

}  // namespace
