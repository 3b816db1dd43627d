/* FC start-up, console, exit, cycle counters and region markers on GAP8. */

#include "internal.h"
#include "rt/rt.h"

rt_platform_t __rt_platform = {RT_CONSOLE_GAP8, 0};

/* Performance counters: PCER / PCMR CSR numbers differ between GAP8 and pulp-open. */
static void fc_perf_start(void) {
  if (__rt_platform.pulp_open) {
    __asm__ volatile("csrw 0xCC0, %0\n\tcsrw 0xCC1, %1" ::"r"(1u), "r"(1u));
  } else {
    __asm__ volatile("csrw 0x7A0, %0\n\tcsrw 0x7A1, %1" ::"r"(1u), "r"(1u));
  }
  __asm__ volatile("csrw 0x79F, zero");
}

void __rt_fc_init(uint32_t mhartid) {
  if (RT_HART_CLUSTER(mhartid) == RT_FC_CLUSTER_PULP_OPEN) {
    __rt_platform.console_base = RT_CONSOLE_PULP_OPEN;
    __rt_platform.pulp_open = 1;
  }
  RT_REG32(RT_UDMA_CLOCK_GATING) = 1u << RT_UDMA_HYPER_ID; /* only the HyperBus is used */
  RT_REG32(RT_FC_TIMER_CFG) = RT_TIMER_ENABLE | RT_TIMER_RESET;
  fc_perf_start();
}

uint32_t rt_cycles(void) {
  /* The FC's timer, not its cycle counter: the counter stops while the FC sleeps. */
  if (rt_is_fc()) return RT_REG32(RT_FC_TIMER_CNT_LO);
  return RT_REG32(RT_CL_TIMER + RT_TIMER_CNT_LO);
}

void rt_region_begin(int id, const char* name) {
  RT_REG32(RT_DEBUG_REGION_NAME) = (uint32_t)(uintptr_t)name;
  RT_REG32(RT_DEBUG_REGION_BEGIN) = (uint32_t)id;
}

void rt_region_end(int id) {
  RT_REG32(RT_DEBUG_REGION_END) = (uint32_t)id;
}

void rt_putc(char c) {
  uint32_t h = rt_read_mhartid();
  uint32_t addr =
      __rt_platform.console_base + RT_CONSOLE_OFFSET(RT_HART_CLUSTER(h), RT_HART_CORE(h));
  RT_REG32(addr) = (uint32_t)(unsigned char)c;
}

void rt_exit(int status) {
  RT_REG32(RT_EXIT_REG) = 0x80000000u | (uint32_t)status;
  for (;;) {
  }
}
