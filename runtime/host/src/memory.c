/*
 * L1 / L2 arenas, their linear allocators, the cluster DMA as checked copies and the uDMA
 * L3 reads (from the file named by RT_L3_IMAGE). A transfer that leaves its arena is a
 * usage error: the message names the transfer and the process exits with status 3.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "rt/rt.h"
#include "rt/rt_host.h"

#define RT_L3_SIZE (8u * 1024 * 1024)
#define RT_ALLOC_ALIGN 8u
/* The L1 heap sits where it does on GAP8: after the stacks and the runtime's variables. */
#define RT_L1_HEAP_OFFSET ((uint32_t)RT_L1_SIZE - (uint32_t)RT_L1_HEAP_SIZE)
#define RT_DMA_MAX_PENDING 64 /* per core; more means missing rt_dma_wait calls */

static unsigned char l1_arena[RT_L1_SIZE] __attribute__((aligned(64)));
static unsigned char l2_arena[RT_L2_SIZE] __attribute__((aligned(64)));
static uint32_t l1_used;
static uint32_t l2_used;

void* rt_host_l1_base(void) {
  return l1_arena;
}
void* rt_host_l2_base(void) {
  return l2_arena;
}

static void* bump(unsigned char* heap, uint32_t heap_size, uint32_t* used, uint32_t size) {
  uint32_t rounded = (size + RT_ALLOC_ALIGN - 1) & ~(RT_ALLOC_ALIGN - 1);
  if (rounded < size || rounded > heap_size - *used) return NULL;
  void* p = heap + *used;
  *used += rounded;
  return p;
}

void* rt_l1_alloc(uint32_t size) {
  return bump(l1_arena + RT_L1_HEAP_OFFSET, RT_L1_HEAP_SIZE, &l1_used, size);
}

void rt_l1_free_all(void) {
  l1_used = 0;
}

void* rt_l2_alloc(uint32_t size) {
  return bump(l2_arena, RT_L2_SIZE, &l2_used, size);
}

void rt_host_l2_free_all(void) {
  l2_used = 0;
}

/* ---- DMA -------------------------------------------------------------------------------- */

typedef struct {
  const char* kind;
  const void* l1;
  const void* l2;
  uint32_t size, stride, line;
  int two_d;
} rt_transfer_t;

static int inside(const void* p, uint64_t len, const unsigned char* base, uint32_t size) {
  uintptr_t a = (uintptr_t)p, b = (uintptr_t)base;
  return a >= b && a - b <= size && len <= size - (a - b);
}

static void transfer_fail(const rt_transfer_t* t, const char* why) {
  if (t->two_d) {
    rt_host_fatal("%s: %s (l1=%p l2=%p size=%u stride=%u line=%u)", t->kind, why, t->l1, t->l2,
                  t->size, t->stride, t->line);
  }
  rt_host_fatal("%s: %s (l1=%p l2=%p size=%u)", t->kind, why, t->l1, t->l2, t->size);
}

/* Bytes of L2 a transfer spans, from its first byte to its last. */
static uint64_t l2_extent(const rt_transfer_t* t) {
  if (!t->two_d || t->line >= t->size) return t->size;
  uint64_t full = t->size / t->line, tail = t->size % t->line;
  return tail ? full * t->stride + tail : (full - 1) * t->stride + t->line;
}

static __thread uint32_t dma_next_id = 1;
static __thread rt_dma_id_t dma_pending[RT_DMA_MAX_PENDING];
static __thread int dma_pending_count;

static rt_dma_id_t dma_run(const rt_transfer_t* t, int to_l1) {
  if (rt_host_core < 0) transfer_fail(t, "the cluster DMA is not reachable from the FC");
  if (t->two_d && t->line == 0) transfer_fail(t, "2D line length is 0");
  if (!inside(t->l1, t->size, l1_arena, RT_L1_SIZE))
    transfer_fail(t, "the L1 side is outside the L1 arena");
  if (!inside(t->l2, l2_extent(t), l2_arena, RT_L2_SIZE))
    transfer_fail(t, "the L2 side is outside the L2 arena");
  if (dma_pending_count == RT_DMA_MAX_PENDING)
    transfer_fail(t, "too many transfers not waited for (missing rt_dma_wait?)");
  unsigned char* l1 = (unsigned char*)(uintptr_t)t->l1;
  unsigned char* l2 = (unsigned char*)(uintptr_t)t->l2;
  uint32_t step = t->two_d ? t->line : t->size;
  uint32_t stride = t->two_d ? t->stride : t->size;
  for (uint32_t done = 0; done < t->size; done += step, l2 += stride) {
    uint32_t n = t->size - done < step ? t->size - done : step;
    if (to_l1) {
      memmove(l1 + done, l2, n);
    } else {
      memmove(l2, l1 + done, n);
    }
  }
  rt_dma_id_t id = (rt_dma_id_t)(dma_next_id++ & 0x7FFFFFFFu);
  dma_pending[dma_pending_count++] = id;
  return id;
}

rt_dma_id_t rt_dma_l2_to_l1(void* l1, const void* l2, uint32_t size) {
  rt_transfer_t t = {"rt_dma_l2_to_l1", l1, l2, size, 0, 0, 0};
  return dma_run(&t, 1);
}

rt_dma_id_t rt_dma_l1_to_l2(void* l2, const void* l1, uint32_t size) {
  rt_transfer_t t = {"rt_dma_l1_to_l2", l1, l2, size, 0, 0, 0};
  return dma_run(&t, 0);
}

rt_dma_id_t rt_dma_l2_to_l1_2d(void* l1, const void* l2, uint32_t size, uint32_t stride,
                               uint32_t line) {
  rt_transfer_t t = {"rt_dma_l2_to_l1_2d", l1, l2, size, stride, line, 1};
  return dma_run(&t, 1);
}

rt_dma_id_t rt_dma_l1_to_l2_2d(void* l2, const void* l1, uint32_t size, uint32_t stride,
                               uint32_t line) {
  rt_transfer_t t = {"rt_dma_l1_to_l2_2d", l1, l2, size, stride, line, 1};
  return dma_run(&t, 0);
}

void rt_dma_wait(rt_dma_id_t id) {
  for (int i = 0; i < dma_pending_count; i++) {
    if (dma_pending[i] == id) {
      dma_pending[i] = dma_pending[--dma_pending_count];
      return;
    }
  }
  rt_host_fatal("rt_dma_wait: id %d is not a transfer in flight on core %d (waited twice?)", id,
                rt_host_core);
}

/* ---- uDMA from L3 ----------------------------------------------------------------------- */

static unsigned char* l3_image;
static uint32_t l3_size;
static int l3_loaded;

static void l3_load(void) {
  l3_loaded = 1;
  const char* path = getenv("RT_L3_IMAGE");
  if (!path || !*path) return; /* no image: the HyperRAM reads as zeros */
  FILE* f = fopen(path, "rb");
  if (!f) rt_host_fatal("RT_L3_IMAGE: cannot open '%s'", path);
  l3_image = (unsigned char*)malloc(RT_L3_SIZE);
  if (!l3_image) rt_host_fatal("RT_L3_IMAGE: out of memory");
  size_t n = fread(l3_image, 1, RT_L3_SIZE, f);
  int extra = fgetc(f) != EOF;
  fclose(f);
  if (extra) rt_host_fatal("RT_L3_IMAGE: '%s' is larger than the 8 MB HyperRAM", path);
  l3_size = (uint32_t)n;
}

void rt_host_l3_reset(void) {
  free(l3_image);
  l3_image = NULL;
  l3_size = 0;
  l3_loaded = 0;
}

rt_l3_id_t rt_l3_read_async(void* l2, uint32_t l3_offset, uint32_t size) {
  if (rt_host_core >= 0)
    rt_host_fatal("rt_l3_read: called on cluster core %d; only the FC drives the uDMA",
                  rt_host_core);
  if (!inside(l2, size, l2_arena, RT_L2_SIZE))
    rt_host_fatal("rt_l3_read: the L2 side is outside the L2 arena (l2=%p l3=0x%x size=%u)", l2,
                  l3_offset, size);
  if ((uint64_t)l3_offset + size > RT_L3_SIZE)
    rt_host_fatal("rt_l3_read: the L3 side is outside the 8 MB HyperRAM (l2=%p l3=0x%x size=%u)",
                  l2, l3_offset, size);
  if (!l3_loaded) l3_load();
  unsigned char* dst = (unsigned char*)l2;
  uint32_t have = l3_offset < l3_size ? l3_size - l3_offset : 0;
  if (have > size) have = size;
  if (have) memcpy(dst, l3_image + l3_offset, have);
  memset(dst + have, 0, size - have);
  return 0;
}

void rt_l3_wait(rt_l3_id_t id) {
  (void)id;
}

void rt_l3_read(void* l2, uint32_t l3_offset, uint32_t size) {
  rt_l3_wait(rt_l3_read_async(l2, l3_offset, size));
}

void rt_l3_write(uint32_t l3_offset, const void* l2, uint32_t size) {
  if (rt_host_core >= 0)
    rt_host_fatal("rt_l3_write: called on cluster core %d; only the FC drives the uDMA",
                  rt_host_core);
  if (!inside(l2, size, l2_arena, RT_L2_SIZE))
    rt_host_fatal("rt_l3_write: the L2 side is outside the L2 arena (l2=%p l3=0x%x size=%u)", l2,
                  l3_offset, size);
  if ((uint64_t)l3_offset + size > RT_L3_SIZE)
    rt_host_fatal("rt_l3_write: the L3 side is outside the 8 MB HyperRAM (l2=%p l3=0x%x size=%u)",
                  l2, l3_offset, size);
  if (!l3_loaded) l3_load();
  if (!l3_image) {
    l3_image = (unsigned char*)calloc(RT_L3_SIZE, 1);
    if (!l3_image) rt_host_fatal("rt_l3_write: out of memory");
  }
  if (l3_offset > l3_size) memset(l3_image + l3_size, 0, l3_offset - l3_size);
  memcpy(l3_image + l3_offset, l2, size);
  if (l3_offset + size > l3_size) l3_size = l3_offset + size;
}
