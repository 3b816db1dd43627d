// A plain reference of the int8 arithmetic (docs/arithmetic.md, int8), written from the
// definition and independent of the kernels: whole-layer ops on channel-major tensors.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace ref8 {

// clamp((p + 2^(n-1)) >> n, lo, hi), no rounding term for n = 0.
inline int32_t requant(int64_t p, int n, int lo, int hi) {
  if (n > 0) p = (p + (int64_t(1) << (n - 1))) >> n;
  return int32_t(std::clamp<int64_t>(p, lo, hi));
}

struct Conv {
  int cin, cout, h, w, kh, kw, sh, sw;
  int pt, pb, pl, pr;  // the layer's padding
  bool depthwise;      // output channel co reads input channel co / (cout / cin)
  int oh() const { return (h + pt + pb - kh) / sh + 1; }
  int ow() const { return (w + pl + pr - kw) / sw + 1; }
};

// x: [cin][h][w] values (int8 or uint8 range), wt: [cout][cin or 1][kh][kw]; the int32
// sums (wrapping), [cout][oh][ow].
inline std::vector<int32_t> conv_sums(const Conv& c, const std::vector<int>& x,
                                      const std::vector<int8_t>& wt,
                                      const std::vector<int32_t>& bias) {
  const int oh = c.oh(), ow = c.ow(), wc = c.depthwise ? 1 : c.cin;
  std::vector<int32_t> out(size_t(c.cout) * oh * ow);
  for (int co = 0; co < c.cout; ++co)
    for (int oy = 0; oy < oh; ++oy)
      for (int ox = 0; ox < ow; ++ox) {
        uint32_t s = uint32_t(bias[size_t(co)]);
        for (int j = 0; j < wc; ++j) {
          const int ci = c.depthwise ? co / (c.cout / c.cin) : j;
          for (int ky = 0; ky < c.kh; ++ky) {
            const int iy = oy * c.sh - c.pt + ky;
            if (iy < 0 || iy >= c.h) continue;
            for (int kx = 0; kx < c.kw; ++kx) {
              const int ix = ox * c.sw - c.pl + kx;
              if (ix < 0 || ix >= c.w) continue;
              s += uint32_t(x[(size_t(ci) * c.h + iy) * c.w + ix] *
                            int(wt[((size_t(co) * wc + j) * c.kh + ky) * c.kw + kx]));
            }
          }
        }
        out[(size_t(co) * oh + oy) * ow + ox] = int32_t(s);
      }
  return out;
}

// Max-pool k/s without padding on [c][h][w].
inline std::vector<int> max_pool(const std::vector<int>& x, int c, int h, int w, int k, int s,
                                 int* oh, int* ow) {
  *oh = (h - k) / s + 1;
  *ow = (w - k) / s + 1;
  std::vector<int> out(size_t(c) * *oh * *ow);
  for (int ch = 0; ch < c; ++ch)
    for (int y = 0; y < *oh; ++y)
      for (int xx = 0; xx < *ow; ++xx) {
        int m = -1000;
        for (int ky = 0; ky < k; ++ky)
          for (int kx = 0; kx < k; ++kx)
            m = std::max(m, x[(size_t(ch) * h + y * s + ky) * w + xx * s + kx]);
        out[(size_t(ch) * *oh + y) * *ow + xx] = m;
      }
  return out;
}

inline int rnd(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// A random output clamp: int8, uint8, ReLU (int8 -> [0,127]), Clip-like bounds.
inline void random_clamp(std::mt19937& rng, int* lo, int* hi) {
  switch (rnd(rng, 0, 4)) {
    case 0:
      *lo = -128, *hi = 127;
      break;
    case 1:
      *lo = 0, *hi = 255;
      break;
    case 2:
      *lo = 0, *hi = 127;
      break;
    case 3:
      *lo = 0, *hi = rnd(rng, 1, 255);
      break;
    default:
      *lo = rnd(rng, -128, 0), *hi = rnd(rng, 0, 127);
      break;
  }
}

// A random multiplier / shift: mostly 2^30 <= m < 2^31 with n 33..62 (the usual ratios), some
// small n (the exact 64-bit path), some m = 0 or small m.
inline void random_mn(std::mt19937& rng, int32_t* m, uint8_t* n, int typical_n) {
  const int kind = rnd(rng, 0, 9);
  if (kind == 0) {
    *m = 0;
  } else if (kind == 1) {
    *m = rnd(rng, 0, 1 << 20);
  } else {
    *m = int32_t((1u << 30) + uint32_t(rnd(rng, 0, (1 << 30) - 1)));
  }
  const int k2 = rnd(rng, 0, 9);
  if (k2 == 0)
    *n = uint8_t(rnd(rng, 0, 32));
  else if (k2 == 1)
    *n = uint8_t(rnd(rng, 33, 62));
  else
    *n = uint8_t(std::clamp(typical_n + rnd(rng, -3, 3), 0, 62));
}

}  // namespace ref8
