/*
 * The kernels' fixed subset for the emulator (and, built natively, for the host runtime):
 * random convolution tiles (k 1/3/5/any, stride 1/2, border padding, both modes, fused
 * pooling, input-channel splits, 1..8 cores, both schemes; then one-input-channel tiles with
 * an even stride; then fused pooling over input-channel splits), max-pool, add, ReLU and linear
 * cases, each compared bit for bit with a plain C99 copy of the reference ops
 * (autotiler/ref/ops.cc). Exit status: the number of failing cases (0 = all pass).
 */
#include "bk/bk.h"
#include "rt/rt.h"

#define MAXE 8192

static uint32_t rng_state = 12345u;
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
static int16_t rnd16(int range) {
  return (int16_t)rnd(-range, range);
}

/* ---- reference (whole layer), as autotiler/ref/ops.cc ---------------------------------- */
static int32_t wadd(int32_t a, int32_t b) {
  return (int32_t)((uint32_t)a + (uint32_t)b);
}
static int32_t wshl(int32_t a, int n) {
  return (int32_t)((uint32_t)a << n);
}
static int16_t sat16(int32_t v) {
  return (int16_t)(v < -32768 ? -32768 : v > 32767 ? 32767 : v);
}
static int32_t round_shift(int32_t v, int n) {
  return n ? wadd(v, 1 << (n - 1)) >> n : v;
}

static void ref_conv(const int16_t* in, int cin, int h, int w, const int16_t* wt,
                     const int16_t* bias, int cout, int k, int s, int pad, int n, int mode,
                     int16_t* out, int* oh, int* ow) {
  *oh = (h + 2 * pad - k) / s + 1;
  *ow = (w + 2 * pad - k) / s + 1;
  for (int co = 0; co < cout; ++co)
    for (int oy = 0; oy < *oh; ++oy)
      for (int ox = 0; ox < *ow; ++ox) {
        int32_t st = mode == BK_MODE_INT32 ? wshl(bias[co], n) : bias[co];
        for (int ci = 0; ci < cin; ++ci) {
          int32_t dot = 0;
          for (int ky = 0; ky < k; ++ky) {
            int iy = oy * s - pad + ky;
            if (iy < 0 || iy >= h) continue;
            for (int kx = 0; kx < k; ++kx) {
              int ix = ox * s - pad + kx;
              if (ix < 0 || ix >= w) continue;
              dot = wadd(dot, (int32_t)in[(ci * h + iy) * w + ix] *
                                  wt[((co * cin + ci) * k + ky) * k + kx]);
            }
          }
          st =
              mode == BK_MODE_INT32 ? wadd(st, dot) : sat16(round_shift(wadd(wshl(st, n), dot), n));
        }
        if (mode == BK_MODE_INT32) st = sat16(round_shift(st, n));
        out[(co * *oh + oy) * *ow + ox] = (int16_t)st;
      }
}

static void ref_pool(const int16_t* in, int c, int h, int w, int k, int s, int16_t* out, int* oh,
                     int* ow) {
  *oh = (h - k) / s + 1;
  *ow = (w - k) / s + 1;
  for (int ch = 0; ch < c; ++ch)
    for (int y = 0; y < *oh; ++y)
      for (int x = 0; x < *ow; ++x) {
        int16_t m = -32768;
        for (int ky = 0; ky < k; ++ky)
          for (int kx = 0; kx < k; ++kx) {
            int16_t v = in[(ch * h + y * s + ky) * w + x * s + kx];
            if (v > m) m = v;
          }
        out[(ch * *oh + y) * *ow + x] = m;
      }
}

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

static int16_t g_in[MAXE], g_w[MAXE], g_bias[64], g_ref[MAXE], g_tmp[MAXE];

static int imax(int a, int b) {
  return a > b ? a : b;
}
static int imin(int a, int b) {
  return a < b ? a : b;
}

/* one_ch: one input channel, even stride, wider maps; half of them DroNet's first layer (k 5,
 * stride 2, pool 2x2/2: the block kernel of conv_c1.c), the others the kx pairs of conv_hwc.c. */
static int conv_case(int idx, int one_ch) {
  const int ks[] = {1, 3, 3, 5, 3, 1, 5, 2, 4, 7}, c1_ks[] = {5, 5, 3, 7};
  /* one_ch 2, the sweep: per_input_channel 3x3 whole rows, every output width up to 30
   * (stride 1) / 16 (stride 2): every column-block length of the run kernels. */
  const int sweep = one_ch == 2;
  if (sweep) one_ch = 0;
  /* one_ch 3: fused pooling with the input channels in two or more calls. */
  const int psplit = one_ch == 3;
  if (psplit) one_ch = 0;
  const int k = sweep ? 3 : one_ch ? c1_ks[idx % 4] : ks[idx % 10];
  const int s = sweep            ? 1 + (idx & 1)
                : one_ch         ? (idx % 5 == 4 ? 4 : 2)
                : rnd(0, 3) == 0 ? 1 + (idx & 1)
                                 : 1 + (idx / 10) % 2;
  const int pad = sweep ? 1 : rnd(0, 2) ? (k - 1) / 2 : rnd(0, k - 1);
  const int lo = imax(1, k - 2 * pad);
  const int sw = s == 1 ? 1 + (idx / 2) % 30 : 2 * (1 + (idx / 2) % 16) - rnd(0, 1);
  const int plo = psplit ? imax(lo, 2 * s + k) : lo; /* 3 conv rows and columns to pool */
  const int h = rnd(plo, plo + (one_ch ? 20 : 9));
  const int w = sweep ? sw : rnd(plo, plo + (one_ch ? 50 : 20));
  const int cin = one_ch ? 1 : rnd(psplit ? 2 : 1, psplit ? 11 : 7), cout = rnd(1, 12);
  const int n = rnd(0, 9) == 0 ? rnd(0, 31) : rnd(0, 15);
  const int mode = sweep ? 0 : idx & 1, relu = rnd(0, 1), cores = 1 + idx % 8;
  const int scheme = (idx / 8) % 2;
  const int range = rnd(0, 3) == 0 ? 32767 : rnd(1, 600);
  int pk = 0, ps = 0;
  int oh, ow;
  for (int i = 0; i < cin * h * w; ++i) g_in[i] = rnd16(range);
  for (int i = 0; i < cout * cin * k * k; ++i) g_w[i] = rnd16(range);
  for (int i = 0; i < cout; ++i) g_bias[i] = rnd16(range);
  ref_conv(g_in, cin, h, w, g_w, g_bias, cout, k, s, pad, n, mode, g_ref, &oh, &ow);
  if (relu)
    for (int i = 0; i < cout * oh * ow; ++i) g_ref[i] = g_ref[i] < 0 ? 0 : g_ref[i];
  int fh = oh, fw = ow;
  /* 5x5/2 one-channel cases: the 2x2/2 pool (the block kernel), the first ones whole tiles. */
  const int dronet = one_ch && k == 5 && s == 2;
  if (!sweep && (psplit || dronet || (one_ch ? rnd(0, 3) != 0 : rnd(0, 3) == 0)) && oh >= 3 &&
      ow >= 3) {
    pk = dronet || (one_ch && rnd(0, 3)) ? 2 : rnd(2, 3);
    ps = psplit && rnd(0, 2) == 0 ? rnd(1, 3) : 2;
    for (int i = 0; i < cout * oh * ow; ++i) g_tmp[i] = g_ref[i];
    ref_pool(g_tmp, cout, oh, ow, pk, ps, g_ref, &fh, &fw);
  }
  /* The tile: a random box of the final output, its input rows/cols and border padding. */
  /* Half of the tiles are whole rows and all channels, so that the blocked SIMD kernels
   * (4 channels x 2 pixels, runs of 8 pixels) see long runs. */
  const int whole = sweep || (dronet && idx < 32) || rnd(0, 1);
  const int r0 = rnd(0, fh - 1), r1 = rnd(r0 + 1, fh);
  const int q0 = whole ? 0 : rnd(0, fw - 1), q1 = whole ? fw : rnd(q0 + 1, fw);
  const int co0 = whole ? 0 : rnd(0, cout - 1), co1 = whole ? cout : rnd(co0 + 1, cout);
  const int tco = co1 - co0;
  int cr0 = r0, cr1 = r1, cq0 = q0, cq1 = q1;
  if (pk) cr0 = r0 * ps, cr1 = (r1 - 1) * ps + pk, cq0 = q0 * ps, cq1 = (q1 - 1) * ps + pk;
  const int ya = cr0 * s - pad, yb = (cr1 - 1) * s - pad + k;
  const int xa = cq0 * s - pad, xb = (cq1 - 1) * s - pad + k;
  const int iy0 = imax(0, ya), iy1 = imin(h, yb), ix0 = imax(0, xa), ix1 = imin(w, xb);
  const int th = iy1 - iy0, tw = ix1 - ix0, toh = cr1 - cr0, tow = cq1 - cq0;
  const int fth = r1 - r0, ftw = q1 - q0;
  const int packed = rnd(0, 1);
  const int split = psplit ? rnd(1, cin - 1) : !pk && cin > 1 && rnd(0, 1) ? rnd(1, cin - 1) : cin;

  if (psplit && (!pk || split >= cin)) {
    rt_printf("conv case %d: not a pooled split\n", idx);
    return 1;
  }
  rt_l1_free_all();
  int16_t* out = (int16_t*)rt_l1_alloc((uint32_t)(tco * fth * ftw * 2 + 4));
  int32_t* acc = (int32_t*)rt_l1_alloc((uint32_t)(tco * toh * tow * 4 + 4));
  int fails = 0;
  for (int c0 = 0; c0 < cin; c0 = c0 + split < cin ? c0 + split : cin) {
    const int c1 = c0 + split < cin ? c0 + split : cin, tc = c1 - c0;
    int16_t* tin = (int16_t*)rt_l1_alloc((uint32_t)(tc * th * tw * 2 + 4));
    int16_t* twt = (int16_t*)rt_l1_alloc((uint32_t)(tco * tc * k * k * 2 + 4));
    for (int ci = 0; ci < tc; ++ci)
      for (int y = 0; y < th; ++y)
        for (int x = 0; x < tw; ++x)
          tin[(ci * th + y) * tw + x] = g_in[((c0 + ci) * h + iy0 + y) * w + ix0 + x];
    for (int co = 0; co < tco; ++co)
      for (int ci = 0; ci < tc; ++ci)
        for (int t = 0; t < k * k; ++t)
          twt[(co * tc + ci) * k * k + t] = g_w[((co0 + co) * cin + c0 + ci) * k * k + t];
    bk_conv_args_t a = {0};
    a.in = tin;
    a.w = twt;
    a.bias = g_bias + co0;
    a.out = out;
    a.cin = (uint16_t)tc;
    a.in_h = (uint16_t)th;
    a.in_w = (uint16_t)tw;
    a.cout = (uint16_t)tco;
    a.out_h = (uint16_t)toh;
    a.out_w = (uint16_t)tow;
    a.k = (uint8_t)k;
    a.stride = (uint8_t)s;
    a.pad_top = (uint8_t)(iy0 - ya);
    a.pad_bottom = (uint8_t)(yb - iy1);
    a.pad_left = (uint8_t)(ix0 - xa);
    a.pad_right = (uint8_t)(xb - ix1);
    a.shift = (uint8_t)n;
    a.mode = (uint8_t)mode;
    a.scheme = (uint8_t)scheme;
    a.first = c0 == 0;
    a.last = c1 == cin;
    a.relu = (uint8_t)relu;
    a.pool_k = (uint8_t)pk;
    a.pool_stride = (uint8_t)ps;
    a.nb_cores = (uint8_t)cores;
    a.acc = (a.first && a.last) ? 0 : acc;
    if (packed) {
      int16_t* pw = (int16_t*)rt_l1_alloc(bk_conv_packed_weights_size(&a) * 2u);
      if (pw && bk_conv_pack_weights(&a, twt, pw) == BK_OK) a.w = pw, a.w_packed = 1;
    }
    uint32_t sz = bk_conv_buffer_size(&a);
    a.scratch = sz ? rt_l1_alloc(sz) : 0;
    if (sz && !a.scratch) {
      rt_printf("conv case %d: scratch of %u B does not fit, skipped\n", idx, sz);
      return 0;
    }
    int st = bk_conv_check(&a);
    if (st != BK_OK) {
      rt_printf("conv case %d: check failed %d\n", idx, st);
      return 1;
    }
    run_team(cores, bk_conv_q16, &a);
  }
  for (int co = 0; co < tco; ++co)
    for (int y = 0; y < fth; ++y)
      for (int x = 0; x < ftw; ++x) {
        int16_t e = g_ref[((co0 + co) * fh + r0 + y) * fw + q0 + x];
        int16_t g = out[(co * fth + y) * ftw + x];
        if (e != g && fails++ < 3)
          rt_printf(
              "conv case %d (k%d s%d cin%d cout%d mode%d pool%d cores%d scheme%d n%d): "
              "co %d y %d x %d expected %d got %d\n",
              idx, k, s, cin, cout, mode, pk, cores, scheme, n, co, y, x, e, g);
      }
  return fails != 0;
}

static int small_cases(int idx) {
  const int cores = 1 + idx % 8;
  const int n = rnd(1, 900);
  int fails = 0;
  rt_l1_free_all();
  int16_t* x = (int16_t*)rt_l1_alloc((uint32_t)n * 2 + 4);
  int16_t* y = (int16_t*)rt_l1_alloc((uint32_t)n * 2 + 4);
  int16_t* z = (int16_t*)rt_l1_alloc((uint32_t)n * 2 + 4);
  for (int i = 0; i < n; ++i) x[i] = g_in[i] = rnd16(32767), y[i] = g_w[i] = rnd16(32767);
  bk_eltwise_args_t e = {x, y, z, (uint32_t)n, (uint8_t)(idx & 1)};
  run_team(cores, bk_add_q16, &e);
  for (int i = 0; i < n; ++i) {
    int32_t v = sat16((int32_t)g_in[i] + g_w[i]);
    if ((idx & 1) && v < 0) v = 0;
    if (z[i] != v) ++fails;
  }
  bk_eltwise_args_t r = {x, 0, x, (uint32_t)n, 0};
  run_team(cores, bk_relu_q16, &r);
  for (int i = 0; i < n; ++i)
    if (x[i] != (g_in[i] < 0 ? 0 : g_in[i])) ++fails;
  /* linear: nin = n, nout small, over outputs or inputs */
  const int nout = rnd(1, 4), sh = rnd(0, 15);
  int16_t* wt = (int16_t*)rt_l1_alloc((uint32_t)(nout * n) * 2 + 4);
  int16_t* o = (int16_t*)rt_l1_alloc(16);
  for (int i = 0; i < nout * n; ++i) wt[i] = rnd16(300);
  bk_linear_args_t l = {0};
  l.in = y;
  l.w = wt;
  l.bias = g_bias;
  l.out = o;
  l.nin = (uint32_t)n;
  l.w_stride = (uint32_t)n;
  l.nout = (uint16_t)nout;
  l.shift = (uint8_t)sh;
  l.scheme = (uint8_t)((idx / 8) & 1);
  l.first = l.last = 1;
  l.nb_cores = (uint8_t)cores;
  uint32_t sz = bk_linear_buffer_size(&l);
  l.scratch = sz ? rt_l1_alloc(sz) : 0;
  run_team(cores, bk_linear_q16, &l);
  for (int j = 0; j < nout; ++j) {
    int32_t acc = wshl(g_bias[j], sh);
    for (int i = 0; i < n; ++i) acc = wadd(acc, (int32_t)y[i] * wt[j * n + i]);
    if (o[j] != sat16(round_shift(acc, sh))) ++fails;
  }
  if (fails) rt_printf("small case %d: %d mismatches\n", idx, fails);
  return fails != 0;
}

int main(void) {
  int fails = 0, n = 0;
  for (int i = 0; i < 200; ++i, ++n) fails += conv_case(i, 0);
  for (int i = 0; i < 64; ++i, ++n) fails += conv_case(i, 1);
  /* int32, spatial scheme, 8 and 6 cores: the team's shares of the (block of 4 channels,
   * pixel) plane start and end inside blocks and rows. */
  for (int i = 0; i < 24; ++i, ++n) fails += conv_case(16 * i + (i & 1 ? 13 : 15), 0);
  for (int i = 0; i < 92; ++i, ++n) fails += conv_case(i, 2);
  /* Fused pooling over a K_in split: the state in acc, pooled by the last call. */
  for (int i = 0; i < 48; ++i, ++n) fails += conv_case(i, 3);
  for (int i = 0; i < 16; ++i, ++n) fails += small_cases(i);
  rt_printf("kernels_check: %d of %d cases failed\n", fails, n);
  return fails;
}
