#include "ref/ops.h"

#include <algorithm>
#include <cassert>
#include <climits>
#include <cmath>

namespace at::ref {
namespace {

// Wrapping 32-bit arithmetic without signed-overflow undefined behaviour.
int32_t wadd(int32_t a, int32_t b) {
  return int32_t(uint32_t(a) + uint32_t(b));
}
int32_t wshl(int32_t a, int n) {
  return int32_t(uint32_t(a) << n);
}

}  // namespace

int16_t sat16(int32_t v) {
  return int16_t(std::clamp<int32_t>(v, -32768, 32767));
}

int32_t round_shift(int32_t v, int n) {
  if (n == 0) return v;
  return wadd(v, int32_t(1) << (n - 1)) >> n;
}

Shape conv_out_shape(const Shape& in, int cout, int k, int stride, int pad) {
  return Shape{cout, (in.h + 2 * pad - k) / stride + 1, (in.w + 2 * pad - k) / stride + 1};
}

int Window::out_h(int h) const {
  return int(Op::window_dim(h, kh, sh, pad_top, pad_bottom, ceil_mode));
}

int Window::out_w(int w) const {
  return int(Op::window_dim(w, kw, sw, pad_left, pad_right, ceil_mode));
}

Window window_of(const Op& op) {
  return Window{op.kh,       op.kw,         op.sh,        op.sw,       op.pad_top,
                op.pad_left, op.pad_bottom, op.pad_right, op.ceil_mode};
}

Window square_window(int k, int stride, int pad) {
  return Window{k, k, stride, stride, pad, pad, pad, pad, 0};
}

std::vector<int16_t> conv(const std::vector<int16_t>& in, const Shape& is, const int16_t* w,
                          const int16_t* bias, int cout, const ConvParams& p, Shape* out_shape) {
  assert(int64_t(in.size()) == is.elems());
  const Window win = p.win.kh > 0 ? p.win : square_window(p.k, p.stride, p.pad);
  const Shape os{cout, win.out_h(is.h), win.out_w(is.w)};
  std::vector<int16_t> out(size_t(os.elems()));
  const int cin_g = is.c / p.group, cout_g = cout / p.group;
  const int64_t taps = int64_t(win.kh) * win.kw;
  for (int co = 0; co < cout; ++co) {
    const int16_t b = bias ? bias[co] : 0;
    const int c0 = co / cout_g * cin_g;
    for (int oy = 0; oy < os.h; ++oy) {
      for (int ox = 0; ox < os.w; ++ox) {
        int32_t state = p.mode == Mode::kInt32 ? wshl(b, p.shift) : b;
        for (int cj = 0; cj < cin_g; ++cj) {
          const int ci = c0 + cj;
          int32_t dot = 0;
          const int16_t* wk = w + (int64_t(co) * cin_g + cj) * taps;
          for (int ky = 0; ky < win.kh; ++ky) {
            const int iy = oy * win.sh - win.pad_top + ky;
            if (iy < 0 || iy >= is.h) continue;
            for (int kx = 0; kx < win.kw; ++kx) {
              const int ix = ox * win.sw - win.pad_left + kx;
              if (ix < 0 || ix >= is.w) continue;
              const int32_t x = in[size_t((int64_t(ci) * is.h + iy) * is.w + ix)];
              dot = wadd(dot, x * wk[ky * win.kw + kx]);
            }
          }
          if (p.mode == Mode::kPerInputChannel)
            state = sat16(round_shift(wadd(wshl(state, p.shift), dot), p.shift));
          else
            state = wadd(state, dot);
        }
        if (p.mode == Mode::kInt32) state = sat16(round_shift(state, p.shift));
        out[size_t((int64_t(co) * os.h + oy) * os.w + ox)] = int16_t(state);
      }
    }
  }
  if (out_shape) *out_shape = os;
  return out;
}

Shape pool_out_shape(const Shape& in, int k, int stride) {
  return Shape{in.c, (in.h - k) / stride + 1, (in.w - k) / stride + 1};
}

std::vector<int16_t> max_pool(const std::vector<int16_t>& in, const Shape& is, int k, int stride,
                              Shape* out_shape) {
  const Shape os = pool_out_shape(is, k, stride);
  std::vector<int16_t> out(size_t(os.elems()));
  for (int c = 0; c < os.c; ++c)
    for (int oy = 0; oy < os.h; ++oy)
      for (int ox = 0; ox < os.w; ++ox) {
        int16_t m = INT16_MIN;
        for (int ky = 0; ky < k; ++ky)
          for (int kx = 0; kx < k; ++kx)
            m = std::max(
                m, in[size_t((int64_t(c) * is.h + oy * stride + ky) * is.w + ox * stride + kx)]);
        out[size_t((int64_t(c) * os.h + oy) * os.w + ox)] = m;
      }
  if (out_shape) *out_shape = os;
  return out;
}

std::vector<int16_t> max_pool(const std::vector<int16_t>& in, const Shape& is, const Window& w,
                              Shape* out_shape) {
  std::vector<int16_t> out = window_max<int16_t>(in, is, w, INT16_MIN);
  if (out_shape) *out_shape = Shape{is.c, w.out_h(is.h), w.out_w(is.w)};  // may be &is
  return out;
}

namespace {
// floor((sum + floor(n / 2)) / n), n > 0.
int64_t rounded_mean(int64_t sum, int64_t n) {
  const int64_t num = sum + n / 2;
  return num / n - (num % n < 0 ? 1 : 0);
}
}  // namespace

std::vector<int16_t> avg_pool(const std::vector<int16_t>& in, const Shape& is, const Window& w,
                              bool count_include_pad, Shape* out_shape) {
  const Shape os{is.c, w.out_h(is.h), w.out_w(is.w)};
  std::vector<int16_t> out(size_t(os.elems()));
  for (int c = 0; c < os.c; ++c)
    for (int oy = 0; oy < os.h; ++oy)
      for (int ox = 0; ox < os.w; ++ox) {
        const int y0 = oy * w.sh - w.pad_top, x0 = ox * w.sw - w.pad_left;
        int64_t sum = 0, n = 0;
        for (int iy = y0; iy < y0 + w.kh; ++iy)
          for (int ix = x0; ix < x0 + w.kw; ++ix) {
            const bool inside = iy >= 0 && iy < is.h && ix >= 0 && ix < is.w;
            const bool in_padded = iy >= -w.pad_top && iy < is.h + w.pad_bottom &&
                                   ix >= -w.pad_left && ix < is.w + w.pad_right;
            if (inside) sum += in[size_t((int64_t(c) * is.h + iy) * is.w + ix)];
            if (inside || (count_include_pad && in_padded)) ++n;
          }
        out[size_t((int64_t(c) * os.h + oy) * os.w + ox)] =
            n ? int16_t(rounded_mean(sum, n)) : int16_t(0);
      }
  if (out_shape) *out_shape = os;
  return out;
}

std::vector<int16_t> global_avg_pool(const std::vector<int16_t>& in, const Shape& is) {
  const int64_t n = int64_t(is.h) * is.w;
  std::vector<int16_t> out(size_t(is.c));
  for (int c = 0; c < is.c; ++c) {
    int64_t sum = 0;
    for (int64_t i = 0; i < n; ++i) sum += in[size_t(c * n + i)];
    out[size_t(c)] = int16_t(rounded_mean(sum, n));
  }
  return out;
}

std::vector<int16_t> relu(const std::vector<int16_t>& in) {
  std::vector<int16_t> out(in.size());
  for (size_t i = 0; i < in.size(); ++i) out[i] = std::max<int16_t>(in[i], 0);
  return out;
}

int16_t round_sat16(double x) {
  if (std::isnan(x)) return 0;
  const double r = std::round(x);  // halves away from zero
  return int16_t(std::clamp(r, -32768.0, 32767.0));
}

int32_t alpha_q15(float alpha) {
  const double r = std::round(double(alpha) * 32768.0);
  return int32_t(std::clamp(r, double(INT32_MIN), double(INT32_MAX)));
}

std::vector<int16_t> leaky_relu(const std::vector<int16_t>& in, int32_t a) {
  std::vector<int16_t> out(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    const int64_t p = int64_t(in[i]) * a + (int64_t(1) << 14);
    out[i] = in[i] >= 0 ? in[i] : int16_t(std::clamp<int64_t>(p >> 15, -32768, 32767));
  }
  return out;
}

int16_t clip_bound(float v, int frac) {
  if (std::isinf(v)) return v < 0 ? INT16_MIN : INT16_MAX;
  return round_sat16(std::ldexp(double(v), frac));
}

std::vector<int16_t> clip(const std::vector<int16_t>& in, int16_t lo, int16_t hi) {
  std::vector<int16_t> out(in.size());
  for (size_t i = 0; i < in.size(); ++i) out[i] = std::min(std::max(in[i], lo), hi);
  return out;
}

std::vector<int16_t> sigmoid(const std::vector<int16_t>& in, int frac_in, int frac_out) {
  std::vector<int16_t> out(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    const double x = std::ldexp(double(in[i]), -frac_in);
    out[i] = round_sat16(std::ldexp(1.0 / (1.0 + std::exp(-x)), frac_out));
  }
  return out;
}

std::vector<int16_t> softmax(const std::vector<int16_t>& in, const Shape& s, int frac_in,
                             int frac_out) {
  std::vector<int16_t> out(in.size());
  const int64_t hw = int64_t(s.h) * s.w;
  std::vector<double> e(size_t(s.c));
  for (int64_t p = 0; p < hw; ++p) {
    int16_t m = INT16_MIN;
    for (int c = 0; c < s.c; ++c) m = std::max(m, in[size_t(c * hw + p)]);
    double sum = 0;
    for (int c = 0; c < s.c; ++c) {
      e[size_t(c)] = std::exp(std::ldexp(double(in[size_t(c * hw + p)] - m), -frac_in));
      sum += e[size_t(c)];
    }
    for (int c = 0; c < s.c; ++c)
      out[size_t(c * hw + p)] = round_sat16(std::ldexp(e[size_t(c)] / sum, frac_out));
  }
  return out;
}

std::vector<int16_t> add(const std::vector<int16_t>& a, const std::vector<int16_t>& b) {
  assert(a.size() == b.size());
  std::vector<int16_t> out(a.size());
  for (size_t i = 0; i < a.size(); ++i) out[i] = sat16(int32_t(a[i]) + b[i]);
  return out;
}

std::vector<int16_t> linear(const std::vector<int16_t>& in, const int16_t* w, const int16_t* bias,
                            int nout, int shift) {
  std::vector<int16_t> out(static_cast<size_t>(nout));
  const size_t nin = in.size();
  for (int o = 0; o < nout; ++o) {
    int32_t acc = wshl(bias ? bias[o] : 0, shift);
    for (size_t i = 0; i < nin; ++i) acc = wadd(acc, int32_t(in[i]) * w[size_t(o) * nin + i]);
    out[size_t(o)] = sat16(round_shift(acc, shift));
  }
  return out;
}

uint32_t checksum(const std::vector<int16_t>& t) {
  uint32_t s = 0;
  for (int16_t v : t) s += uint16_t(v);
  return s;
}

}  // namespace at::ref
