#include "ref/int8_ops.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace at::ref::int8 {
namespace {

// Wrapping 32-bit sum without signed-overflow undefined behaviour.
int32_t wadd(int32_t a, int32_t b) {
  return int32_t(uint32_t(a) + uint32_t(b));
}

size_t at3(const Shape& s, int c, int y, int x) {
  return (size_t(c) * size_t(s.h) + size_t(y)) * size_t(s.w) + size_t(x);
}

Shape window_out(const Shape& in, int c, const Window& w) {
  return Shape{c, w.out_h(in.h), w.out_w(in.w)};
}

}  // namespace

Clamp type_clamp(bool is_unsigned) {
  return is_unsigned ? Clamp{0, 255} : Clamp{-128, 127};
}

Clamp with_relu(Clamp c) {
  c.lo = std::max(c.lo, 0);
  return c;
}

Clamp with_clip(Clamp c, float a, float b, double s) {
  // Each bound in steps, held to the type's range (so lo <= hi whenever a <= b, even for
  // bounds outside the range); an infinite bound is the range's end.
  auto q = [&](float v) {
    if (std::isinf(v)) return v > 0 ? c.hi : c.lo;
    const double x = std::clamp(double(v) / s, -1e6, 1e6);
    return std::clamp<int32_t>(int32_t(quant::round_half_away(x)), c.lo, c.hi);
  };
  const int32_t lo = q(a), hi = q(b);
  c.lo = std::max(c.lo, lo);
  c.hi = std::min(c.hi, hi);
  if (c.lo > c.hi) c.lo = c.hi;  // a > b: ONNX's Clip then gives b
  return c;
}

int32_t clamp(int64_t v, Clamp c) {
  return int32_t(std::clamp<int64_t>(v, c.lo, c.hi));
}

int32_t quantize(double x, double s, Clamp c) {
  if (std::isnan(x)) return clamp(0, c);
  return clamp(quant::round_half_away(std::clamp(x / s, -1e6, 1e6)), c);
}

Values conv(const Values& in, const Shape& is, const int8_t* w, const int32_t* bias, int cout,
            const Window& win, int group, const std::vector<quant::Multiplier>& mult, Clamp c,
            Shape* out_shape) {
  assert(int64_t(in.size()) == is.elems());
  assert(group >= 1 && is.c % group == 0 && cout % group == 0);
  assert(int(mult.size()) == cout);
  const Shape os = window_out(is, cout, win);
  const int cin_g = is.c / group, cout_g = cout / group;
  Values out(size_t(os.elems()));
  for (int co = 0; co < cout; ++co) {
    const int g = co / cout_g;
    const int8_t* wc = w + size_t(co) * size_t(cin_g) * size_t(win.kh) * size_t(win.kw);
    for (int oy = 0; oy < os.h; ++oy)
      for (int ox = 0; ox < os.w; ++ox) {
        int32_t acc = bias ? bias[co] : 0;
        for (int ci = 0; ci < cin_g; ++ci)
          for (int ky = 0; ky < win.kh; ++ky) {
            const int iy = oy * win.sh - win.pad_top + ky;
            if (iy < 0 || iy >= is.h) continue;
            for (int kx = 0; kx < win.kw; ++kx) {
              const int ix = ox * win.sw - win.pad_left + kx;
              if (ix < 0 || ix >= is.w) continue;
              const int32_t x = in[at3(is, g * cin_g + ci, iy, ix)];
              const int32_t wv =
                  wc[(size_t(ci) * size_t(win.kh) + size_t(ky)) * size_t(win.kw) + size_t(kx)];
              acc = wadd(acc, x * wv);
            }
          }
        out[at3(os, co, oy, ox)] = clamp(quant::requant(acc, mult[size_t(co)]), c);
      }
  }
  if (out_shape) *out_shape = os;
  return out;
}

Values linear(const Values& in, const int8_t* w, const int32_t* bias, int nout,
              const std::vector<quant::Multiplier>& mult, Clamp c) {
  assert(int(mult.size()) == nout);
  const size_t nin = in.size();
  Values out(static_cast<size_t>(nout));
  for (int o = 0; o < nout; ++o) {
    int32_t acc = bias ? bias[o] : 0;
    const int8_t* row = w + size_t(o) * nin;
    for (size_t i = 0; i < nin; ++i) acc = wadd(acc, in[i] * int32_t(row[i]));
    out[size_t(o)] = clamp(quant::requant(acc, mult[size_t(o)]), c);
  }
  return out;
}

Values max_pool(const Values& in, const Shape& is, const Window& win, Clamp c, Shape* out_shape) {
  Values out = window_max<int32_t>(in, is, win, INT32_MIN);
  for (int32_t& m : out) {
    // Every window holds an input tap (the padding is smaller than the window).
    assert(m != INT32_MIN);
    m = clamp(m, c);
  }
  if (out_shape) *out_shape = window_out(is, is.c, win);
  return out;
}

quant::Multiplier pool_multiplier(double ratio, int64_t cnt) {
  return quant::multiplier_shift(ratio / double(cnt));
}

Values avg_pool(const Values& in, const Shape& is, const Window& win, bool count_include_pad,
                double ratio, Clamp c, Shape* out_shape) {
  const Shape os = window_out(is, is.c, win);
  std::vector<quant::Multiplier> by_cnt(size_t(win.kh) * size_t(win.kw) + 1);
  for (size_t n = 1; n < by_cnt.size(); ++n) by_cnt[n] = pool_multiplier(ratio, int64_t(n));
  Values out(size_t(os.elems()));
  for (int ch = 0; ch < is.c; ++ch)
    for (int oy = 0; oy < os.h; ++oy)
      for (int ox = 0; ox < os.w; ++ox) {
        const int y0 = oy * win.sh - win.pad_top, x0 = ox * win.sw - win.pad_left;
        int32_t sum = 0;
        int cnt = 0;
        for (int iy = std::max(y0, 0); iy < std::min(y0 + win.kh, is.h); ++iy)
          for (int ix = std::max(x0, 0); ix < std::min(x0 + win.kw, is.w); ++ix) {
            sum += in[at3(is, ch, iy, ix)];
            ++cnt;
          }
        if (count_include_pad) {
          // The window inside the padded input: taps in the padding add 0 but count.
          const int h = std::min(y0 + win.kh, is.h + win.pad_bottom) - std::max(y0, -win.pad_top);
          const int w = std::min(x0 + win.kw, is.w + win.pad_right) - std::max(x0, -win.pad_left);
          cnt = h * w;
        }
        assert(cnt >= 1);
        out[at3(os, ch, oy, ox)] = clamp(quant::requant(sum, by_cnt[size_t(cnt)]), c);
      }
  if (out_shape) *out_shape = os;
  return out;
}

Values global_avg_pool(const Values& in, const Shape& is, double ratio, Clamp c) {
  const int64_t n = int64_t(is.h) * is.w;
  const quant::Multiplier m = pool_multiplier(ratio, n);
  Values out(size_t(is.c));
  for (int ch = 0; ch < is.c; ++ch) {
    int32_t sum = 0;
    for (int64_t i = 0; i < n; ++i) sum += in[size_t(ch) * size_t(n) + size_t(i)];
    out[size_t(ch)] = clamp(quant::requant(sum, m), c);
  }
  return out;
}

Values add(const Values& a, const Values& b, const Shape& s, quant::Multiplier2 m, Clamp c) {
  assert(int64_t(a.size()) == s.elems());
  assert(b.size() == a.size() || int(b.size()) == s.c);
  const bool per_channel = b.size() != a.size();
  const size_t hw = size_t(s.h) * size_t(s.w);
  Values out(a.size());
  for (size_t i = 0; i < a.size(); ++i)
    out[i] = clamp(quant::requant2(a[i], b[per_channel ? i / hw : i], m), c);
  return out;
}

Values requantize(const Values& in, quant::Multiplier m, Clamp c) {
  Values out(in.size());
  for (size_t i = 0; i < in.size(); ++i) out[i] = clamp(quant::requant(in[i], m), c);
  return out;
}

Values leaky_relu(const Values& in, quant::Multiplier pos, quant::Multiplier neg, bool negate,
                  Clamp c) {
  Values out(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    const int32_t q = in[i];
    const int64_t v = q >= 0 ? quant::requant(q, pos)
                             : (negate ? -quant::requant(q, neg) : quant::requant(q, neg));
    out[i] = clamp(v, c);
  }
  return out;
}

Values sigmoid(const Values& in, const std::array<uint8_t, 256>& t, bool input_unsigned) {
  Values out(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    const int idx = input_unsigned ? in[i] : in[i] + 128;
    assert(idx >= 0 && idx < 256);
    out[i] = t[size_t(idx)];
  }
  return out;
}

Values softmax(const Values& in, const Shape& s, const std::array<uint32_t, 256>& e) {
  assert(s.c >= 1 && s.c <= 65535);
  const size_t hw = size_t(s.h) * size_t(s.w);
  Values out(in.size());
  for (size_t p = 0; p < hw; ++p) {
    int32_t m = INT32_MIN;
    for (int ch = 0; ch < s.c; ++ch) m = std::max(m, in[size_t(ch) * hw + p]);
    uint32_t sum = 0;
    for (int ch = 0; ch < s.c; ++ch) sum += e[size_t(m - in[size_t(ch) * hw + p])];
    const uint64_t inv = (uint64_t(1) << 47) / sum;
    for (int ch = 0; ch < s.c; ++ch) {
      const uint64_t v =
          (uint64_t(e[size_t(m - in[size_t(ch) * hw + p])]) * inv + (uint64_t(1) << 38)) >> 39;
      out[size_t(ch) * hw + p] = int32_t(std::min<uint64_t>(255, v));
    }
  }
  return out;
}

Values concat(const std::vector<const Values*>& ins, const std::vector<Shape>& shapes,
              const std::vector<quant::Multiplier>& mult, Clamp c, Shape* out_shape) {
  assert(ins.size() == shapes.size() && ins.size() == mult.size() && !ins.empty());
  Shape os = shapes[0];
  os.c = 0;
  Values out;
  for (size_t k = 0; k < ins.size(); ++k) {
    assert(shapes[k].h == os.h && shapes[k].w == os.w);
    os.c += shapes[k].c;
    for (int32_t q : *ins[k]) out.push_back(clamp(quant::requant(q, mult[k]), c));
  }
  if (out_shape) *out_shape = os;
  return out;
}

Values slice(const Values& in, const Shape& s, int begin, int end, Shape* out_shape) {
  assert(0 <= begin && begin < end && end <= s.c);
  const size_t hw = size_t(s.h) * size_t(s.w);
  if (out_shape) *out_shape = Shape{end - begin, s.h, s.w};
  return Values(in.begin() + ptrdiff_t(size_t(begin) * hw),
                in.begin() + ptrdiff_t(size_t(end) * hw));
}

}  // namespace at::ref::int8
