/*
 * L1 and L2 linear allocators over the heaps the linker script leaves (gap8.ld). Meant to
 * be called from one core at a time (the FC or cluster core 0), like the generated code
 * does: it plans its own offsets and takes one block up front.
 */
#include "rt/rt.h"

extern char __rt_l1_heap_start[];
extern char __rt_l1_heap_end[];
extern char __rt_l2_heap_start[];
extern char __rt_l2_heap_end[];

#define RT_ALLOC_ALIGN 8u

static uint32_t l1_used;
static uint32_t l2_used;

static void* bump(char* start, char* end, uint32_t* used, uint32_t size) {
  uint32_t avail = (uint32_t)(end - start) - *used;
  uint32_t rounded = (size + RT_ALLOC_ALIGN - 1) & ~(RT_ALLOC_ALIGN - 1);
  if (rounded < size || rounded > avail) return 0;
  void* p = start + *used;
  *used += rounded;
  return p;
}

void* rt_l1_alloc(uint32_t size) {
  return bump(__rt_l1_heap_start, __rt_l1_heap_end, &l1_used, size);
}

void rt_l1_free_all(void) {
  l1_used = 0;
}

void* rt_l2_alloc(uint32_t size) {
  return bump(__rt_l2_heap_start, __rt_l2_heap_end, &l2_used, size);
}
