// The float reference (ONNX semantics) and the Fixed16 reference of every op against
// straightforward implementations written here independently, over random shapes and
// attributes: windows through an explicitly padded copy of the input, convolution as
// direct loops, the activations from their formulas in double.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "ops/op.h"
#include "ref/ops.h"

namespace at {
namespace {

using Vec = std::vector<float>;

struct Rng {
  std::mt19937 g;
  explicit Rng(uint32_t s) : g(s) {}
  int i(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(g); }
  float f(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(g); }
  Vec vec(int64_t n) {
    Vec v(static_cast<size_t>(n));
    for (float& x : v) x = f(-2, 2);
    return v;
  }
};

// Runs one op's float reference on input x of shape s (extra inputs for concat).
Vec run_float(const Op& op, const Shape& s, Vec x, const Vec& w, const Vec& b, int cout, Shape* out,
              const std::vector<Vec>& more = {}, const std::vector<Tensor>& ts = {}) {
  Node n;
  n.ops = {op};
  if (!b.empty()) {
    Op sb;
    sb.kind = OpKind::kSetBias;
    sb.stage = Stage::kPrologue;
    n.ops.insert(n.ops.begin(), sb);
  }
  n.inputs.resize(1 + more.size(), "x");
  const FloatCtx c{n,
                   w,
                   b,
                   cout,
                   [&](size_t k) { return k == 0 ? x : more[k - 1]; },
                   [&](size_t k) { return k < ts.size() ? &ts[k] : nullptr; },
                   nullptr};
  *out = s;
  Vec cur = std::move(x);
  op_def(op.kind).reference_float(op, c, &cur, out);
  return cur;
}

// PyTorch/ONNX output size, computed again here.
int dim(int n, int k, int s, int p0, int p1, bool ceil) {
  const double q = double(n + p0 + p1 - k) / s;
  int o = int(ceil ? std::ceil(q) : std::floor(q)) + 1;
  if (ceil && (o - 1) * s >= n + p0) --o;
  return o;
}

Op random_window(Rng& r, OpKind kind, const Shape& s, bool pool) {
  Op op;
  op.kind = kind;
  for (;;) {
    op.kh = r.i(1, std::min(5, s.h + 2));
    op.kw = r.i(1, std::min(5, s.w + 2));
    op.sh = r.i(1, 3);
    op.sw = r.i(1, 3);
    op.pad_top = r.i(0, op.kh - 1);
    op.pad_bottom = r.i(0, op.kh - 1);
    op.pad_left = r.i(0, op.kw - 1);
    op.pad_right = r.i(0, op.kw - 1);
    op.ceil_mode = pool ? r.i(0, 1) : 0;
    op.count_include_pad = r.i(0, 1);
    // The window fits the padded input (verify rejects the others).
    if (s.h + op.pad_top + op.pad_bottom >= op.kh && s.w + op.pad_left + op.pad_right >= op.kw)
      return op;
  }
}

void expect_near(const Vec& got, const Vec& want, double tol, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (size_t i = 0; i < got.size(); ++i)
    ASSERT_NEAR(got[i], want[i], tol * (1 + std::fabs(want[i]))) << what << " at " << i;
}

TEST(FloatRef, ConvDenseGroupedDepthwiseAsymmetric) {
  Rng r(11);
  for (int trial = 0; trial < 300; ++trial) {
    const Shape s{r.i(1, 6), r.i(1, 9), r.i(1, 9)};
    Op op = random_window(r, OpKind::kConv, s, false);
    const int mode = r.i(0, 2);
    op.group = mode == 0 ? 1 : mode == 1 ? s.c : (s.c % 2 == 0 ? 2 : 1);
    const int cout = op.group * r.i(1, 3), cin_g = s.c / op.group, cout_g = cout / op.group;
    const Vec x = r.vec(s.elems()), w = r.vec(int64_t(cout) * cin_g * op.kh * op.kw);
    const Vec b = r.i(0, 1) ? r.vec(cout) : Vec{};
    Shape os;
    const Vec got = run_float(op, s, x, w, b, cout, &os);
    const int oh = dim(s.h, op.kh, op.sh, op.pad_top, op.pad_bottom, false);
    const int ow = dim(s.w, op.kw, op.sw, op.pad_left, op.pad_right, false);
    ASSERT_EQ(os, (Shape{cout, oh, ow}));
    Vec want(size_t(int64_t(cout) * oh * ow));
    for (int co = 0; co < cout; ++co)
      for (int y = 0; y < oh; ++y)
        for (int xo = 0; xo < ow; ++xo) {
          double acc = b.empty() ? 0 : b[size_t(co)];
          for (int cj = 0; cj < cin_g; ++cj)
            for (int ky = 0; ky < op.kh; ++ky)
              for (int kx = 0; kx < op.kw; ++kx) {
                const int iy = y * op.sh + ky - op.pad_top, ix = xo * op.sw + kx - op.pad_left;
                if (iy < 0 || ix < 0 || iy >= s.h || ix >= s.w) continue;
                const int ci = co / cout_g * cin_g + cj;
                acc += double(x[size_t((ci * s.h + iy) * s.w + ix)]) *
                       w[size_t(((co * cin_g + cj) * op.kh + ky) * op.kw + kx)];
              }
          want[size_t((co * oh + y) * ow + xo)] = float(acc);
        }
    expect_near(got, want, 1e-5, "conv trial " + std::to_string(trial));
  }
}

// The input copied into a padded map (value pad_value outside), large enough for every
// ceil_mode window; inside marks the input's own pixels, padded the pads' too.
struct Padded {
  int H, W;
  Vec v;
  std::vector<char> inside, padded;
};
Padded pad_map(const Vec& x, const Shape& s, int c, const Op& op, float pad_value) {
  Padded p;
  p.H = s.h + op.pad_top + op.pad_bottom + op.kh + op.sh;
  p.W = s.w + op.pad_left + op.pad_right + op.kw + op.sw;
  p.v.assign(size_t(p.H * p.W), pad_value);
  p.inside.assign(p.v.size(), 0);
  p.padded.assign(p.v.size(), 0);
  for (int y = 0; y < p.H; ++y)
    for (int xx = 0; xx < p.W; ++xx) {
      const int iy = y - op.pad_top, ix = xx - op.pad_left;
      const size_t k = size_t(y * p.W + xx);
      p.padded[k] = iy < s.h + op.pad_bottom && ix < s.w + op.pad_right;
      if (iy >= 0 && ix >= 0 && iy < s.h && ix < s.w) {
        p.inside[k] = 1;
        p.v[k] = x[size_t((c * s.h + iy) * s.w + ix)];
      }
    }
  return p;
}

TEST(FloatRef, PoolsWithPadsCeilModeAndCountIncludePad) {
  Rng r(12);
  for (int trial = 0; trial < 400; ++trial) {
    const Shape s{r.i(1, 4), r.i(1, 9), r.i(1, 9)};
    const bool avg = trial % 2;
    const Op op = random_window(r, avg ? OpKind::kAvgPool : OpKind::kMaxPool, s, true);
    const Vec x = r.vec(s.elems());
    Shape os;
    const Vec got = run_float(op, s, x, {}, {}, s.c, &os);
    const int oh = dim(s.h, op.kh, op.sh, op.pad_top, op.pad_bottom, op.ceil_mode);
    const int ow = dim(s.w, op.kw, op.sw, op.pad_left, op.pad_right, op.ceil_mode);
    ASSERT_EQ(os, (Shape{s.c, oh, ow}));
    Vec want;
    for (int c = 0; c < s.c; ++c) {
      const Padded p = pad_map(x, s, c, op, avg ? 0.f : -INFINITY);
      for (int y = 0; y < oh; ++y)
        for (int xo = 0; xo < ow; ++xo) {
          double m = -INFINITY, sum = 0;
          int n = 0;
          for (int ky = 0; ky < op.kh; ++ky)
            for (int kx = 0; kx < op.kw; ++kx) {
              const size_t k = size_t((y * op.sh + ky) * p.W + xo * op.sw + kx);
              m = std::max(m, double(p.v[k]));
              sum += p.v[k];
              n += op.count_include_pad ? p.padded[k] : p.inside[k];
            }
          want.push_back(float(avg ? sum / n : m));
        }
    }
    expect_near(got, want, 1e-6,
                std::string(avg ? "avg" : "max") + " trial " + std::to_string(trial));
  }
}

TEST(FloatRef, ActivationsFollowTheirFormulas) {
  Rng r(13);
  for (int trial = 0; trial < 100; ++trial) {
    const Shape s{r.i(1, 7), r.i(1, 5), r.i(1, 5)};
    Vec x = r.vec(s.elems());
    for (float& v : x) v *= 10;
    Op op;
    Shape os;
    op.kind = OpKind::kSigmoid;
    Vec want;
    for (float v : x) want.push_back(float(1 / (1 + std::exp(-double(v)))));
    expect_near(run_float(op, s, x, {}, {}, s.c, &os), want, 1e-6, "sigmoid");
    op.kind = OpKind::kLeakyRelu;
    op.alpha = r.f(0, 1);
    want.clear();
    for (float v : x) want.push_back(v < 0 ? op.alpha * v : v);
    expect_near(run_float(op, s, x, {}, {}, s.c, &os), want, 1e-6, "leaky_relu");
    op.kind = OpKind::kClip;
    op.lo = r.i(0, 1) ? -INFINITY : r.f(-5, 1);
    op.hi = r.i(0, 1) ? INFINITY : r.f(-1, 6);
    want.clear();
    for (float v : x) want.push_back(std::min(std::max(v, op.lo), op.hi));
    expect_near(run_float(op, s, x, {}, {}, s.c, &os), want, 0, "clip");
    op.kind = OpKind::kSoftmax;
    want.assign(x.size(), 0);
    const int hw = s.h * s.w;
    for (int p = 0; p < hw; ++p) {
      double z = 0;
      for (int c = 0; c < s.c; ++c) z += std::exp(double(x[size_t(c * hw + p)]));
      for (int c = 0; c < s.c; ++c)
        want[size_t(c * hw + p)] = float(std::exp(double(x[size_t(c * hw + p)])) / z);
    }
    expect_near(run_float(op, s, x, {}, {}, s.c, &os), want, 1e-5, "softmax");
  }
}

TEST(FloatRef, ConcatSliceFlatten) {
  Rng r(14);
  for (int trial = 0; trial < 50; ++trial) {
    const int h = r.i(1, 5), w = r.i(1, 5), n = r.i(2, 4);
    std::vector<Tensor> ts;
    std::vector<Vec> vals;
    Vec want;
    int c_total = 0;
    for (int k = 0; k < n; ++k) {
      const Shape s{r.i(1, 4), h, w};
      ts.push_back(Tensor("t" + std::to_string(k), s, 0));
      vals.push_back(r.vec(s.elems()));
      c_total += s.c;
      // channel-major: the values of channel c of input k follow those of the inputs before
      want.insert(want.end(), vals.back().begin(), vals.back().end());
    }
    Op op;
    op.kind = OpKind::kConcat;
    Shape os;
    const Vec got = run_float(op, ts[0].shape, vals[0], {}, {}, c_total, &os,
                              std::vector<Vec>(vals.begin() + 1, vals.end()), ts);
    EXPECT_EQ(os, (Shape{c_total, h, w}));
    expect_near(got, want, 0, "concat");
    op.kind = OpKind::kSlice;
    op.begin = r.i(0, c_total - 1);
    op.end = r.i(op.begin + 1, c_total);
    const Vec sl = run_float(op, os, got, {}, {}, 0, &os);
    EXPECT_EQ(os, (Shape{op.end - op.begin, h, w}));
    expect_near(sl, Vec(got.begin() + op.begin * h * w, got.begin() + op.end * h * w), 0, "slice");
    op.kind = OpKind::kFlatten;
    const Vec fl = run_float(op, os, sl, {}, {}, 0, &os);
    EXPECT_EQ(os, (Shape{int(sl.size()), 1, 1}));
    expect_near(fl, sl, 0, "flatten");
  }
}

// ---- Fixed16: the integer arithmetic of docs/arithmetic.md, bit for bit.

int16_t sat(int64_t v) {
  return int16_t(std::min<int64_t>(32767, std::max<int64_t>(-32768, v)));
}

TEST(Fixed16Ref, GroupedAsymmetricConvBothModes) {
  Rng r(21);
  for (int trial = 0; trial < 300; ++trial) {
    const Shape s{r.i(1, 6), r.i(1, 8), r.i(1, 8)};
    const Op op = random_window(r, OpKind::kConv, s, false);
    const int group = r.i(0, 1) ? s.c : 1, cout = group * r.i(1, 2);
    const int cin_g = s.c / group, cout_g = cout / group, shift = r.i(0, 12);
    std::vector<int16_t> x(static_cast<size_t>(s.elems()));
    std::vector<int16_t> w(static_cast<size_t>(cout * cin_g * op.kh * op.kw));
    std::vector<int16_t> b(static_cast<size_t>(cout));
    for (int16_t& v : x) v = int16_t(r.i(-32768, 32767));
    for (int16_t& v : w) v = int16_t(r.i(-300, 300));
    for (int16_t& v : b) v = int16_t(r.i(-3000, 3000));
    for (Mode mode : {Mode::kInt32, Mode::kPerInputChannel}) {
      ref::ConvParams p;
      p.win = ref::window_of(op);
      p.group = group;
      p.shift = shift;
      p.mode = mode;
      Shape os;
      const std::vector<int16_t> got = ref::conv(x, s, w.data(), b.data(), cout, p, &os);
      const int oh = dim(s.h, op.kh, op.sh, op.pad_top, op.pad_bottom, false);
      const int ow = dim(s.w, op.kw, op.sw, op.pad_left, op.pad_right, false);
      ASSERT_EQ(os, (Shape{cout, oh, ow}));
      const int64_t half = shift ? int64_t(1) << (shift - 1) : 0;
      for (int co = 0; co < cout; ++co)
        for (int y = 0; y < oh; ++y)
          for (int xo = 0; xo < ow; ++xo) {
            int64_t state = mode == Mode::kInt32 ? int64_t(b[size_t(co)]) * (int64_t(1) << shift)
                                                 : b[size_t(co)];
            for (int cj = 0; cj < cin_g; ++cj) {
              int64_t dot = 0;
              for (int ky = 0; ky < op.kh; ++ky)
                for (int kx = 0; kx < op.kw; ++kx) {
                  const int iy = y * op.sh + ky - op.pad_top, ix = xo * op.sw + kx - op.pad_left;
                  if (iy < 0 || ix < 0 || iy >= s.h || ix >= s.w) continue;
                  const int ci = co / cout_g * cin_g + cj;
                  dot += int64_t(x[size_t((ci * s.h + iy) * s.w + ix)]) *
                         w[size_t(((co * cin_g + cj) * op.kh + ky) * op.kw + kx)];
                }
              // 32-bit wrapping, as on the core
              if (mode == Mode::kPerInputChannel)
                state = sat(int32_t(uint32_t(int32_t((uint32_t(state) << shift) + uint32_t(dot))) +
                                    uint32_t(half)) >>
                            shift);
              else
                state = int32_t(uint32_t(state) + uint32_t(dot));
            }
            if (mode == Mode::kInt32)
              state = sat(int32_t(uint32_t(state) + uint32_t(half)) >> shift);
            ASSERT_EQ(got[size_t((co * oh + y) * ow + xo)], state) << "trial " << trial;
          }
    }
  }
}

TEST(Fixed16Ref, PoolsAndActivations) {
  Rng r(22);
  for (int trial = 0; trial < 300; ++trial) {
    const Shape s{r.i(1, 3), r.i(1, 8), r.i(1, 8)};
    std::vector<int16_t> x(static_cast<size_t>(s.elems()));
    for (int16_t& v : x) v = int16_t(r.i(-32768, 32767));
    const Op op = random_window(r, OpKind::kAvgPool, s, true);
    Shape os;
    const std::vector<int16_t> avg =
        ref::avg_pool(x, s, ref::window_of(op), op.count_include_pad, &os);
    const std::vector<int16_t> mx = ref::max_pool(x, s, ref::window_of(op), &os);
    Vec xf(x.begin(), x.end());
    size_t k = 0;
    for (int c = 0; c < s.c; ++c) {
      const Padded p = pad_map(xf, s, c, op, 0);
      for (int y = 0; y < os.h; ++y)
        for (int xo = 0; xo < os.w; ++xo, ++k) {
          int64_t sum = 0, n = 0, m = INT16_MIN;
          for (int ky = 0; ky < op.kh; ++ky)
            for (int kx = 0; kx < op.kw; ++kx) {
              const size_t q = size_t((y * op.sh + ky) * p.W + xo * op.sw + kx);
              sum += int64_t(p.v[q]);
              n += op.count_include_pad ? p.padded[q] : p.inside[q];
              if (p.inside[q]) m = std::max<int64_t>(m, int64_t(p.v[q]));
            }
          // floor((sum + floor(n / 2)) / n)
          const int64_t mean = int64_t(std::floor(double(sum + n / 2) / double(n)));
          ASSERT_EQ(avg[k], mean) << "trial " << trial;
          ASSERT_EQ(mx[k], m) << "trial " << trial;
        }
    }
    // Activations: from the real values in double, rounded half away from zero.
    const int fi = r.i(0, 15), fo = r.i(0, 15);
    const std::vector<int16_t> sg = ref::sigmoid(x, fi, fo);
    const float alpha = r.f(0, 1.5f);
    const std::vector<int16_t> lr = ref::leaky_relu(x, ref::alpha_q15(alpha));
    const int32_t aq = int32_t(std::lround(double(alpha) * 32768));
    for (size_t i = 0; i < x.size(); ++i) {
      const double real = std::ldexp(double(x[i]), -fi);
      ASSERT_EQ(sg[i], sat(std::llround(std::ldexp(1 / (1 + std::exp(-real)), fo))));
      ASSERT_EQ(lr[i], x[i] >= 0 ? x[i] : sat((int64_t(x[i]) * aq + 16384) >> 15));
    }
    const std::vector<int16_t> sm = ref::softmax(x, s, fi, fo);
    const int hw = s.h * s.w;
    for (int p = 0; p < hw; ++p) {
      double z = 0, mm = -1e300;
      for (int c = 0; c < s.c; ++c)
        mm = std::max(mm, std::ldexp(double(x[size_t(c * hw + p)]), -fi));
      for (int c = 0; c < s.c; ++c)
        z += std::exp(std::ldexp(double(x[size_t(c * hw + p)]), -fi) - mm);
      for (int c = 0; c < s.c; ++c) {
        const double e = std::exp(std::ldexp(double(x[size_t(c * hw + p)]), -fi) - mm) / z;
        ASSERT_NEAR(sm[size_t(c * hw + p)], double(sat(std::llround(std::ldexp(e, fo)))), 1)
            << "softmax";
      }
    }
    EXPECT_EQ(ref::clip_bound(6.0f, 12), 24576);
    EXPECT_EQ(ref::clip_bound(6.0f, 13), 32767);
    EXPECT_EQ(ref::clip_bound(-INFINITY, 3), -32768);
    EXPECT_EQ(ref::clip_bound(-0.5f / 256, 8), -1);  // half away from zero
  }
}

}  // namespace
}  // namespace at
