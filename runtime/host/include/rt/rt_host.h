/*
 * Host-only additions to rt/rt.h, for tests and tools that drive the host backend.
 */
#ifndef RT_RT_HOST_H
#define RT_RT_HOST_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The arenas that stand for L1 (RT_L1_SIZE bytes) and L2 (RT_L2_SIZE bytes). DMA and uDMA
 * transfers must stay inside them; rt_l1_alloc / rt_l2_alloc hand out parts of them. */
void* rt_host_l1_base(void);
void* rt_host_l2_base(void);

/* Forgets every L2 allocation (on GAP8 the L2 heap is never freed; tests that run many
 * programs in one process need it). */
void rt_host_l2_free_all(void);

/* Forgets the L3 image read so far: the next rt_l3_read loads RT_L3_IMAGE again. */
void rt_host_l3_reset(void);

/* Region statistics recorded so far: number of regions seen, and for region index i (in
 * order of first use) its id, name and how many times it began. */
int rt_host_region_count(void);
int rt_host_region_info(int i, int* id, const char** name, uint32_t* begins);

#ifdef __cplusplus
}
#endif

#endif /* RT_RT_HOST_H */
