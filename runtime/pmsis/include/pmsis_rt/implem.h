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

/* A call outside the subset: prints "pmsis error: <what> is not implemented" and ends the
 * run with status 3. */
void pi_rt_unsupported(const char* what);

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

#ifdef PMSIS_VENDOR_API
/* The rest of what the vendor's headers declare inline: copies described by a structure,
 * the cluster's size; callbacks, task pushes and a DMA flush are outside the subset. */
static inline int pi_cl_cluster_nb_cores(void) {
  return RT_MAX_CORES;
}

static inline void pi_cl_dma_memcpy(pi_cl_dma_copy_t* copy) {
  pi_cl_dma_cmd_t c;
  pi_cl_dma_cmd(copy->ext, copy->loc, copy->size, copy->dir, &c);
  copy->id = (uint32_t)c.id;
}

static inline void pi_cl_dma_memcpy_2d(pi_cl_dma_copy_2d_t* copy) {
  pi_cl_dma_cmd_t c;
  pi_cl_dma_cmd_2d(copy->ext, copy->loc, copy->size, copy->stride, copy->length, copy->dir, &c);
  copy->id = (uint32_t)c.id;
}

static inline void pi_cl_dma_wait(void* copy) {
  rt_dma_wait((rt_dma_id_t)((pi_cl_dma_copy_t*)copy)->id);
}

static inline void pi_cl_dma_flush(void) {
  pi_rt_unsupported("pi_cl_dma_flush");
}

static inline pi_task_t* pi_task_callback(pi_task_t* task, void (*callback)(void*), void* arg) {
  (void)callback;
  (void)arg;
  pi_rt_unsupported("pi_task_callback");
  return task;
}

static inline void pi_task_push(pi_task_t* task) {
  (void)task;
  pi_rt_unsupported("pi_task_push");
}

static inline void pi_task_destroy(pi_task_t* task) {
  (void)task;
}
#else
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

/* The calls on a layer's path that the API declares as functions (pmsis.c defines them), as
 * inline bodies too: an optimised program then calls the runtime directly, as a runtime-API
 * one does, and runs no wrapper code of its own between them (each wrapper would be a few
 * more lines through the cluster's 4 KB instruction cache at every layer, docs/board.md).
 * GNU inline definitions only serve inlining; they never make a copy of their own, so the
 * function stays pmsis.c's wherever it is not inlined. pi_cl_l1_malloc stays a call: with
 * its block count inline too, every node function grows by another 12 to 20 bytes, which
 * moves the later ones against the kernels (the free's count costs about what its call did). */
#if defined(__GNUC__) && !defined(PI_RT_NO_INLINE)
#define PI_RT_INLINE extern __inline__ __attribute__((gnu_inline))

PI_RT_INLINE void pi_cl_team_fork(int nb_cores, void (*entry)(void*), void* arg) {
  rt_team_fork(nb_cores > 0 ? nb_cores : RT_MAX_CORES, entry, arg);
}

/* The L1 blocks held (pi_cl_l1_malloc, pmsis.c). */
extern int pi_rt_l1_blocks;

PI_RT_INLINE void pi_cl_l1_free(struct pi_device* device, void* chunk, int size) {
  (void)device;
  (void)size;
  if (chunk && pi_rt_l1_blocks > 0 && --pi_rt_l1_blocks == 0) rt_l1_free_all();
}

PI_RT_INLINE int pi_cluster_send_task_to_cl(struct pi_device* device,
                                            struct pi_cluster_task* task) {
  (void)device;
  rt_cluster_call(task->entry, task->arg);
  return 0;
}

PI_RT_INLINE int pi_cluster_send_task_to_cl_async(struct pi_device* device,
                                                  struct pi_cluster_task* task, pi_task_t* end) {
  (void)device;
  rt_cluster_call_async(task->entry, task->arg);
  end->kind = PI_RT_TASK_CLUSTER;
  end->id = 0;
  return 0;
}

#undef PI_RT_INLINE
#endif

/* Performance counters. PI_PERF_CYCLES (and PI_PERF_ACTIVE_CYCLES, the same here) is the
 * timer of the calling core's domain, the cluster's (shared by its cores, as the API's event
 * list says) or the FC's, which pi_perf_reset sets to 0 and pi_perf_start and pi_perf_stop
 * enable and disable, so that it keeps its count between a stop and a start; other events
 * read 0. On GAP8, with the address map on the include path (the flow's builds), the timers
 * themselves do this and a read is rt_cycles(): a PMSIS program then measures with the code
 * of the runtime-API one, and its hot code is no larger (the cluster's instruction cache is
 * 4 KB, docs/board.md). Elsewhere (the host, whose clock does not stop) pmsis.c keeps the
 * count in software. */
#if defined(__riscv) && defined(__has_include)
#if __has_include("gap8_map.h")
#define PI_RT_PERF_TIMER 1
#endif
#endif

void pi_rt_perf_reset(void);
void pi_rt_perf_enable(int on);
#ifdef PI_RT_PERF_TIMER
#define pi_rt_perf_count() rt_cycles()
#else
unsigned int pi_rt_perf_count(void);
#endif

static inline void pi_perf_conf(unsigned events) {
  (void)events;
}

static inline void pi_perf_reset(void) {
  pi_rt_perf_reset();
}

static inline void pi_perf_start(void) {
  pi_rt_perf_enable(1);
}

static inline void pi_perf_stop(void) {
  pi_rt_perf_enable(0);
}

static inline unsigned int pi_perf_read(int id) {
  return id == PI_PERF_CYCLES || id == PI_PERF_ACTIVE_CYCLES ? pi_rt_perf_count() : 0;
}

#ifdef __cplusplus
}
#endif

#endif /* PMSIS_RT_IMPLEM_H */
