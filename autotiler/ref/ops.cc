#include "ref/ops.h"

#include <algorithm>
#include <cassert>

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

std::vector<int16_t> conv(const std::vector<int16_t>& in, const Shape& is, const int16_t* w,
                          const int16_t* bias, int cout, const ConvParams& p, Shape* out_shape) {
  assert(int64_t(in.size()) == is.elems());
  const Shape os = conv_out_shape(is, cout, p.k, p.stride, p.pad);
  std::vector<int16_t> out(size_t(os.elems()));
  const int k = p.k;
  for (int co = 0; co < cout; ++co) {
    const int16_t b = bias ? bias[co] : 0;
    for (int oy = 0; oy < os.h; ++oy) {
      for (int ox = 0; ox < os.w; ++ox) {
        int32_t state = p.mode == Mode::kInt32 ? wshl(b, p.shift) : b;
        for (int ci = 0; ci < is.c; ++ci) {
          int32_t dot = 0;
          const int16_t* wk = w + (int64_t(co) * is.c + ci) * k * k;
          for (int ky = 0; ky < k; ++ky) {
            const int iy = oy * p.stride - p.pad + ky;
            if (iy < 0 || iy >= is.h) continue;
            for (int kx = 0; kx < k; ++kx) {
              const int ix = ox * p.stride - p.pad + kx;
              if (ix < 0 || ix >= is.w) continue;
              const int32_t x = in[size_t((int64_t(ci) * is.h + iy) * is.w + ix)];
              dot = wadd(dot, x * wk[ky * k + kx]);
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

std::vector<int16_t> global_avg_pool(const std::vector<int16_t>& in, const Shape& is) {
  const int64_t n = int64_t(is.h) * is.w;
  std::vector<int16_t> out(size_t(is.c));
  for (int c = 0; c < is.c; ++c) {
    int64_t sum = 0;
    for (int64_t i = 0; i < n; ++i) sum += in[size_t(c * n + i)];
    const int64_t num = sum + n / 2;
    const int64_t q = num / n - (num % n < 0 ? 1 : 0);  // floor division
    out[size_t(c)] = int16_t(q);
  }
  return out;
}

std::vector<int16_t> relu(const std::vector<int16_t>& in) {
  std::vector<int16_t> out(in.size());
  for (size_t i = 0; i < in.size(); ++i) out[i] = std::max<int16_t>(in[i], 0);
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
