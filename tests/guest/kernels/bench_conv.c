/*
 * Benchmark of the convolution kernels on every convolution layer shape of DroNet: the whole
 * layer is computed as a sequence of L1-sized tiles with all data already in L1 (no DMA),
 * on 1 core and on 8 cores, in both arithmetic modes and both parallel schemes. Prints a
 * table of the emulated MAC/cycle (per core on 1 core, in total on 8 cores). Timing: the
 * cycle counter of cluster core 0 around each tile's rt_team_fork, fork and barrier
 * included, summed over the tiles. The same spans are emulator regions, named
 * "L<layer> <mode> <scheme> <cores> <MAC> <rows>x<cout>x<cin> <tiles>", for gap8-emu --stats
 * (stalls by cause per core).
 * Run: gap8-emu -q BUILD/gap8/tests/guest/kernels/bk_bench_conv.elf (docs/bench-kernels.md).
 */
#include "bk/bk.h"
#include "rt/rt.h"

#define L1_BUDGET 55000u

typedef struct {
  int id, cin, h, w, cout, k, s, pad, pool;
  const char* name;
} layer_t;

static const layer_t layers[] = {
    {0, 1, 200, 200, 32, 5, 2, 2, 2, "conv 5x5/2 + pool 2x2"},
    {2, 32, 50, 50, 32, 3, 2, 1, 0, "conv 3x3/2"},
    {3, 32, 25, 25, 32, 3, 1, 1, 0, "conv 3x3/1"},
    {4, 32, 50, 50, 32, 1, 2, 0, 0, "conv 1x1/2"},
    {7, 32, 25, 25, 64, 3, 2, 1, 0, "conv 3x3/2"},
    {8, 64, 13, 13, 64, 3, 1, 1, 0, "conv 3x3/1"},
    {9, 32, 25, 25, 64, 1, 2, 0, 0, "conv 1x1/2"},
    {12, 64, 13, 13, 128, 3, 2, 1, 0, "conv 3x3/2"},
    {13, 128, 7, 7, 128, 3, 1, 1, 0, "conv 3x3/1"},
    {14, 64, 13, 13, 128, 1, 2, 0, 0, "conv 1x1/2"},
};

typedef struct {
  int rows, co, ci; /* tile: final output rows, output channels, input channels */
} tiling_t;

typedef struct {
  const layer_t* l;
  int mode, scheme, cores;
  tiling_t t;
  uint8_t* l1;
  uint32_t tiles;
  uint32_t cycles;
  int region;
  const char* name;
} job_t;

static int in_rows(const layer_t* l, int r0, int r1, int oh, int* ir0, int* pt, int* pb) {
  (void)oh;
  int a = r0 * l->s - l->pad, b = (r1 - 1) * l->s - l->pad + l->k;
  *pt = a < 0 ? -a : 0;
  *pb = b > l->h ? b - l->h : 0;
  *ir0 = a < 0 ? 0 : a;
  return (b > l->h ? l->h : b) - *ir0;
}

/* Fills a for the tile (rows [r0,r1) of the final output, channels co0.., ci0..) and returns
 * the L1 bytes it needs (in, w, out, acc, scratch; each rounded to 8). */
static uint32_t setup(const job_t* j, const tiling_t* t, int r0, int co0, int ci0,
                      bk_conv_args_t* a, uint8_t* l1) {
  const layer_t* l = j->l;
  const int oh = (l->h + 2 * l->pad - l->k) / l->s + 1, ow = (l->w + 2 * l->pad - l->k) / l->s + 1;
  const int fh = l->pool ? (oh - l->pool) / l->pool + 1 : oh;
  const int r1 = r0 + t->rows < fh ? r0 + t->rows : fh;
  const int co = co0 + t->co < l->cout ? t->co : l->cout - co0;
  const int ci = ci0 + t->ci < l->cin ? t->ci : l->cin - ci0;
  const int cr0 = l->pool ? r0 * l->pool : r0, cr1 = l->pool ? r1 * l->pool : r1;
  int ir0, pt, pb;
  const int ih = in_rows(l, cr0, cr1, oh, &ir0, &pt, &pb);
  const int fw = l->pool ? (ow - l->pool) / l->pool + 1 : ow;
  bk_conv_args_t z = {0};
  *a = z;
  a->cin = (uint16_t)ci;
  a->in_h = (uint16_t)ih;
  a->in_w = (uint16_t)l->w;
  a->cout = (uint16_t)co;
  a->out_h = (uint16_t)(cr1 - cr0);
  a->out_w = (uint16_t)ow;
  a->k = (uint8_t)l->k;
  a->stride = (uint8_t)l->s;
  a->pad_top = (uint8_t)pt;
  a->pad_bottom = (uint8_t)pb;
  a->pad_left = a->pad_right = (uint8_t)l->pad;
  /* Stride 2 with even sizes: the last padded column/row is never read. */
  if (l->pad && (l->w + 2 * l->pad - l->k) % l->s) a->pad_right = 0;
  a->shift = 14;
  a->mode = (uint8_t)j->mode;
  a->scheme = (uint8_t)j->scheme;
  a->first = ci0 == 0;
  a->last = ci0 + ci == l->cin;
  a->relu = 1;
  a->pool_k = a->pool_stride = (uint8_t)l->pool;
  a->nb_cores = (uint8_t)j->cores;
  uint32_t off = 0;
#define TAKE(p, bytes)                     \
  do {                                     \
    if (l1) p = (void*)(l1 + off);         \
    off += ((uint32_t)(bytes) + 7u) & ~7u; \
  } while (0)
  void* p = 0;
  /* Room for the tallest input stripe (an inner one has no padding rows). */
  TAKE(p, (uint32_t)ci * ((cr1 - cr0 - 1) * l->s + l->k) * l->w * 2);
  a->in = (const int16_t*)p;
#ifndef BENCH_UNPACKED
  /* Weights packed ahead of time (their values do not matter). */
  a->w_packed = 1;
  TAKE(p, bk_conv_packed_weights_size(a) * 2u);
#else /* -DBENCH_UNPACKED: [cout][cin][k][k], re-laid out every call, as generated code does */
  a->w_packed = 0;
  TAKE(p, (uint32_t)co * ci * l->k * l->k * 2u);
#endif
  a->w = (const int16_t*)p;
  TAKE(p, (uint32_t)co * 2);
  a->bias = (const int16_t*)p;
  TAKE(p, (uint32_t)co * (r1 - r0) * fw * 2);
  a->out = (int16_t*)p;
  if (!(a->first && a->last)) {
    TAKE(p, (uint32_t)co * a->out_h * ow * 4);
    a->acc = (int32_t*)p;
  }
  if (!l1) a->acc = a->first && a->last ? 0 : (int32_t*)8; /* sizing only */
  TAKE(p, bk_conv_buffer_size(a));
  a->scratch = p;
  return off;
#undef TAKE
}

static void pick_tiling(job_t* j) {
  const layer_t* l = j->l;
  const int oh = (l->h + 2 * l->pad - l->k) / l->s + 1;
  const int fh = l->pool ? (oh - l->pool) / l->pool + 1 : oh;
  uint32_t best = 0;
  for (int ci = l->cin; ci >= 1; ci = ci > 1 ? (ci + 1) / 2 : 0)
    for (int co = l->cout; co >= 1; co = co > 1 ? (co + 1) / 2 : 0)
      for (int r = fh; r >= 1; --r) {
        tiling_t t = {r, co, ci};
        bk_conv_args_t a;
        if (setup(j, &t, 0, 0, 0, &a, 0) > L1_BUDGET) continue;
        /* The feature scheme wants whole blocks of 4 channels on every core. */
        uint32_t vol = (uint32_t)r * co * ci;
        if (j->scheme == BK_SCHEME_FEATURE && co % (4 * j->cores) && co != l->cout) vol /= 2;
        if (vol > best) best = vol, j->t = t;
        break;
      }
}

/* Cycles of the calling cluster core: its performance counter 0 (cycles), enabled on first
 * use (PCER 0x7A0 = cycles event, PCMR 0x7A1 = counting on). The cluster timer would do
 * too, but gap8-emu does not return its count yet (reads of 0x10200408 give 0). */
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
  const int oh = (l->h + 2 * l->pad - l->k) / l->s + 1;
  const int fh = l->pool ? (oh - l->pool) / l->pool + 1 : oh;
  j->tiles = 0;
  j->cycles = 0;
  for (int r0 = 0; r0 < fh; r0 += j->t.rows)
    for (int co0 = 0; co0 < l->cout; co0 += j->t.co)
      for (int ci0 = 0; ci0 < l->cin; ci0 += j->t.ci) {
        bk_conv_args_t a;
        setup(j, &j->t, r0, co0, ci0, &a, j->l1);
        rt_region_begin(j->region, j->name);
        uint32_t t0 = cycles_now();
        rt_team_fork(j->cores, bk_conv_q16, &a);
        j->cycles += cycles_now() - t0;
        rt_region_end(j->region);
        j->tiles++;
      }
}

static uint32_t layer_macs(const layer_t* l) {
  const int oh = (l->h + 2 * l->pad - l->k) / l->s + 1, ow = (l->w + 2 * l->pad - l->k) / l->s + 1;
  return (uint32_t)oh * ow * l->cout * l->cin * l->k * l->k;
}

/* Minimal formatting into a region name buffer. */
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

#define NLAYERS (sizeof layers / sizeof layers[0])
static char names[NLAYERS * 8][64];
static uint32_t cycles[NLAYERS][2][2][2]; /* [layer][mode][scheme][1 core, 8 cores] */
static tiling_t tilings[NLAYERS][2][2][2];

/* v / 1000 with three decimals. */
static void put_milli(uint32_t v) {
  rt_printf("%u.%03u", v / 1000u, v % 1000u);
}

/* Rows of 3x3 layers below the targets: int32 1.0 MAC/cycle on one core and 7 on 8 cores,
 * per_input_channel 0.8 on one core. */
static int missed_targets(void) {
  int missed = 0;
  for (unsigned li = 0; li < NLAYERS; ++li)
    for (int scheme = 0; scheme < 2; ++scheme) {
      const uint32_t macs = layer_macs(&layers[li]);
      const uint32_t* c = cycles[li][1][scheme];
      const uint32_t* p = cycles[li][0][scheme];
      if (layers[li].k != 3) continue;
      if (c[0] && c[1] && (macs < c[0] || (uint64_t)macs < (uint64_t)c[1] * 7u)) {
        rt_printf("L%d int32 %s: below the target\n", layers[li].id,
                  scheme ? "spatial" : "feature");
        ++missed;
      }
      if (p[0] && (uint64_t)macs * 5u < (uint64_t)p[0] * 4u) {
        rt_printf("L%d per_input_channel %s: below the target\n", layers[li].id,
                  scheme ? "spatial" : "feature");
        ++missed;
      }
    }
  return missed;
}

static void print_table(void) {
  rt_printf("\nMAC/cycle, whole layer in L1-sized tiles, data in L1 (fork and barrier included)\n");
  rt_printf("%-4s %-22s %-17s %-8s %9s %10s %10s %9s  %s\n", "L", "layer", "mode", "scheme", "MAC",
            "1c/core", "8c total", "8c/core", "tile rows x cout x cin (1c / 8c)");
  for (unsigned li = 0; li < NLAYERS; ++li) {
    const layer_t* l = &layers[li];
    for (int mode = 0; mode < 2; ++mode)
      for (int scheme = 0; scheme < 2; ++scheme) {
        const uint32_t* c = cycles[li][mode][scheme];
        if (!c[0] || !c[1]) continue;
        const uint32_t macs = layer_macs(l);
        /* MAC * 1000 / cycles without 64-bit division: MACs < 2^24, scale in two steps. */
        const uint32_t m1 = (uint32_t)(((uint64_t)macs * 1000u) / c[0]);
        const uint32_t m8 = (uint32_t)(((uint64_t)macs * 1000u) / c[1]);
        rt_printf("L%-3d %-22s %-17s %-8s %9u ", l->id, l->name,
                  mode ? "int32" : "per_input_channel", scheme ? "spatial" : "feature", macs);
        rt_printf("%6s", "");
        put_milli(m1);
        rt_printf("%5s", "");
        put_milli(m8);
        rt_printf("%4s", "");
        put_milli(m8 / 8u);
        const tiling_t* t1 = &tilings[li][mode][scheme][0];
        const tiling_t* t8 = &tilings[li][mode][scheme][1];
        rt_printf("  %dx%dx%d / %dx%dx%d\n", t1->rows, t1->co, t1->ci, t8->rows, t8->co, t8->ci);
      }
  }
}

int main(void) {
  uint8_t* l1 = (uint8_t*)rt_l1_alloc(L1_BUDGET);
  /* Random data once: the timing does not depend on the values. */
  uint32_t x = 1;
  for (uint32_t i = 0; i < L1_BUDGET / 4; ++i) {
    x = x * 1664525u + 1013904223u;
    ((uint32_t*)l1)[i] = (x >> 8) & 0x03FF03FFu;
  }
  int region = 0;
  for (unsigned li = 0; li < NLAYERS; ++li) {
    const layer_t* l = &layers[li];
#ifdef BENCH_QUICK
    if (l->id != 3 && l->id != 13) continue;
#endif
#ifdef BENCH_LAYER /* one layer only, for experiments: -DBENCH_LAYER=<id> */
    if (l->id != BENCH_LAYER) continue;
#endif
    for (int mode = 0; mode < 2; ++mode)
      for (int scheme = 0; scheme < 2; ++scheme)
        for (int cores = 1; cores <= 8; cores += 7, ++region) {
          job_t j = {l, mode, scheme, cores, {0, 0, 0}, l1, 0, 0, region + 1, names[region]};
          pick_tiling(&j);
#ifdef BENCH_TILE /* a forced tiling, for experiments: -DBENCH_TILE=rows,cout,cin */
          {
            const tiling_t forced = {BENCH_TILE};
            j.t = forced;
          }
#endif
          /* The tile count is known before the run: the region name carries it. */
          const int oh = (l->h + 2 * l->pad - l->k) / l->s + 1;
          const int fh = l->pool ? (oh - l->pool) / l->pool + 1 : oh;
          uint32_t tiles = (uint32_t)((fh + j.t.rows - 1) / j.t.rows) *
                           (uint32_t)((l->cout + j.t.co - 1) / j.t.co) *
                           (uint32_t)((l->cin + j.t.ci - 1) / j.t.ci);
          char* p = put_str(names[region], "L");
          p = put_uint(p, (uint32_t)l->id);
          p = put_str(p, mode ? " int32 " : " per_input_channel ");
          p = put_str(p, scheme ? "spatial " : "feature ");
          p = put_uint(p, (uint32_t)cores);
          p = put_str(p, " ");
          p = put_uint(p, layer_macs(l));
          p = put_str(p, " ");
          p = put_uint(p, (uint32_t)j.t.rows);
          p = put_str(p, "x");
          p = put_uint(p, (uint32_t)j.t.co);
          p = put_str(p, "x");
          p = put_uint(p, (uint32_t)j.t.ci);
          p = put_str(p, " ");
          p = put_uint(p, tiles);
          *p = 0;
          rt_cluster_call(run_layer, &j);
          cycles[li][mode][scheme][cores > 1] = j.cycles;
          tilings[li][mode][scheme][cores > 1] = j.t;
        }
  }
  print_table();
#ifdef BENCH_QUICK
  return missed_targets(); /* the quick run is a test: exit status = rows below target */
#else
  (void)missed_targets;
  return 0;
#endif
}
