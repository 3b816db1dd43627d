/*
 * Multi-core check that runs identically on gap8-emu and on the host backend (the same
 * source is built both ways). The FC fills an L2 buffer; cluster core 0 brings it to L1 by
 * DMA (1D for the first half, 2D for the second as column blocks), forks onto 8 cores that
 * each reduce their slice (sum, xor hash, min, max), meet at a barrier, core 0 combines the
 * partials and every core writes a transformed slice back; the result goes to L2 by DMA
 * (1D and 2D) and the FC prints and checks it against its own computation.
 */
#include "rt/rt.h"

#define N 4096 /* int32 elements, 16 KB */
#define COLS 64
#define ROWS (N / COLS)
#define NB_CORES 8

typedef struct {
  int32_t* l2_in;
  int32_t* l2_out;
  int32_t* l1;
  int64_t sum[NB_CORES];
  uint32_t hash[NB_CORES];
  int32_t min[NB_CORES], max[NB_CORES];
  int64_t total;
  int32_t gmin, gmax;
  uint32_t ghash;
} job_t;

static void reduce_slice(void* arg) {
  job_t* j = (job_t*)arg;
  int core = rt_core_id(), n = rt_nb_cores();
  int chunk = N / n, lo = core * chunk, hi = core == n - 1 ? N : lo + chunk;
  int64_t sum = 0;
  uint32_t hash = 0;
  int32_t mn = j->l1[lo], mx = j->l1[lo];
  for (int i = lo; i < hi; i++) {
    int32_t v = j->l1[i];
    sum += v;
    hash = (hash ^ (uint32_t)v) * 16777619u;
    if (v < mn) mn = v;
    if (v > mx) mx = v;
  }
  j->sum[core] = sum;
  j->hash[core] = hash;
  j->min[core] = mn;
  j->max[core] = mx;
  rt_team_barrier();
  if (core == 0) {
    j->total = 0;
    j->ghash = 0;
    j->gmin = j->min[0];
    j->gmax = j->max[0];
    for (int c = 0; c < n; c++) {
      j->total += j->sum[c];
      j->ghash = j->ghash * 31u + j->hash[c];
      if (j->min[c] < j->gmin) j->gmin = j->min[c];
      if (j->max[c] > j->gmax) j->gmax = j->max[c];
    }
  }
  rt_team_barrier();
  /* Every core sees the combined figures: centre its slice on the mean. */
  int32_t mean = (int32_t)(j->total / N);
  for (int i = lo; i < hi; i++) j->l1[i] = (j->l1[i] - mean) >> 1;
}

static void cluster_main(void* arg) {
  job_t* j = (job_t*)arg;
  rt_l1_free_all();
  j->l1 = (int32_t*)rt_l1_alloc(N * sizeof(int32_t));
  if (!j->l1) {
    rt_printf("no L1\n");
    return;
  }
  rt_region_begin(1, "dma_in");
  /* First half of the rows contiguously; second half as two column blocks (2D). */
  uint32_t half = N / 2 * sizeof(int32_t);
  rt_dma_id_t a = rt_dma_l2_to_l1(j->l1, j->l2_in, half);
  int32_t* l2_rows = j->l2_in + N / 2;
  uint32_t block = ROWS / 2 * (COLS / 2) * sizeof(int32_t);
  int32_t* l1_left = j->l1 + N / 2;
  int32_t* l1_right = l1_left + ROWS / 2 * (COLS / 2);
  rt_dma_id_t b = rt_dma_l2_to_l1_2d(l1_left, l2_rows, block, COLS * sizeof(int32_t),
                                     COLS / 2 * sizeof(int32_t));
  rt_dma_id_t c = rt_dma_l2_to_l1_2d(l1_right, l2_rows + COLS / 2, block, COLS * sizeof(int32_t),
                                     COLS / 2 * sizeof(int32_t));
  rt_dma_wait(a);
  rt_dma_wait(b);
  rt_dma_wait(c);
  rt_region_end(1);
  rt_region_begin(2, "fork_reduce");
  rt_team_fork(NB_CORES, reduce_slice, j);
  rt_region_end(2);
  /* Back to L2 in the original layout: the inverse of the transfers above. */
  a = rt_dma_l1_to_l2(j->l2_out, j->l1, half);
  b = rt_dma_l1_to_l2_2d(j->l2_out + N / 2, l1_left, block, COLS * sizeof(int32_t),
                         COLS / 2 * sizeof(int32_t));
  c = rt_dma_l1_to_l2_2d(j->l2_out + N / 2 + COLS / 2, l1_right, block, COLS * sizeof(int32_t),
                         COLS / 2 * sizeof(int32_t));
  rt_dma_wait(a);
  rt_dma_wait(b);
  rt_dma_wait(c);
}

int main(void) {
  static job_t job;
  job.l2_in = (int32_t*)rt_l2_alloc(N * sizeof(int32_t));
  job.l2_out = (int32_t*)rt_l2_alloc(N * sizeof(int32_t));
  if (!job.l2_in || !job.l2_out) return 2;
  uint32_t s = 2024;
  for (int i = 0; i < N; i++) {
    s = s * 1664525u + 1013904223u;
    job.l2_in[i] = (int32_t)(s >> 12) - (1 << 19);
    job.l2_out[i] = 0;
  }
  rt_cluster_call(cluster_main, &job);

  /* The FC's own computation of the same figures. */
  int64_t total = 0;
  int32_t mn = job.l2_in[0], mx = job.l2_in[0];
  for (int i = 0; i < N; i++) {
    total += job.l2_in[i];
    if (job.l2_in[i] < mn) mn = job.l2_in[i];
    if (job.l2_in[i] > mx) mx = job.l2_in[i];
  }
  int32_t mean = (int32_t)(total / N);
  int bad = 0;
  uint32_t out_hash = 0;
  for (int i = 0; i < N; i++) {
    if (job.l2_out[i] != (job.l2_in[i] - mean) >> 1) bad++;
    out_hash = (out_hash ^ (uint32_t)job.l2_out[i]) * 16777619u;
  }
  rt_printf("cores %d sum %lld min %d max %d hash %08x\n", NB_CORES, (long long)job.total, job.gmin,
            job.gmax, job.ghash);
  rt_printf("out hash %08x mismatches %d\n", out_hash, bad);
  int ok = job.total == total && job.gmin == mn && job.gmax == mx && bad == 0;
  rt_printf("%s\n", ok ? "reduce ok" : "reduce FAILED");
  return ok ? 0 : 1;
}
