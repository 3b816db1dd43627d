/*
 * Benchmark of the int8 convolution kernels (bk8_conv) on every convolution layer shape of
 * PULP-DroNet v2 (the DroNet topology: 5x5/2 + pool on 200x200, 3x3/2 and 3x3/1 at 32, 64
 * and 128 channels, 1x1/2 bypasses) plus a depthwise 3x3 and a pointwise 1x1 shape, on 1
 * core and on 8 cores, both parallel schemes, compared in the same run with the Fixed16
 * kernels (bk_conv_q16, int32 and per_input_channel modes, feature scheme) on the same
 * shapes. Each layer is computed as a sequence of L1-sized tiles (the largest volume that
 * fits L1_BUDGET bytes with its buffers and scratch, weights packed ahead) with all data in
 * L1 (no DMA). Cycles: cluster core 0's cycle counter around each tile's rt_team_fork (fork,
 * re-layout, barrier included), summed over the tiles. int8 data as in v2: uint8 inputs
 * (camera pixels, outputs of Clip(0,6)), int8 weights, per-channel requantisation.
 * Run: gap8-emu -q BUILD/gap8/tests/guest/kernels/bk_bench8_conv.elf (docs/bench-kernels.md).
 * -DBENCH_QUICK (bk_bench8_conv_quick, ctest bk_bench8_conv_quick_emu): layers 3, 13 and 91,
 * int8 only, exit status = the rows below the targets.
 */
#include "bk/bk.h"
#include "bk/bk8.h"
#include "rt/rt.h"

#define L1_BUDGET 55000u

typedef struct {
  int id, cin, h, w, cout, k, s, pad, pool, dw;
  const char* name;
} layer_t;

static const layer_t layers[] = {
    {0, 1, 200, 200, 32, 5, 2, 2, 2, 0, "conv 5x5/2 + pool 2x2"},
    {2, 32, 50, 50, 32, 3, 2, 1, 0, 0, "conv 3x3/2"},
    {3, 32, 25, 25, 32, 3, 1, 1, 0, 0, "conv 3x3/1"},
    {4, 32, 50, 50, 32, 1, 2, 0, 0, 0, "conv 1x1/2"},
    {7, 32, 25, 25, 64, 3, 2, 1, 0, 0, "conv 3x3/2"},
    {8, 64, 13, 13, 64, 3, 1, 1, 0, 0, "conv 3x3/1"},
    {9, 32, 25, 25, 64, 1, 2, 0, 0, 0, "conv 1x1/2"},
    {12, 64, 13, 13, 128, 3, 2, 1, 0, 0, "conv 3x3/2"},
    {13, 128, 7, 7, 128, 3, 1, 1, 0, 0, "conv 3x3/1"},
    {14, 64, 13, 13, 128, 1, 2, 0, 0, 0, "conv 1x1/2"},
    {90, 64, 25, 25, 64, 3, 1, 1, 0, 1, "depthwise 3x3/1"},
    {91, 64, 25, 25, 64, 1, 1, 0, 0, 0, "pointwise 1x1/1"},
    {92, 64, 26, 26, 64, 3, 1, 1, 2, 0, "conv 3x3/1 + pool 2x2"},
};
#define NLAYERS (sizeof layers / sizeof layers[0])

/* kinds: 0 int8, 1 Fixed16 int32, 2 Fixed16 per_input_channel */
typedef struct {
  int rows, co, ci;
} tiling_t;

typedef struct {
  const layer_t* l;
  int kind, scheme, cores;
  tiling_t t;
  uint8_t* l1;
  uint32_t cycles;
  int region; /* gap8-emu --stats region: "L<id> <kernels> <scheme> <cores>" */
  const char* name;
} job_t;

static int32_t g_m[128];
static uint8_t g_n[128];

static int conv_oh(const layer_t* l) {
  return (l->h + 2 * l->pad - l->k) / l->s + 1;
}
static int final_h(const layer_t* l) {
  const int oh = conv_oh(l);
  return l->pool ? (oh - l->pool) / l->pool + 1 : oh;
}

#define TAKE(p, bytes)                     \
  do {                                     \
    if (l1) p = (void*)(l1 + off);         \
    off += ((uint32_t)(bytes) + 7u) & ~7u; \
  } while (0)

/* The tile's geometry: conv rows, input rows and their padding. */
typedef struct {
  int cr0, cr1, ir0, ih, pt, pb, co, ci, fr;
} tile_t;

static void tile_geom(const layer_t* l, const tiling_t* t, int r0, int co0, int ci0, tile_t* g) {
  const int fh = final_h(l);
  const int r1 = r0 + t->rows < fh ? r0 + t->rows : fh;
  g->fr = r1 - r0;
  g->co = co0 + t->co < l->cout ? t->co : l->cout - co0;
  g->ci = l->dw ? g->co : (ci0 + t->ci < l->cin ? t->ci : l->cin - ci0);
  g->cr0 = l->pool ? r0 * l->pool : r0;
  g->cr1 = l->pool ? r1 * l->pool : r1;
  const int a = g->cr0 * l->s - l->pad, b = (g->cr1 - 1) * l->s - l->pad + l->k;
  g->pt = a < 0 ? -a : 0;
  g->pb = b > l->h ? b - l->h : 0;
  g->ir0 = a < 0 ? 0 : a;
  g->ih = (b > l->h ? l->h : b) - g->ir0;
}

static uint32_t setup8(const job_t* j, const tiling_t* t, int r0, int co0, int ci0,
                       bk8_conv_args_t* a, uint8_t* l1) {
  const layer_t* l = j->l;
  tile_t g;
  tile_geom(l, t, r0, co0, ci0, &g);
  const int ow = (l->w + 2 * l->pad - l->k) / l->s + 1;
  const int fw = l->pool ? (ow - l->pool) / l->pool + 1 : ow;
  bk8_conv_args_t z = {0};
  *a = z;
  a->cin = (uint16_t)g.ci;
  a->in_h = (uint16_t)g.ih;
  a->in_w = (uint16_t)l->w;
  a->cout = (uint16_t)g.co;
  a->out_h = (uint16_t)(g.cr1 - g.cr0);
  a->out_w = (uint16_t)ow;
  a->kh = a->kw = (uint8_t)l->k;
  a->stride_h = a->stride_w = (uint8_t)l->s;
  a->pad_top = (uint8_t)g.pt;
  a->pad_bottom = (uint8_t)g.pb;
  a->pad_left = a->pad_right = (uint8_t)l->pad;
  if (l->pad && (l->w + 2 * l->pad - l->k) % l->s) a->pad_right = 0;
  a->in_unsigned = 1;
  a->depthwise = (uint8_t)l->dw;

  a->q.lo = l->id == 0 ? -128 : 0; /* v2: conv1 has no activation, the others Clip(0,6) */
  a->q.hi = l->id == 0 ? 127 : 255;
  a->scheme = (uint8_t)j->scheme;
  a->first = ci0 == 0;
  a->last = l->dw || ci0 + g.ci == l->cin;
  a->pool_k = a->pool_stride = (uint8_t)l->pool;
  a->nb_cores = (uint8_t)j->cores;
  a->w_packed = 1;
  uint32_t off = 0;
  void* p = 0;
  TAKE(p, (uint32_t)g.ci * ((g.cr1 - g.cr0 - 1) * l->s + l->k) * l->w);
  a->in = p;
  TAKE(p, bk8_conv_packed_weights_size(a));
  a->w = (const int8_t*)p;
  TAKE(p, (uint32_t)g.co * 4u);
  a->bias = (const int32_t*)p;
  /* The requantisation constants in L1 too, as the bias (read once per block). */
  TAKE(p, (uint32_t)g.co * 4u);
  a->q.m = (const int32_t*)p;
  TAKE(p, (uint32_t)g.co);
  a->q.n = (const uint8_t*)p;
  if (l1) {
    for (int i = 0; i < g.co; ++i)
      ((int32_t*)(void*)a->q.m)[i] = g_m[i], ((uint8_t*)a->q.n)[i] = g_n[i];
  } else {
    a->q.m = g_m, a->q.n = g_n; /* sizing only */
  }
  TAKE(p, (uint32_t)g.co * g.fr * fw);
  a->out = p;
  if (!(a->first && a->last)) {
    TAKE(p, (uint32_t)g.co * a->out_h * ow * 4u);
    a->acc = (int32_t*)p;
  }
  if (!l1) a->acc = a->first && a->last ? 0 : (int32_t*)8;
  TAKE(p, bk8_conv_buffer_size(a));
  a->scratch = p;
  return off;
}

static uint32_t setup16(const job_t* j, const tiling_t* t, int r0, int co0, int ci0,
                        bk_conv_args_t* a, uint8_t* l1) {
  const layer_t* l = j->l;
  tile_t g;
  tile_geom(l, t, r0, co0, ci0, &g);
  const int ow = (l->w + 2 * l->pad - l->k) / l->s + 1;
  const int fw = l->pool ? (ow - l->pool) / l->pool + 1 : ow;
  bk_conv_args_t z = {0};
  *a = z;
  a->cin = (uint16_t)g.ci;
  a->in_h = (uint16_t)g.ih;
  a->in_w = (uint16_t)l->w;
  a->cout = (uint16_t)g.co;
  a->out_h = (uint16_t)(g.cr1 - g.cr0);
  a->out_w = (uint16_t)ow;
  a->k = (uint8_t)l->k;
  a->stride = (uint8_t)l->s;
  a->pad_top = (uint8_t)g.pt;
  a->pad_bottom = (uint8_t)g.pb;
  a->pad_left = a->pad_right = (uint8_t)l->pad;
  if (l->pad && (l->w + 2 * l->pad - l->k) % l->s) a->pad_right = 0;
  a->shift = 14;
  a->mode = j->kind == 1 ? BK_MODE_INT32 : BK_MODE_PER_INPUT_CHANNEL;
  a->scheme = (uint8_t)j->scheme;
  a->first = ci0 == 0;
  a->last = ci0 + g.ci == l->cin;
  a->relu = 1;
  a->pool_k = a->pool_stride = (uint8_t)l->pool;
  a->nb_cores = (uint8_t)j->cores;
  a->w_packed = 1;
  uint32_t off = 0;
  void* p = 0;
  TAKE(p, (uint32_t)g.ci * ((g.cr1 - g.cr0 - 1) * l->s + l->k) * l->w * 2);
  a->in = (const int16_t*)p;
  TAKE(p, bk_conv_packed_weights_size(a) * 2u);
  a->w = (const int16_t*)p;
  TAKE(p, (uint32_t)g.co * 2);
  a->bias = (const int16_t*)p;
  TAKE(p, (uint32_t)g.co * g.fr * fw * 2);
  a->out = (int16_t*)p;
  if (!(a->first && a->last)) {
    TAKE(p, (uint32_t)g.co * a->out_h * ow * 4);
    a->acc = (int32_t*)p;
  }
  if (!l1) a->acc = a->first && a->last ? 0 : (int32_t*)8;
  TAKE(p, bk_conv_buffer_size(a));
  a->scratch = p;
  return off;
}
#undef TAKE

static uint32_t setup_any(const job_t* j, const tiling_t* t, int r0, int co0, int ci0, void* a,
                          uint8_t* l1) {
  return j->kind == 0 ? setup8(j, t, r0, co0, ci0, (bk8_conv_args_t*)a, l1)
                      : setup16(j, t, r0, co0, ci0, (bk_conv_args_t*)a, l1);
}

static void pick_tiling(job_t* j) {
  const layer_t* l = j->l;
  const int fh = final_h(l);
  uint32_t best = 0;
  union {
    bk8_conv_args_t a8;
    bk_conv_args_t a16;
  } u;
  for (int ci = l->cin; ci >= 1; ci = ci > 1 ? (ci + 1) / 2 : 0) {
    if (l->dw && ci != l->cin) break;
    for (int co = l->cout; co >= 1; co = co > 1 ? (co + 1) / 2 : 0)
      for (int r = fh; r >= 1; --r) {
        tiling_t t = {r, co, ci};
        if (setup_any(j, &t, 0, 0, 0, &u, 0) > L1_BUDGET) continue;
        uint32_t vol = (uint32_t)r * co * ci;
        if (j->scheme == BK_SCHEME_FEATURE && co % (4 * j->cores) && co != l->cout) vol /= 2;
        if (vol > best) best = vol, j->t = t;
        break;
      }
  }
}

static uint32_t cycles_now(void) {
  static int on;
  if (!on) {
    __asm__ volatile("csrw 0x7A0, %0\n csrw 0x7A1, %0" : : "r"(1));
    on = 1;
  }
  uint32_t c;
  __asm__ volatile("csrr %0, 0x780" : "=r"(c));
  return c;
}

static void run_layer(void* arg) {
  job_t* j = (job_t*)arg;
  const layer_t* l = j->l;
  const int fh = final_h(l);
  j->cycles = 0;
  union {
    bk8_conv_args_t a8;
    bk_conv_args_t a16;
  } u;
  for (int r0 = 0; r0 < fh; r0 += j->t.rows)
    for (int co0 = 0; co0 < l->cout; co0 += j->t.co)
      for (int ci0 = 0; ci0 < (l->dw ? 1 : l->cin); ci0 += j->t.ci) {
        setup_any(j, &j->t, r0, co0, ci0, &u, j->l1);
        rt_region_begin(j->region, j->name);
        const uint32_t t0 = cycles_now();
        rt_team_fork(j->cores, j->kind == 0 ? bk8_conv : bk_conv_q16, &u);
        j->cycles += cycles_now() - t0;
        rt_region_end(j->region);
      }
}

static uint32_t layer_macs(const layer_t* l) {
  const int oh = conv_oh(l), ow = (l->w + 2 * l->pad - l->k) / l->s + 1;
  return (uint32_t)oh * ow * l->cout * (l->dw ? 1 : l->cin) * l->k * l->k;
}

static char* put_str(char* p, const char* s) {
  while (*s) *p++ = *s++;
  return p;
}
static char* put_uint(char* p, uint32_t v) {
  char d[10];
  int n = 0;
  do d[n++] = (char)('0' + v % 10u), v /= 10u;
  while (v);
  while (n) *p++ = d[--n];
  return p;
}

static void put_milli(uint32_t v) {
  rt_printf("%u.%03u", v / 1000u, v % 1000u);
}

static const char* kind_name[3] = {"int8", "Fixed16 int32", "Fixed16 per_input_ch"};

int main(void) {
  uint8_t* l1 = (uint8_t*)rt_l1_alloc(L1_BUDGET);
  uint32_t x = 1;
  for (uint32_t i = 0; i < L1_BUDGET / 4; ++i) {
    x = x * 1664525u + 1013904223u;
    ((uint32_t*)l1)[i] = (x >> 8) & 0x03FF03FFu;
  }
  for (int i = 0; i < 128; ++i) g_m[i] = 1610612736 + i, g_n[i] = 40;
  int region = 1, missed = 0;
  rt_printf("MAC/cycle, whole layer in L1-sized tiles, data in L1 (fork and barrier included)\n");
  rt_printf("%-4s %-22s %-21s %-8s %9s %8s %9s %8s  %s\n", "L", "layer", "kernels", "scheme", "MAC",
            "1 core", "8 cores", "8c/core", "tile rows x cout x cin (1c / 8c)");
  for (unsigned li = 0; li < NLAYERS; ++li) {
    const layer_t* l = &layers[li];
#ifdef BENCH_QUICK /* the ctest: layers 3, 13 (3x3) and 91 (pointwise), int8 only */
    if (l->id != 3 && l->id != 13 && l->id != 91) continue;
#endif
#ifdef BENCH_LAYER
    if (l->id != BENCH_LAYER) continue;
#endif
#ifdef BENCH_QUICK
    const int kinds = 1;
#else
    const int kinds = 3;
#endif
    for (int kind = 0; kind < kinds; ++kind)
      for (int scheme = 0; scheme < (kind == 0 ? 2 : 1); ++scheme) {
        if (kind && l->dw) continue; /* no Fixed16 depthwise kernel */
        uint32_t cyc[2];
        tiling_t tl[2];
        for (int c = 0; c < 2; ++c) {
          static char names[NLAYERS * 8][48];
          char* nm = names[(unsigned)(region - 1) % (NLAYERS * 8u)];
          char* q = put_uint(put_str(nm, "L"), (uint32_t)l->id);
          q = put_str(put_str(q, " "), kind_name[kind]);
          q = put_str(q, scheme ? " spatial " : " feature ");
          *put_uint(q, c ? 8u : 1u) = 0;
          job_t j = {l, kind, scheme, c ? 8 : 1, {0, 0, 0}, l1, 0, region++, nm};
          pick_tiling(&j);
          rt_cluster_call(run_layer, &j);
          cyc[c] = j.cycles;
          tl[c] = j.t;
        }
        const uint32_t macs = layer_macs(l);
        const uint32_t m1 = (uint32_t)(((uint64_t)macs * 1000u) / cyc[0]);
        const uint32_t m8 = (uint32_t)(((uint64_t)macs * 1000u) / cyc[1]);
        rt_printf("L%-3d %-22s %-21s %-8s %9u ", l->id, l->name, kind_name[kind],
                  scheme ? "spatial" : "feature", macs);
        rt_printf("%3s", "");
        put_milli(m1);
        rt_printf("%4s", "");
        put_milli(m8);
        rt_printf("%3s", "");
        put_milli(m8 / 8u);
        rt_printf("  %dx%dx%d / %dx%dx%d\n", tl[0].rows, tl[0].co, tl[0].ci, tl[1].rows, tl[1].co,
                  tl[1].ci);
        /* The targets for int8: 3x3 >= 1.8 on one core and >= 13 on 8, pointwise
         * >= 11 on 8 cores (with the instruction caches). */
        if (kind == 0 && l->k == 3 && !l->dw && (m1 < 1800u || m8 < 13000u)) {
          rt_printf("L%d int8 %s: below the target\n", l->id, scheme ? "spatial" : "feature");
          ++missed;
        }
        if (kind == 0 && l->k == 1 && l->s == 1 && m8 < 11000u) {
          rt_printf("L%d int8 %s: below the pointwise target\n", l->id,
                    scheme ? "spatial" : "feature");
          ++missed;
        }
      }
  }
#ifdef BENCH_QUICK
  return missed; /* the quick run is a test: exit status = rows below target */
#else
  return 0 * missed;
#endif
}
