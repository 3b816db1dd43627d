/*
 * uDMA L3 -> L2 check on the FC, for the host backend and GAP8 alike. The L3 image is made
 * by the test (byte i = l3_pattern(i), see below) and given as RT_L3_IMAGE or gap8-emu --l3.
 * Reads a 100 KB block (split into chunks on GAP8), several small asynchronous reads in
 * flight at once, one overlapping a cluster call, and an unaligned read.
 */
#include "rt/rt.h"

static uint8_t l3_pattern(uint32_t i) {
  return (uint8_t)((i * 13u) ^ (i >> 9) ^ (i >> 17));
}

static int check(const char* what, const uint8_t* p, uint32_t off, uint32_t n) {
  int bad = 0;
  uint32_t h = 2166136261u;
  for (uint32_t i = 0; i < n; i++) {
    if (p[i] != l3_pattern(off + i)) bad++;
    h = (h ^ p[i]) * 16777619u;
  }
  rt_printf("%-22s off %7u size %6u hash %08x %s\n", what, off, n, h, bad ? "BAD" : "ok");
  return bad != 0;
}

static void spin(void* arg) {
  volatile uint32_t* x = (volatile uint32_t*)arg;
  for (int i = 0; i < 2000; i++) *x += (uint32_t)i;
}

int main(void) {
  int failures = 0;
  uint8_t* big = (uint8_t*)rt_l2_alloc(100 * 1024);
  uint8_t* small = (uint8_t*)rt_l2_alloc(6 * 1024);
  if (!big || !small) return 2;
  rt_l3_read(big, 4096, 100 * 1024);
  failures += check("100 KB", big, 4096, 100 * 1024);

  rt_l3_id_t ids[6];
  for (int k = 0; k < 6; k++) ids[k] = rt_l3_read_async(small + k * 1024, 500000 + k * 3000, 1024);
  for (int k = 5; k >= 0; k--) rt_l3_wait(ids[k]);
  for (int k = 0; k < 6; k++)
    failures += check("async 1 KB", small + k * 1024, 500000 + k * 3000, 1024);

  static volatile uint32_t counter;
  rt_l3_id_t id = rt_l3_read_async(big, 2000000, 64 * 1024);
  rt_cluster_call_async(spin, (void*)&counter);
  rt_cluster_wait();
  rt_l3_wait(id);
  failures += check("during cluster call", big, 2000000, 64 * 1024);
  rt_printf("cluster counter %u\n", counter);

  rt_l3_read(small + 1, 777, 333);
  failures += check("unaligned", small + 1, 777, 333);
  rt_printf("%s\n", failures ? "l3 FAILED" : "l3 ok");
  return failures ? 1 : 0;
}
