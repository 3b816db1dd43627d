/*
 * Runtime costs on the emulator, in cluster cycles (rt_cycles on the cluster): an empty fork
 * on 1..8 cores, a barrier inside a fork, DMA L2 -> L1 / L1 -> L2 of several sizes (issue +
 * wait), a 2D transfer, and the FC's round trip of an empty cluster call (FC cycles). The
 * figures are constants of the tiler's cost model; they are printed, not checked. Each
 * measurement is also a region (ids below), so `gap8-emu --stats` reports it as well.
 */
#include "rt/rt.h"

#define REPS 16

static void empty(void* arg) {
  (void)arg;
}

static void barriers(void* arg) {
  (void)arg;
  for (int i = 0; i < REPS; i++) rt_team_barrier();
}

static void cluster_main(void* arg) {
  uint8_t* l2 = (uint8_t*)arg;
  for (int n = 1; n <= RT_MAX_CORES; n++) {
    rt_team_fork(n, empty, 0); /* warm the instruction cache */
    static const char* const fork_names[] = {"fork1", "fork2", "fork3", "fork4",
                                             "fork5", "fork6", "fork7", "fork8"};
    static const char* const bar_names[] = {"barriers1", "barriers2", "barriers3", "barriers4",
                                            "barriers5", "barriers6", "barriers7", "barriers8"};
    uint32_t t0 = rt_cycles();
    rt_region_begin(10 + n, fork_names[n - 1]);
    for (int i = 0; i < REPS; i++) rt_team_fork(n, empty, 0);
    rt_region_end(10 + n);
    uint32_t t1 = rt_cycles();
    rt_region_begin(20 + n, bar_names[n - 1]);
    rt_team_fork(n, barriers, 0);
    rt_region_end(20 + n);
    uint32_t t2 = rt_cycles();
    rt_printf("fork %d cores: empty fork %u cycles, fork of %d barriers %u cycles\n", n,
              (t1 - t0) / REPS, REPS, t2 - t1);
  }
  rt_l1_free_all();
  uint8_t* l1 = (uint8_t*)rt_l1_alloc(32 * 1024);
  static const uint32_t sizes[] = {4, 64, 256, 1024, 4096, 16384, 32768};
  for (unsigned k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
    uint32_t s = sizes[k];
    rt_dma_wait(rt_dma_l2_to_l1(l1, l2, s));
    static const char* const in_names[] = {"dma_in_4",    "dma_in_64",   "dma_in_256",
                                           "dma_in_1024", "dma_in_4096", "dma_in_16384",
                                           "dma_in_32768"};
    static const char* const out_names[] = {"dma_out_4",    "dma_out_64",   "dma_out_256",
                                            "dma_out_1024", "dma_out_4096", "dma_out_16384",
                                            "dma_out_32768"};
    uint32_t t0 = rt_cycles();
    rt_region_begin(30 + (int)k, in_names[k]);
    rt_dma_wait(rt_dma_l2_to_l1(l1, l2, s));
    rt_region_end(30 + (int)k);
    uint32_t t1 = rt_cycles();
    rt_region_begin(40 + (int)k, out_names[k]);
    rt_dma_wait(rt_dma_l1_to_l2(l2, l1, s));
    rt_region_end(40 + (int)k);
    uint32_t t2 = rt_cycles();
    rt_printf("dma %5u B: l2->l1 %5u cycles, l1->l2 %5u cycles\n", s, t1 - t0, t2 - t1);
  }
  uint32_t t0 = rt_cycles();
  rt_region_begin(50, "dma_2d_8k_64B_lines");
  rt_dma_wait(rt_dma_l2_to_l1_2d(l1, l2, 8192, 128, 64));
  rt_region_end(50);
  uint32_t t1 = rt_cycles();
  rt_printf("dma 2d 8 KB in 64 B lines: %u cycles\n", t1 - t0);
  t0 = rt_cycles();
  rt_region_begin(51, "dma_2x4k_in_flight");
  rt_dma_id_t a = rt_dma_l2_to_l1(l1, l2, 4096);
  rt_dma_id_t b = rt_dma_l2_to_l1(l1 + 4096, l2 + 4096, 4096);
  uint32_t t_issue = rt_cycles();
  rt_dma_wait(a);
  rt_dma_wait(b);
  rt_region_end(51);
  t1 = rt_cycles();
  rt_printf("dma 2 x 4 KB in flight: issue %u, total %u cycles\n", t_issue - t0, t1 - t0);
}

int main(void) {
  uint8_t* l2 = (uint8_t*)rt_l2_alloc(32 * 1024);
  rt_cluster_call(cluster_main, l2);
  rt_cluster_call(empty, 0);
  uint32_t t0 = rt_cycles();
  rt_region_begin(60, "cluster_call");
  for (int i = 0; i < REPS; i++) rt_cluster_call(empty, 0);
  rt_region_end(60);
  uint32_t t1 = rt_cycles();
  rt_printf("cluster call round trip: %u FC cycles\n", (t1 - t0) / REPS);
  return 0;
}
