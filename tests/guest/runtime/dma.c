/*
 * Cluster DMA check, for the host backend and GAP8 alike: 1D both ways (small, and 40 KB so
 * that GAP8 splits it), 2D both ways (lines that do not divide the size, a stride of 32 KB
 * or more, a total above 32 KB, lines longer than the stride is apart) and several
 * transfers in flight at once. Every result is compared with a CPU copy.
 */
#include "rt/rt.h"

#define SRC_BYTES (160 * 1024)
#define L1_BYTES (48 * 1024)

typedef struct {
  uint8_t* l2;  /* SRC_BYTES of pattern */
  uint8_t* l2b; /* SRC_BYTES of scratch */
  uint8_t* l1;
  int failures;
} dma_job_t;

static uint8_t pattern(uint32_t i) {
  return (uint8_t)(i * 7u + (i >> 8) + (i >> 16) * 3u);
}

static uint32_t hash(const uint8_t* p, uint32_t n) {
  uint32_t h = 2166136261u;
  for (uint32_t i = 0; i < n; i++) h = (h ^ p[i]) * 16777619u;
  return h;
}

/* Checks L1 against the 2D gather of l2 at offset off. */
static int check_gather(dma_job_t* j, const char* what, uint32_t off, uint32_t size,
                        uint32_t stride, uint32_t line) {
  int bad = 0;
  for (uint32_t k = 0; k < size; k++) {
    uint32_t src = off + (k / line) * stride + k % line;
    if (j->l1[k] != j->l2[src]) bad++;
  }
  rt_printf("%-28s size %6u stride %6u line %5u hash %08x %s\n", what, size, stride, line,
            hash(j->l1, size), bad ? "BAD" : "ok");
  if (bad) j->failures++;
  return bad;
}

static void fill_l1(dma_job_t* j, uint32_t n, uint8_t v) {
  for (uint32_t i = 0; i < n; i++) j->l1[i] = v;
}

static void cluster_main(void* arg) {
  dma_job_t* j = (dma_job_t*)arg;
  rt_l1_free_all();
  j->l1 = (uint8_t*)rt_l1_alloc(L1_BYTES);
  if (!j->l1) {
    rt_printf("no L1\n");
    j->failures++;
    return;
  }
  static const struct {
    const char* what;
    uint32_t off, size, stride, line;
  } in[] = {
      {"1d small", 3, 100, 0, 0},
      {"1d 40 KB (split)", 0, 40 * 1024, 0, 0},
      {"2d 64 B lines", 64, 8192, 256, 64},
      {"2d partial last line", 8, 1000, 300, 96},
      {"2d stride >= 32 KB", 16, 4 * 256, 40000, 256},
      {"2d total > 32 KB", 0, 36 * 1024, 1536, 1024},
      {"2d stride == line", 5, 5000, 250, 250},
      {"2d line > size", 0, 500, 4096, 1024},
  };
  for (unsigned t = 0; t < sizeof in / sizeof in[0]; t++) {
    fill_l1(j, L1_BYTES, 0xEE);
    rt_dma_id_t id;
    if (in[t].line == 0) {
      id = rt_dma_l2_to_l1(j->l1, j->l2 + in[t].off, in[t].size);
    } else {
      id = rt_dma_l2_to_l1_2d(j->l1, j->l2 + in[t].off, in[t].size, in[t].stride, in[t].line);
    }
    rt_dma_wait(id);
    check_gather(j, in[t].what, in[t].off, in[t].size, in[t].line ? in[t].stride : in[t].size,
                 in[t].line ? in[t].line : in[t].size);
  }

  /* Four transfers in flight, waited in reverse order. */
  fill_l1(j, L1_BYTES, 0);
  rt_dma_id_t ids[4];
  for (int k = 0; k < 4; k++)
    ids[k] = rt_dma_l2_to_l1(j->l1 + k * 4096, j->l2 + 100000 + k * 4096, 4096);
  for (int k = 3; k >= 0; k--) rt_dma_wait(ids[k]);
  check_gather(j, "4 in flight", 100000, 4 * 4096, 4096, 4096);

  /* L1 -> L2: 1D, then a 2D scatter; everything else in l2b must stay untouched. */
  for (uint32_t i = 0; i < L1_BYTES; i++) j->l1[i] = (uint8_t)(255 - pattern(i));
  for (uint32_t i = 0; i < SRC_BYTES; i++) j->l2b[i] = 0x11;
  rt_dma_wait(rt_dma_l1_to_l2(j->l2b + 1, j->l1, 40 * 1024));
  int bad = 0;
  for (uint32_t i = 0; i < SRC_BYTES; i++) {
    uint8_t want = i >= 1 && i < 1 + 40 * 1024 ? j->l1[i - 1] : 0x11;
    if (j->l2b[i] != want) bad++;
  }
  rt_printf("l1->l2 1d 40 KB hash %08x %s\n", hash(j->l2b, SRC_BYTES), bad ? "BAD" : "ok");
  if (bad) j->failures++;
  for (uint32_t i = 0; i < SRC_BYTES; i++) j->l2b[i] = 0x22;
  const uint32_t size = 3000, stride = 33000, line = 700;
  rt_dma_wait(rt_dma_l1_to_l2_2d(j->l2b + 10, j->l1, size, stride, line));
  bad = 0;
  for (uint32_t i = 0; i < SRC_BYTES; i++) {
    uint8_t want = 0x22;
    if (i >= 10) {
      uint32_t r = (i - 10) / stride, c = (i - 10) % stride, k = r * line + c;
      if (c < line && k < size) want = j->l1[k];
    }
    if (j->l2b[i] != want) bad++;
  }
  rt_printf("l1->l2 2d scatter hash %08x %s\n", hash(j->l2b, SRC_BYTES), bad ? "BAD" : "ok");
  if (bad) j->failures++;
}

int main(void) {
  static dma_job_t job;
  job.l2 = (uint8_t*)rt_l2_alloc(SRC_BYTES);
  job.l2b = (uint8_t*)rt_l2_alloc(SRC_BYTES);
  if (!job.l2 || !job.l2b) return 2;
  for (uint32_t i = 0; i < SRC_BYTES; i++) job.l2[i] = pattern(i);
  rt_cluster_call(cluster_main, &job);
  rt_printf("%s\n", job.failures ? "dma FAILED" : "dma ok");
  return job.failures ? 1 : 0;
}
