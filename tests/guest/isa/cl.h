/* Cluster start-up and the event unit / DMA registers for the guest test programs
 * (GAP8.md register map), without the runtime library. */
#ifndef CL_H
#define CL_H
#include <stdint.h>

#define REG(a) (*(volatile uint32_t*)(a))
#define CL_ICACHE 0x10201400u
#define CL_BOOT(i) (0x10200040u + 4u * (i))
#define CL_FETCH 0x10200008u
#define EU 0x10204000u        /* per-core demux view */
#define EU_MASK_OR (EU + 0x08)
#define EU_WAIT_CLR (EU + 0x3C)
#define EU_BAR(b) (EU + 0x200 + 0x20 * (b))
#define DMA 0x10204400u       /* per-core DMA channel */
#define DMA_CMD (DMA + 0)
#define DMA_STATUS (DMA + 4)

extern void _start(void);
static volatile uint32_t cl_done[8];

static inline uint32_t cl_core_id(void) {
  uint32_t h;
  __asm__ volatile("csrr %0, mhartid" : "=r"(h));
  return h & 31;
}

/* FC: starts the cores of mask and waits until each has set its cl_done flag. */
static inline void cl_run(uint32_t mask) {
  REG(CL_ICACHE) = 0xffffffffu;
  for (int i = 0; i < 8; i++) REG(CL_BOOT(i)) = (uint32_t)(uintptr_t)_start;
  REG(CL_FETCH) = mask;
  for (int i = 0; i < 8; i++) {
    if (!((mask >> i) & 1)) continue;
    while (!cl_done[i]) {
    }
  }
}

static inline void cl_finish(uint32_t core) { cl_done[core] = 1; }

/* Barrier 0 over the cores of mask: set up by core 0, events enabled by everyone. */
static inline void cl_barrier_setup(uint32_t core, uint32_t mask) {
  REG(EU_MASK_OR) = 1u << 16;
  if (core == 0) {
    REG(EU_BAR(0) + 0x00) = mask;
    REG(EU_BAR(0) + 0x0C) = mask;
  }
}
static inline void cl_barrier(void) { (void)REG(EU_BAR(0) + 0x1C); }

#endif
