/*
 * The GAP SDK's board-support RAM API (bsp/ram.h), the subset generated code uses: the
 * HyperRAM as a device with an allocator, and reads and writes between it and L2. Here the
 * runtime's L3 (rt_l3_*) is the HyperRAM; addresses are byte offsets in it.
 */
#ifndef BSP_RAM_H
#define BSP_RAM_H

#include "pmsis.h"

#ifdef __cplusplus
extern "C" {
#endif

struct pi_ram_conf {
  int unused;
};

int pi_ram_open(struct pi_device* device);
void pi_ram_close(struct pi_device* device);
/* Hands out size bytes of the RAM at *addr; 0, or -1 when they do not fit. */
int pi_ram_alloc(struct pi_device* device, uint32_t* addr, uint32_t size);
int pi_ram_free(struct pi_device* device, uint32_t addr, uint32_t size);
/* RAM -> L2 (pi_ram_addr: in the RAM, addr: in L2); _async ends with task. */
void pi_ram_read(struct pi_device* device, uint32_t pi_ram_addr, void* addr, uint32_t size);
void pi_ram_read_async(struct pi_device* device, uint32_t pi_ram_addr, void* addr, uint32_t size,
                       pi_task_t* task);
/* L2 -> RAM, returns once the bytes are there. */
void pi_ram_write(struct pi_device* device, uint32_t pi_ram_addr, void* addr, uint32_t size);

/* The reads of a layer's weights as inline bodies too, as pmsis_rt/implem.h has the cluster
 * calls (pmsis.c defines the functions). */
#if defined(__GNUC__) && !defined(PI_RT_NO_INLINE)
extern __inline__ __attribute__((gnu_inline)) void pi_ram_read(struct pi_device* device,
                                                               uint32_t pi_ram_addr, void* addr,
                                                               uint32_t size) {
  (void)device;
  rt_l3_read(addr, pi_ram_addr, size);
}

extern __inline__ __attribute__((gnu_inline)) void pi_ram_read_async(struct pi_device* device,
                                                                     uint32_t pi_ram_addr,
                                                                     void* addr, uint32_t size,
                                                                     pi_task_t* task) {
  (void)device;
  task->kind = PI_RT_TASK_L3;
  task->id = rt_l3_read_async(addr, pi_ram_addr, size);
}
#endif

#ifdef __cplusplus
}
#endif

#endif /* BSP_RAM_H */
