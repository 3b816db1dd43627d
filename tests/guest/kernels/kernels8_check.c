/*
 * The int8 kernels' fixed subset for the emulator (and, built natively, for the host
 * runtime): random convolution tiles (several input channels: the 4x4 SIMD step and its
 * remainders; one input channel; depthwise; kh x kw, strides, border padding, uint8 input,
 * fused pooling, input-channel splits, fused pooling over input-channel splits, shifts
 * below and above 33, 1..8 cores, both schemes; 1x1 and other tiles in one call with shifts
 * of 33 and more), pooling (max, average), add, linear, activation,
 * sigmoid and softmax cases, each compared bit for bit with a plain C99 reference of the int8
 * arithmetic (docs/arithmetic.md). Exit status: the number of failing cases (0 = all pass).
 */
#include "bk/bk8.h"
#include "rt/rt.h"

#define MAXE 8192

static uint32_t rng_state = 424242u;
static uint32_t rnd32(void) {
  uint32_t x = rng_state;
  x ^= x << 13;
  x ^= x >> 17;
  x ^= x << 5;
  return rng_state = x;
}
static int rnd(int lo, int hi) {
  return lo + (int)(rnd32() % (uint32_t)(hi - lo + 1));
}
static int imax(int a, int b) {
  return a > b ? a : b;
}
static int imin(int a, int b) {
  return a < b ? a : b;
}

/* ---- reference ------------------------------------------------------------------------- */
static int32_t requant(int64_t p, int n, int lo, int hi) {
  if (n > 0) p = (p + ((int64_t)1 << (n - 1))) >> n;
  return p < lo ? lo : p > hi ? hi : (int32_t)p;
}

static int16_t g_x[MAXE];
static int8_t g_w[MAXE];
static int32_t g_bias[64], g_m[64];
static uint8_t g_n[64];
static int16_t g_ref[MAXE], g_tmp[MAXE];

/* ---- running on the cluster ------------------------------------------------------------ */
typedef struct {
  int cores;
  rt_fn_t fn;
  void* arg;
} call_t;
static void on_cluster(void* p) {
  call_t* c = (call_t*)p;
  rt_team_fork(c->cores, c->fn, c->arg);
}
static void run_team(int cores, rt_fn_t fn, void* arg) {
  call_t c = {cores, fn, arg};
  rt_cluster_call(on_cluster, &c);
}

/* fast: shifts of 33 and more only (the requantisation the asm steps do themselves). */
static void random_mn(int32_t* m, uint8_t* n, int typ, int fast) {
  const int k = rnd(0, 9);
  *m = k == 0 ? 0 : k == 1 ? rnd(0, 1 << 20) : (int32_t)((1u << 30) + (rnd32() & 0x3FFFFFFFu));
  const int k2 = rnd(0, 7);
  *n = (uint8_t)(k2 == 0 && !fast ? rnd(0, 32) : imin(62, imax(fast ? 33 : 0, typ + rnd(-2, 2))));
}

static void random_clamp(int* lo, int* hi) {
  switch (rnd(0, 3)) {
    case 0:
      *lo = -128, *hi = 127;
      break;
    case 1:
      *lo = 0, *hi = 255;
      break;
    case 2:
      *lo = 0, *hi = rnd(1, 255);
      break;
    default:
      *lo = rnd(-128, 0), *hi = rnd(0, 127);
      break;
  }
}

/* kind 0: several input channels, 1: one input channel (5x5/2 + pool in most), 2: depthwise,
 * 3: depthwise 3x3/1 whole rows (the block kernel), 5: 1x1 in one call with shifts of 33 and
 * more (the 1x1 run: up to 24 input channels, any clamp, both input types), 6: as 0 in one call
 * without pooling, shifts of 33 and more (the row run) */
static int conv_case(int idx, int kind) {
  const int dw3 = kind == 3;
  if (dw3) kind = 2;
  const int run = kind == 5;
  /* kind 6: as 0 in one call, without pooling, shifts of 33 and more (the row run) */
  const int fastq = run || kind == 6;
  if (run || kind == 6) kind = 0;
  /* kind 4: several input channels, fused pooling, the channels in two or more calls */
  const int psplit = kind == 4;
  if (psplit) kind = 0;
  const int ks[] = {3, 1, 3, 5, 3, 1, 2, 4, 7, 3};
  const int kh = run ? 1 : dw3 ? 3 : kind == 1 ? (idx % 4 ? 5 : 3) : ks[idx % 10];
  const int kw = kind == 0 && !run && idx % 7 == 6 ? rnd(1, 5) : kh;
  const int s = run              ? 1 + (idx % 4 == 3)
                : dw3            ? 1
                : kind == 1      ? 2
                : rnd(0, 3) == 0 ? 1 + (idx & 1)
                                 : 1 + (idx / 10) % 2;
  const int ptop = run ? 0 : rnd(0, 2) ? (kh - 1) / 2 : rnd(0, kh - 1);
  const int pleft = run ? 0 : rnd(0, 2) ? (kw - 1) / 2 : rnd(0, kw - 1);
  const int pbot = run || rnd(0, 1) ? ptop : rnd(0, kh - 1);
  const int pright = run || rnd(0, 1) ? pleft : rnd(0, kw - 1);
  const int h = rnd(imax(psplit ? 2 * s + kh : 1, kh - ptop - pbot), 12),
            w = rnd(imax(psplit ? 2 * s + kw : 1, kw - pleft - pright), kind == 1 ? 40 : 20);
  const int cin = kind == 1 ? 1 : rnd(psplit ? 2 : 1, run ? 24 : kind == 2 ? 12 : 9);
  const int dm = kind == 2 && idx % 3 == 2 ? 2 : 1; /* depthwise channel multiplier */
  const int cout = kind == 2 ? cin * dm : rnd(run ? 4 : 1, run ? 16 : 12);
  const int dw = kind == 2, uns = kind == 1 ? 1 : rnd(0, 1);
  const int cores = 1 + idx % 8, scheme = (idx / 8) % 2;
  const int oh = (h + ptop + pbot - kh) / s + 1, ow = (w + pleft + pright - kw) / s + 1;
  const int wc = dw ? 1 : cin;
  int lo, hi;
  random_clamp(&lo, &hi);
  for (int i = 0; i < cin * h * w; ++i) g_x[i] = (int16_t)(uns ? rnd(0, 255) : rnd(-128, 127));
  for (int i = 0; i < cout * wc * kh * kw; ++i) g_w[i] = (int8_t)rnd(-127, 127);
  for (int i = 0; i < cout; ++i) g_bias[i] = rnd(-5000, 5000);
  /* sums: g_tmp holds nothing; the requantised conv output goes to g_ref */
  int typ = 0;
  {
    int64_t amax = 1;
    amax = (int64_t)wc * kh * kw * 255 * 127 / 8 + 5000;
    while ((1LL << typ) < amax) ++typ;
    typ += 24;
  }
  for (int i = 0; i < cout; ++i) random_mn(&g_m[i], &g_n[i], typ, fastq);
  for (int co = 0; co < cout; ++co)
    for (int oy = 0; oy < oh; ++oy)
      for (int ox = 0; ox < ow; ++ox) {
        uint32_t sum = (uint32_t)g_bias[co];
        for (int j = 0; j < wc; ++j) {
          const int ci = dw ? co / dm : j;
          for (int ky = 0; ky < kh; ++ky) {
            const int iy = oy * s - ptop + ky;
            if (iy < 0 || iy >= h) continue;
            for (int kx = 0; kx < kw; ++kx) {
              const int ix = ox * s - pleft + kx;
              if (ix < 0 || ix >= w) continue;
              sum += (uint32_t)(g_x[(ci * h + iy) * w + ix] *
                                g_w[((co * wc + j) * kh + ky) * kw + kx]);
            }
          }
        }
        g_ref[(co * oh + oy) * ow + ox] =
            (int16_t)requant((int64_t)(int32_t)sum * g_m[co], g_n[co], lo, hi);
      }
  int pk = 0, ps = 0, fh = oh, fw = ow;
  if (!fastq && (psplit || (kind == 1 ? rnd(0, 3) != 0 : rnd(0, 3) == 0)) && oh >= 3 && ow >= 3) {
    pk = kind == 1 || rnd(0, 1) ? 2 : 3;
    ps = psplit && rnd(0, 2) == 0 ? rnd(1, 3) : 2;
    for (int i = 0; i < cout * oh * ow; ++i) g_tmp[i] = g_ref[i];
    fh = (oh - pk) / ps + 1, fw = (ow - pk) / ps + 1;
    for (int c = 0; c < cout; ++c)
      for (int y = 0; y < fh; ++y)
        for (int x = 0; x < fw; ++x) {
          int m = -1000;
          for (int a = 0; a < pk; ++a)
            for (int b = 0; b < pk; ++b)
              m = imax(m, g_tmp[(c * oh + y * ps + a) * ow + x * ps + b]);
          g_ref[(c * fh + y) * fw + x] = (int16_t)m;
        }
  }
  const int whole = (dw3 && idx % 2 == 0) || rnd(0, 1);
  const int r0 = rnd(0, fh - 1), r1 = rnd(r0 + 1, fh);
  const int q0 = whole ? 0 : rnd(0, fw - 1), q1 = whole ? fw : rnd(q0 + 1, fw);
  const int g0 = whole ? 0 : rnd(0, cout / dm - 1), g1 = whole ? cout / dm : rnd(g0 + 1, cout / dm);
  const int co0 = dm * g0, co1 = dm * g1;
  const int tco = co1 - co0;
  int cr0 = r0, cr1 = r1, cq0 = q0, cq1 = q1;
  if (pk) cr0 = r0 * ps, cr1 = (r1 - 1) * ps + pk, cq0 = q0 * ps, cq1 = (q1 - 1) * ps + pk;
  const int ya = cr0 * s - ptop, yb = (cr1 - 1) * s - ptop + kh;
  const int xa = cq0 * s - pleft, xb = (cq1 - 1) * s - pleft + kw;
  const int iy0 = imax(0, ya), iy1 = imin(h, yb), ix0 = imax(0, xa), ix1 = imin(w, xb);
  const int th = iy1 - iy0, tw = ix1 - ix0, toh = cr1 - cr0, tow = cq1 - cq0;
  const int fth = r1 - r0, ftw = q1 - q0;
  const int tcin = dw ? tco / dm : cin, tci0 = dw ? g0 : 0;
  const int split = fastq                                ? tcin
                    : psplit                             ? rnd(1, cin - 1)
                    : !pk && !dw && cin > 1 && rnd(0, 1) ? rnd(1, cin - 1)
                                                         : tcin;
  if (psplit && (!pk || split >= cin)) {
    rt_printf("conv case %d: not a pooled split\n", idx);
    return 1;
  }
  rt_l1_free_all();
  uint8_t* out = (uint8_t*)rt_l1_alloc((uint32_t)(tco * fth * ftw + 4));
  int32_t* acc = (int32_t*)rt_l1_alloc((uint32_t)(tco * toh * tow * 4 + 4));
  int fails = 0;
  for (int c0 = 0; c0 < tcin; c0 = c0 + split < tcin ? c0 + split : tcin) {
    const int c1 = c0 + split < tcin ? c0 + split : tcin, tc = c1 - c0, twc = dw ? 1 : tc;
    uint8_t* tin = (uint8_t*)rt_l1_alloc((uint32_t)(tc * th * tw + 4));
    int8_t* twt = (int8_t*)rt_l1_alloc((uint32_t)(tco * twc * kh * kw + 4));
    for (int ci = 0; ci < tc; ++ci)
      for (int y = 0; y < th; ++y)
        for (int x = 0; x < tw; ++x)
          tin[(ci * th + y) * tw + x] =
              (uint8_t)g_x[((tci0 + c0 + ci) * h + iy0 + y) * w + ix0 + x];
    for (int co = 0; co < tco; ++co)
      for (int j = 0; j < twc; ++j)
        for (int t = 0; t < kh * kw; ++t)
          twt[(co * twc + j) * kh * kw + t] =
              g_w[((co0 + co) * wc + (dw ? 0 : c0 + j)) * kh * kw + t];
    bk8_conv_args_t a = {0};
    a.in = tin;
    a.w = twt;
    a.bias = g_bias + co0;
    a.q.m = g_m + co0;
    a.q.n = g_n + co0;
    a.q.lo = (int16_t)lo;
    a.q.hi = (int16_t)hi;
    a.out = out;
    a.cin = (uint16_t)tc;
    a.in_h = (uint16_t)th;
    a.in_w = (uint16_t)tw;
    a.cout = (uint16_t)tco;
    a.out_h = (uint16_t)toh;
    a.out_w = (uint16_t)tow;
    a.kh = (uint8_t)kh;
    a.kw = (uint8_t)kw;
    a.stride_h = a.stride_w = (uint8_t)s;
    a.pad_top = (uint8_t)(iy0 - ya);
    a.pad_bottom = (uint8_t)(yb - iy1);
    a.pad_left = (uint8_t)(ix0 - xa);
    a.pad_right = (uint8_t)(xb - ix1);
    a.in_unsigned = (uint8_t)uns;
    a.depthwise = (uint8_t)dw;
    a.scheme = (uint8_t)scheme;
    a.first = c0 == 0;
    a.last = c1 == tcin;
    a.pool_k = (uint8_t)pk;
    a.pool_stride = (uint8_t)ps;
    a.nb_cores = (uint8_t)cores;
    a.acc = (a.first && a.last) ? 0 : acc;
    if (rnd(0, 1)) {
      int8_t* pw = (int8_t*)rt_l1_alloc(bk8_conv_packed_weights_size(&a) + 4u);
      if (pw && bk8_conv_pack_weights(&a, twt, pw) == BK_OK) a.w = pw, a.w_packed = 1;
    }
    const uint32_t sz = bk8_conv_buffer_size(&a);
    a.scratch = sz ? rt_l1_alloc(sz) : 0;
    if (sz && !a.scratch) {
      rt_printf("conv8 case %d: scratch of %u B does not fit, skipped\n", idx, sz);
      return 0;
    }
    const int st = bk8_conv_check(&a);
    if (st != BK_OK) {
      rt_printf("conv8 case %d: check failed %d\n", idx, st);
      return 1;
    }
    run_team(cores, bk8_conv, &a);
  }
  for (int co = 0; co < tco; ++co)
    for (int y = 0; y < fth; ++y)
      for (int x = 0; x < ftw; ++x) {
        const int e = g_ref[((co0 + co) * fh + r0 + y) * fw + q0 + x];
        const uint8_t gb = out[(co * fth + y) * ftw + x];
        const int g = lo < 0 ? (int)(int8_t)gb : (int)gb;
        if (e != g && fails++ < 3)
          rt_printf(
              "conv8 case %d (kind %d k%dx%d s%d cin%d cout%d pool%d cores%d scheme%d n%d) tile "
              "%dx%d co %d..%d: co %d "
              "y %d x %d expected %d got %d\n",
              idx, kind, kh, kw, s, cin, cout, pk, cores, scheme, g_n[co0 + co], toh, tow, co0, co1,
              co, y, x, e, g);
      }
  return fails != 0;
}

static int small_cases(int idx) {
  const int cores = 1 + idx % 8, n = rnd(1, 900), uns = idx & 1;
  int fails = 0;
  rt_l1_free_all();
  uint8_t* x = (uint8_t*)rt_l1_alloc((uint32_t)n + 4);
  uint8_t* y = (uint8_t*)rt_l1_alloc((uint32_t)n + 4);
  uint8_t* z = (uint8_t*)rt_l1_alloc((uint32_t)n + 4);
  for (int i = 0; i < n; ++i) x[i] = (uint8_t)rnd(0, 255), y[i] = (uint8_t)rnd(0, 255);
  /* add */
  bk8_add_args_t e = {0};
  e.in = x, e.in2 = y, e.out = z, e.n = (uint32_t)n, e.in_unsigned = (uint8_t)uns;
  e.ma = rnd(1 << 29, 1 << 30), e.mb = rnd(1 << 29, 1 << 30), e.sh = (uint8_t)rnd(28, 34);
  e.lo = uns ? 0 : -128, e.hi = 127;
  run_team(cores, bk8_add, &e);
  for (int i = 0; i < n; ++i) {
    const int32_t a = uns ? x[i] : (int8_t)x[i], b = (int8_t)y[i];
    const int32_t v = requant((int64_t)a * e.ma + (int64_t)b * e.mb, e.sh, e.lo, e.hi);
    if ((e.lo < 0 ? (int)(int8_t)z[i] : (int)z[i]) != v) ++fails;
  }
  /* linear: nin = n, nout small, over outputs or inputs */
  const int nout = rnd(1, 6);
  int8_t* wt = (int8_t*)rt_l1_alloc((uint32_t)(nout * n) + 4);
  uint8_t* o = (uint8_t*)rt_l1_alloc(16);
  for (int i = 0; i < nout * n; ++i) wt[i] = (int8_t)rnd(-127, 127);
  for (int j = 0; j < nout; ++j) random_mn(&g_m[j], &g_n[j], 46, 0), g_bias[j] = rnd(-9999, 9999);
  bk8_linear_args_t l = {0};
  l.in = y;
  l.w = wt;
  l.bias = g_bias;
  l.q.m = g_m, l.q.n = g_n, l.q.lo = -128, l.q.hi = 127;
  l.out = o;
  l.nin = (uint32_t)n;
  l.w_stride = (uint32_t)n;
  l.nout = (uint16_t)nout;
  l.in_unsigned = (uint8_t)uns;
  l.scheme = (uint8_t)((idx / 8) & 1);
  l.first = l.last = 1;
  l.nb_cores = (uint8_t)cores;
  const uint32_t sz = bk8_linear_buffer_size(&l);
  l.scratch = sz ? rt_l1_alloc(sz) : 0;
  run_team(cores, bk8_linear, &l);
  for (int j = 0; j < nout; ++j) {
    uint32_t acc = (uint32_t)g_bias[j];
    for (int i = 0; i < n; ++i)
      acc += (uint32_t)((uns ? (int)y[i] : (int)(int8_t)y[i]) * wt[j * n + i]);
    if ((int8_t)o[j] != requant((int64_t)(int32_t)acc * g_m[j], g_n[j], -128, 127)) ++fails;
  }
  /* max-pool 2x2/2 and 3x3/2 on a c x 9 x 11 map */
  const int c = rnd(1, 6), ph = 9, pw = 11, k = 2 + (idx & 1), oh = (ph - k) / 2 + 1,
            ow = (pw - k) / 2 + 1;
  bk8_pool_args_t p = {0};
  p.in = x, p.out = z, p.c = (uint16_t)imin(c, n / (ph * pw) > 0 ? n / (ph * pw) : 0);
  if (p.c > 0) {
    p.in_h = ph, p.in_w = pw, p.out_h = (uint16_t)oh, p.out_w = (uint16_t)ow;
    p.kh = p.kw = (uint8_t)k, p.sh = p.sw = 2;
    p.in_unsigned = (uint8_t)uns, p.scheme = (uint8_t)((idx / 8) & 1), p.q.lo = uns ? 0 : -128,
    p.q.hi = 127;
    run_team(cores, bk8_pool, &p);
    for (int ch = 0; ch < p.c; ++ch)
      for (int yy = 0; yy < oh; ++yy)
        for (int xx = 0; xx < ow; ++xx) {
          int m = -1000;
          for (int a = 0; a < k; ++a)
            for (int b = 0; b < k; ++b) {
              const uint8_t v = x[(ch * ph + 2 * yy + a) * pw + 2 * xx + b];
              m = imax(m, uns ? (int)v : (int)(int8_t)v);
            }
          m = imin(imax(m, p.q.lo), p.q.hi);
          const uint8_t g = z[(ch * oh + yy) * ow + xx];
          if ((uns ? (int)g : (int)(int8_t)g) != m) ++fails;
        }
  }
  /* average pool 3x3/2 with a padded border, count_include_pad or not */
  if (p.c > 0) {
    int32_t am[10];
    uint8_t an[10];
    for (int j = 1; j <= 9; ++j) random_mn(&am[j], &an[j], 33, 0);
    p.kind = BK8_POOL_AVG, p.kh = p.kw = 3, p.sh = p.sw = 2, p.pad_top = p.pad_left = 1;
    p.pad_bottom = p.pad_right = (uint8_t)(idx & 1);
    p.count_include_pad = (uint8_t)((idx >> 1) & 1);
    p.out_h = (uint16_t)((ph + 1 + (idx & 1) - 3) / 2 + 1);
    p.out_w = (uint16_t)((pw + 1 + (idx & 1) - 3) / 2 + 1);
    p.q.m = am, p.q.n = an;
    run_team(cores, bk8_pool, &p);
    for (int ch = 0; ch < p.c; ++ch)
      for (int yy = 0; yy < p.out_h; ++yy)
        for (int xx = 0; xx < p.out_w; ++xx) {
          int sum = 0, taps = 0;
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
              const int iy = 2 * yy - 1 + a, ix = 2 * xx - 1 + b;
              if (iy < 0 || iy >= ph || ix < 0 || ix >= pw) continue;
              const uint8_t v = x[(ch * ph + iy) * pw + ix];
              sum += uns ? (int)v : (int)(int8_t)v, ++taps;
            }
          const int cnt = p.count_include_pad ? 9 : taps;
          const int ev = requant((int64_t)sum * am[cnt], an[cnt], p.q.lo, p.q.hi);
          const uint8_t g = z[(ch * p.out_h + yy) * p.out_w + xx];
          if ((p.q.lo < 0 ? (int)(int8_t)g : (int)g) != ev) ++fails;
        }
  }
  /* LeakyRelu / requantise, sigmoid, softmax over c channels at 9 positions */
  {
    bk8_act_args_t t = {0};
    t.in = y, t.out = z, t.n = (uint32_t)n, t.kind = (uint8_t)(idx & 1),
    t.in_unsigned = (uint8_t)uns;
    t.neg_negate = (uint8_t)((idx >> 2) & 1);
    random_mn(&t.m, &t.sh, 30, 0);
    random_mn(&t.mn, &t.shn, 32, 0);
    t.lo = -128, t.hi = 127;
    run_team(cores, bk8_act, &t);
    for (int i = 0; i < n; ++i) {
      const int q = uns ? (int)y[i] : (int)(int8_t)y[i];
      int ev;
      if (t.kind == BK8_ACT_LEAKY && q < 0) {
        int64_t v = (int64_t)q * t.mn;
        if (t.shn) v = (v + ((int64_t)1 << (t.shn - 1))) >> t.shn;
        if (t.neg_negate) v = -v;
        ev = v < -128 ? -128 : v > 127 ? 127 : (int)v;
      } else {
        ev = requant((int64_t)q * t.m, t.sh, -128, 127);
      }
      if ((int8_t)z[i] != ev) ++fails;
    }
    static uint8_t table[256];
    static uint32_t ex[256];
    for (int i = 0; i < 256; ++i) table[i] = (uint8_t)rnd(0, 255);
    ex[0] = 65536;
    for (int i = 1; i < 256; ++i) ex[i] = (uint32_t)rnd(0, (int)ex[i - 1]);
    bk8_sigmoid_args_t sg = {y, z, table, (uint32_t)n, (uint8_t)uns};
    run_team(cores, bk8_sigmoid, &sg);
    for (int i = 0; i < n; ++i)
      if (z[i] != table[(uint8_t)(y[i] + (uns ? 0 : 128))]) ++fails;
    const int sc = imax(1, n / 9);
    bk8_softmax_args_t sm = {x, z, ex, (uint32_t)sc, 9u, (uint8_t)uns};
    run_team(cores, bk8_softmax, &sm);
    for (int pos = 0; pos < 9; ++pos) {
      int mx = -1000;
      for (int ch = 0; ch < sc; ++ch)
        mx = imax(mx, uns ? (int)x[ch * 9 + pos] : (int)(int8_t)x[ch * 9 + pos]);
      uint32_t sum = 0;
      for (int ch = 0; ch < sc; ++ch)
        sum += ex[mx - (uns ? (int)x[ch * 9 + pos] : (int)(int8_t)x[ch * 9 + pos])];
      const uint64_t inv = ((uint64_t)1 << 47) / sum;
      for (int ch = 0; ch < sc; ++ch) {
        const uint64_t v =
            ((uint64_t)ex[mx - (uns ? (int)x[ch * 9 + pos] : (int)(int8_t)x[ch * 9 + pos])] * inv +
             ((uint64_t)1 << 38)) >>
            39;
        if (z[ch * 9 + pos] != (v > 255 ? 255 : v)) ++fails;
      }
    }
  }
  if (fails) rt_printf("small8 case %d: %d mismatches\n", idx, fails);
  return fails != 0;
}

int main(void) {
  int fails = 0, n = 0;
  for (int i = 0; i < 120; ++i, ++n) fails += conv_case(i, 0);
  for (int i = 0; i < 40; ++i, ++n) fails += conv_case(i, 1);
  for (int i = 0; i < 40; ++i, ++n) fails += conv_case(i, 2);
  for (int i = 0; i < 48; ++i, ++n) fails += conv_case(i, 3);
  for (int i = 0; i < 40; ++i, ++n) fails += conv_case(i, 4);
  for (int i = 0; i < 16; ++i, ++n) fails += small_cases(i);
  for (int i = 0; i < 64; ++i, ++n) fails += conv_case(i, 5);
  for (int i = 0; i < 64; ++i, ++n) fails += conv_case(i, 6);
  rt_printf("kernels8_check: %d of %d cases failed\n", fails, n);
  return fails;
}
