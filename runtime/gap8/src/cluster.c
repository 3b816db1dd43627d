/*
 * Cluster boot, cluster call (FC -> core 0) and team fork/barrier (core 0 -> team), on the
 * event unit as the vendor runtimes use it: dispatch FIFO + team config + barrier 0.
 */
#include "internal.h"
#include "rt/rt.h"

extern char _start[];
extern char __rt_l1_bss_start[];
extern char __rt_l1_bss_end[];

/* How the FC wakes core 0 for a call: it raises software event 0 on core 0 through the
 * event unit's global view, which is what GAP8 does, and core 0 sleeps in between. With
 * RT_GAP8_CALL_EVENT=0 core 0 polls the mailbox in L2 instead (one L2 load per ~19 cycles
 * while idle). */
#ifndef RT_GAP8_CALL_EVENT
#define RT_GAP8_CALL_EVENT 1
#endif

/* FC <-> cluster core 0 mailbox, in L2. Core 0 sets `done`, then raises the SoC event
 * unit's software event, which wakes the FC from its wfi in rt_cluster_wait. */
typedef struct {
  volatile uint32_t fn;
  volatile uint32_t arg;
  volatile uint32_t pending;
  volatile uint32_t done;
} rt_mailbox_t;
static rt_mailbox_t mailbox;
static uint32_t cluster_booted;

/* Team size of the current fork; read by every cluster core, so in L1. */
static volatile uint32_t team_size __attribute__((section(".l1.bss")));

static void cluster_boot(void) {
  RT_REG32(RT_CL_ICACHE_ENABLE) = 0xFFFFFFFFu;
  for (int i = 0; i < RT_MAX_CORES; i++) RT_REG32(RT_CL_BOOT_ADDR(i)) = (uint32_t)(uintptr_t)_start;
  RT_REG32(RT_CL_FETCH_ENABLE) = (1u << RT_MAX_CORES) - 1;
  cluster_booted = 1;
}

static void master_loop(void) __attribute__((noreturn));
static void master_loop(void) {
  for (char* p = __rt_l1_bss_start; p < __rt_l1_bss_end; p++) *(volatile char*)p = 0;
  team_size = 1;
  RT_REG32(RT_CL_TIMER + RT_TIMER_CFG) = RT_TIMER_ENABLE | RT_TIMER_RESET;
  for (;;) {
    while (!mailbox.pending) {
      if (RT_GAP8_CALL_EVENT) rt_eu_wait_only(1u << RT_EVT_SW_CLUSTER_CALL);
    }
    mailbox.pending = 0;
    rt_fn_t fn = (rt_fn_t)(uintptr_t)mailbox.fn;
    fn((void*)(uintptr_t)mailbox.arg);
    mailbox.done = 1;
    RT_REG32(RT_SOC_EU_SW_EVENT) = 1u;
  }
}

/* Barrier 0 of the current team, without the team-size check of rt_team_barrier. */
static inline void team_barrier_now(void) {
  RT_REG32(RT_EU_DEMUX + RT_EU_MASK) = 1u << RT_EVT_BARRIER;
  (void)RT_REG32(RT_EU_DEMUX + RT_EU_BARRIER(0) + RT_EU_BAR_TRIG_WAIT_CLR);
}

static void worker_loop(void) __attribute__((noreturn));
static void worker_loop(void) {
  for (;;) {
    RT_REG32(RT_EU_DEMUX + RT_EU_MASK) = 1u << RT_EVT_DISPATCH;
    rt_fn_t fn = (rt_fn_t)(uintptr_t)RT_REG32(RT_EU_DEMUX + RT_EU_DISPATCH_FIFO);
    void* arg = (void*)(uintptr_t)RT_REG32(RT_EU_DEMUX + RT_EU_DISPATCH_FIFO);
    fn(arg);
    team_barrier_now(); /* a worker only runs inside a fork of 2 cores or more */
  }
}

void __rt_cluster_entry(uint32_t core) {
  if (core == 0) master_loop();
  worker_loop();
}

void rt_cluster_call_async(rt_fn_t fn, void* arg) {
  if (!rt_is_fc()) {
    fn(arg); /* already on the cluster: a plain call */
    return;
  }
  mailbox.fn = (uint32_t)(uintptr_t)fn;
  mailbox.arg = (uint32_t)(uintptr_t)arg;
  mailbox.done = 0;
  mailbox.pending = 1;
  if (!cluster_booted) cluster_boot();
  if (RT_GAP8_CALL_EVENT) RT_REG32(RT_EU_GLOBAL + RT_EU_SW_EVENT(RT_EVT_SW_CLUSTER_CALL)) = 1u;
}

void rt_cluster_wait(void) {
  if (!rt_is_fc()) return;
  for (;;) {
    __rt_l3_pump();
    if (mailbox.done) return;
    rt_fc_wait_event();
  }
}

void rt_cluster_call(rt_fn_t fn, void* arg) {
  rt_cluster_call_async(fn, arg);
  rt_cluster_wait();
}

void rt_team_fork(int nb_cores, rt_fn_t fn, void* arg) {
  if (nb_cores < 1) nb_cores = 1;
  if (nb_cores > RT_MAX_CORES) nb_cores = RT_MAX_CORES;
  team_size = (uint32_t)nb_cores;
  if (nb_cores > 1) {
    uint32_t team = (1u << nb_cores) - 1;
    /* Core 0 runs its share directly and never pops, so it is not in the dispatch team. */
    RT_REG32(RT_EU_DEMUX + RT_EU_DISPATCH_TEAM) = team & ~1u;
    RT_REG32(RT_EU_DEMUX + RT_EU_BARRIER(0) + RT_EU_BAR_MASK) = team;
    RT_REG32(RT_EU_DEMUX + RT_EU_BARRIER(0) + RT_EU_BAR_TARGET) = team;
    RT_REG32(RT_EU_DEMUX + RT_EU_DISPATCH_FIFO) = (uint32_t)(uintptr_t)fn;
    RT_REG32(RT_EU_DEMUX + RT_EU_DISPATCH_FIFO) = (uint32_t)(uintptr_t)arg;
  }
  fn(arg);
  if (nb_cores > 1) team_barrier_now();
  team_size = 1;
}

void rt_team_barrier(void) {
  if (team_size <= 1) return;
  team_barrier_now();
}

int rt_core_id(void) {
  uint32_t h = rt_read_mhartid();
  return rt_hart_is_fc(h) ? -1 : (int)RT_HART_CORE(h);
}

int rt_nb_cores(void) {
  return rt_is_fc() ? 1 : (int)team_size;
}

int rt_is_fc(void) {
  return rt_hart_is_fc(rt_read_mhartid());
}
