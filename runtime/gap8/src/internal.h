/* State and helpers shared by the GAP8 runtime's source files (not part of the API). */
#ifndef RT_GAP8_INTERNAL_H
#define RT_GAP8_INTERNAL_H

#include <stdint.h>

#include "regs.h"

/* Set by the FC at start-up, read by every core. */
typedef struct {
  uint32_t console_base; /* platform's console base (GAP8 or pulp-open) */
  uint32_t pulp_open;    /* 1 when the FC's cluster id says pulp-open */
} rt_platform_t;
extern rt_platform_t __rt_platform;

/* Lets the FC move L3 transfers on while it waits for something else. */
void __rt_l3_pump(void);

/* Entry points called from crt0.S. */
void __rt_fc_init(uint32_t mhartid);
void __rt_cluster_entry(uint32_t core) __attribute__((noreturn));

/* Sets the calling cluster core's event mask to exactly `mask`, then sleeps until one of
 * those events is buffered and clears it. Waiting on a mask that names only what the caller
 * expects keeps a stale event of another kind from ending the wait early. */
static inline void rt_eu_wait_only(uint32_t mask) {
  RT_REG32(RT_EU_DEMUX + RT_EU_MASK) = mask;
  (void)RT_REG32(RT_EU_DEMUX + RT_EU_WAIT_CLR);
}

/* FC: sleeps until an FC event (a cluster call done, a uDMA, camera or SPI transfer done)
 * came since the last call; returns at once if one did. Callers re-check their condition
 * after it, so an event that lands between the check and the wait is not lost. */
static inline void rt_fc_wait_event(void) {
  __asm__ volatile("wfi" ::: "memory");
}

static inline int rt_hart_is_fc(uint32_t h) {
  return RT_HART_CLUSTER(h) != 0;
}

#endif /* RT_GAP8_INTERNAL_H */
