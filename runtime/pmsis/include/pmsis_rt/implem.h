/*
 * What PMSIS leaves to a chip's implementation, on the project's runtime (rt/rt.h): the
 * structures behind the API's opaque types and the bodies of its inline functions. The same
 * text serves the project's declarations (pmsis_rt/api.h) and the vendor's.
 */
#ifndef PMSIS_RT_IMPLEM_H
#define PMSIS_RT_IMPLEM_H

#include "rt/rt.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a task waits for: the kind of call that took it and that call's runtime id. */
typedef enum {
  PI_RT_TASK_DONE,    /* nothing in flight: a call that finished before returning */
  PI_RT_TASK_L3,      /* pi_ram_read_async: rt_l3_wait(id) */
  PI_RT_TASK_CLUSTER, /* pi_cluster_send_task_to_cl_async: rt_cluster_wait() */
  PI_RT_TASK_CAMERA,  /* pi_camera_capture_async: rt_camera_wait(id) */
  PI_RT_TASK_SPI      /* pi_spi_send_async: rt_spi_wait(id) */
} pi_rt_task_kind_e;

struct pi_task {
  pi_rt_task_kind_e kind;
  int id;
};

/* A cluster DMA transfer: the runtime's id of its hardware transfers. */
struct pi_cl_dma_cmd_s {
  rt_dma_id_t id;
};

/* Core 0..7 on the cluster; the FC is core 0 of cluster 32, as on GAP8. */
int pi_core_id(void);
int pi_cluster_id(void);

static inline pi_task_t* pi_task_block(pi_task_t* task) {
  task->kind = PI_RT_TASK_DONE;
  task->id = -1;
  return task;
}

static inline void pi_task_wait_on(pi_task_t* task) {
  switch (task->kind) {
    case PI_RT_TASK_L3:
      rt_l3_wait(task->id);
      break;
    case PI_RT_TASK_CLUSTER:
      rt_cluster_wait();
      break;
    case PI_RT_TASK_CAMERA:
      rt_camera_wait(task->id);
      break;
    case PI_RT_TASK_SPI:
      rt_spi_wait(task->id);
      break;
    case PI_RT_TASK_DONE:
      break;
  }
  task->kind = PI_RT_TASK_DONE;
}

static inline int pmsis_kickoff(void* arg) {
  ((void (*)(void))arg)();
  return 0;
}

static inline void pmsis_exit(int err) {
  rt_exit(err);
}

#ifndef PMSIS_VENDOR_API
/* The vendor's headers define these two themselves. */
static inline struct pi_cluster_task* pi_cluster_task(struct pi_cluster_task* task,
                                                      void (*entry)(void*), void* arg) {
  task->entry = entry;
  task->arg = arg;
  task->stacks = (void*)0;
  task->stack_size = 0;
  task->slave_stack_size = 0;
  task->nb_cores = 0;
  return task;
}
#endif

/* The cluster DMA: a command is one runtime transfer (which the runtime may cut into
 * several hardware transfers), waited for exactly once. */
static inline void pi_cl_dma_cmd(uint32_t ext, uint32_t loc, uint32_t size, pi_cl_dma_dir_e dir,
                                 pi_cl_dma_cmd_t* cmd) {
  cmd->id = dir == PI_CL_DMA_DIR_EXT2LOC
                ? rt_dma_l2_to_l1((void*)(uintptr_t)loc, (const void*)(uintptr_t)ext, size)
                : rt_dma_l1_to_l2((void*)(uintptr_t)ext, (const void*)(uintptr_t)loc, size);
}

static inline void pi_cl_dma_cmd_2d(uint32_t ext, uint32_t loc, uint32_t size, uint32_t stride,
                                    uint32_t length, pi_cl_dma_dir_e dir, pi_cl_dma_cmd_t* cmd) {
  cmd->id = dir == PI_CL_DMA_DIR_EXT2LOC
                ? rt_dma_l2_to_l1_2d((void*)(uintptr_t)loc, (const void*)(uintptr_t)ext, size,
                                     stride, length)
                : rt_dma_l1_to_l2_2d((void*)(uintptr_t)ext, (const void*)(uintptr_t)loc, size,
                                     stride, length);
}

static inline void pi_cl_dma_cmd_wait(pi_cl_dma_cmd_t* cmd) {
  rt_dma_wait(cmd->id);
}

/* Performance counters: PI_PERF_CYCLES (and PI_PERF_ACTIVE_CYCLES, the same here) count the
 * runtime's cycles of the calling core's domain (rt_cycles: the cluster timer, shared by the
 * cluster's cores as on GAP8, or the FC's counter) while started; other events read 0. */
typedef struct {
  uint32_t counted; /* cycles counted before the last start */
  uint32_t since;   /* rt_cycles() at the last start */
  int running;
} pi_rt_perf_t;
extern pi_rt_perf_t pi_rt_perf[2]; /* [0]: the cluster, [1]: the FC */

static inline pi_rt_perf_t* pi_rt_perf_here(void) {
  return &pi_rt_perf[rt_is_fc() ? 1 : 0];
}

static inline void pi_perf_conf(unsigned events) {
  (void)events;
}

static inline void pi_perf_reset(void) {
  pi_rt_perf_t* p = pi_rt_perf_here();
  p->counted = 0;
  p->since = rt_cycles();
}

static inline void pi_perf_start(void) {
  pi_rt_perf_t* p = pi_rt_perf_here();
  if (!p->running) p->since = rt_cycles();
  p->running = 1;
}

static inline void pi_perf_stop(void) {
  pi_rt_perf_t* p = pi_rt_perf_here();
  if (p->running) p->counted += rt_cycles() - p->since;
  p->running = 0;
}

static inline unsigned int pi_perf_read(int id) {
  const pi_rt_perf_t* p = pi_rt_perf_here();
  if (id != PI_PERF_CYCLES && id != PI_PERF_ACTIVE_CYCLES) return 0;
  return p->counted + (p->running ? rt_cycles() - p->since : 0);
}

#ifdef __cplusplus
}
#endif

#endif /* PMSIS_RT_IMPLEM_H */
