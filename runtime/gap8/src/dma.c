/*
 * Cluster DMA on the calling core's mchan channel (v6 command word). A runtime transfer
 * may take several hardware transfers (drivers split 1D copies above 32 KB and 2D
 * transfers whose line or stride reaches 32 KB); its id is the mask of their hardware ids.
 */
#include "internal.h"
#include "rt/rt.h"

#define RT_DMA_PIECE_MAX 0x8000u    /* bytes per hardware transfer */
#define RT_DMA_2D_FIELD_MAX 0x8000u /* line and stride must stay below this */
#define RT_DMA_MAX_IN_FLIGHT 2      /* hardware ids one call may hold before it waits */

typedef struct {
  uint32_t mask; /* hardware ids in flight */
  int count;     /* number of bits in mask */
  uint32_t dir;  /* RT_DMA_CMD_TO_L1 or 0 */
} rt_dma_batch_t;

static void dma_wait_mask(uint32_t mask) {
  if (!mask) return;
  while (RT_REG32(RT_DMA_DEMUX + RT_DMA_STATUS) & mask) rt_eu_wait_only(1u << RT_EVT_DMA);
  RT_REG32(RT_DMA_DEMUX + RT_DMA_STATUS) = mask; /* free the ids */
}

/* One hardware transfer; returns its id's bit. */
static inline uint32_t dma_issue(uint32_t cmd, uint32_t l1, uint32_t ext, int two_d,
                                 uint32_t word2) {
  uint32_t id = RT_REG32(RT_DMA_DEMUX + RT_DMA_CMD);
  RT_REG32(RT_DMA_DEMUX + RT_DMA_CMD) = cmd;
  RT_REG32(RT_DMA_DEMUX + RT_DMA_CMD) = l1;
  RT_REG32(RT_DMA_DEMUX + RT_DMA_CMD) = ext;
  if (two_d) RT_REG32(RT_DMA_DEMUX + RT_DMA_CMD) = word2;
  return 1u << id;
}

static void dma_push(rt_dma_batch_t* b, uint32_t l1, uint32_t ext, uint32_t len, int two_d,
                     uint32_t stride, uint32_t line) {
  if (b->count == RT_DMA_MAX_IN_FLIGHT) {
    /* Keep the 16 global ids available to the other cores. */
    dma_wait_mask(b->mask);
    b->mask = 0;
    b->count = 0;
  }
  uint32_t cmd = len | b->dir | RT_DMA_CMD_INC | RT_DMA_CMD_EVENT | (two_d ? RT_DMA_CMD_2D : 0);
  b->mask |= dma_issue(cmd, l1, ext, two_d, (stride << 16) | line);
  b->count++;
}

static void dma_1d(rt_dma_batch_t* b, uint32_t l1, uint32_t ext, uint32_t size) {
  while (size > 0) {
    uint32_t n = size < RT_DMA_PIECE_MAX ? size : RT_DMA_PIECE_MAX;
    dma_push(b, l1, ext, n, 0, 0, 0);
    l1 += n;
    ext += n;
    size -= n;
  }
}

static rt_dma_id_t dma_2d(uint32_t dir, uint32_t l1, uint32_t ext, uint32_t size, uint32_t stride,
                          uint32_t line) {
  if (size <= RT_DMA_PIECE_MAX && line < size && stride != line && size % line == 0 &&
      stride < RT_DMA_2D_FIELD_MAX) {
    /* The common case: one hardware 2D transfer. */
    uint32_t cmd = size | dir | RT_DMA_CMD_INC | RT_DMA_CMD_EVENT | RT_DMA_CMD_2D;
    return (rt_dma_id_t)dma_issue(cmd, l1, ext, 1, (stride << 16) | line);
  }
  rt_dma_batch_t b = {0, 0, dir};
  if (line == 0 || line >= size || stride == line) {
    dma_1d(&b, l1, ext, size); /* a single line, or lines that touch: contiguous */
    return (rt_dma_id_t)b.mask;
  }
  uint32_t lines = size / line;
  uint32_t tail = size - lines * line;
  if (line < RT_DMA_2D_FIELD_MAX && stride < RT_DMA_2D_FIELD_MAX) {
    uint32_t per_piece = RT_DMA_PIECE_MAX / line; /* >= 1 since line < 32 KB */
    while (lines > 0) {
      uint32_t n = lines < per_piece ? lines : per_piece;
      if (n == 1) {
        dma_push(&b, l1, ext, line, 0, 0, 0);
      } else {
        dma_push(&b, l1, ext, n * line, 1, stride, line);
      }
      l1 += n * line;
      ext += n * stride;
      lines -= n;
    }
  } else {
    for (; lines > 0; lines--) {
      dma_1d(&b, l1, ext, line);
      l1 += line;
      ext += stride;
    }
  }
  if (tail) dma_1d(&b, l1, ext, tail);
  return (rt_dma_id_t)b.mask;
}

rt_dma_id_t rt_dma_l2_to_l1(void* l1, const void* l2, uint32_t size) {
  if (size - 1 < RT_DMA_PIECE_MAX) {
    uint32_t cmd = size | RT_DMA_CMD_TO_L1 | RT_DMA_CMD_INC | RT_DMA_CMD_EVENT;
    return (rt_dma_id_t)dma_issue(cmd, (uint32_t)(uintptr_t)l1, (uint32_t)(uintptr_t)l2, 0, 0);
  }
  rt_dma_batch_t b = {0, 0, RT_DMA_CMD_TO_L1};
  dma_1d(&b, (uint32_t)(uintptr_t)l1, (uint32_t)(uintptr_t)l2, size);
  return (rt_dma_id_t)b.mask;
}

rt_dma_id_t rt_dma_l1_to_l2(void* l2, const void* l1, uint32_t size) {
  if (size - 1 < RT_DMA_PIECE_MAX) {
    uint32_t cmd = size | RT_DMA_CMD_INC | RT_DMA_CMD_EVENT;
    return (rt_dma_id_t)dma_issue(cmd, (uint32_t)(uintptr_t)l1, (uint32_t)(uintptr_t)l2, 0, 0);
  }
  rt_dma_batch_t b = {0, 0, 0};
  dma_1d(&b, (uint32_t)(uintptr_t)l1, (uint32_t)(uintptr_t)l2, size);
  return (rt_dma_id_t)b.mask;
}

rt_dma_id_t rt_dma_l2_to_l1_2d(void* l1, const void* l2, uint32_t size, uint32_t stride,
                               uint32_t line) {
  return dma_2d(RT_DMA_CMD_TO_L1, (uint32_t)(uintptr_t)l1, (uint32_t)(uintptr_t)l2, size, stride,
                line);
}

rt_dma_id_t rt_dma_l1_to_l2_2d(void* l2, const void* l1, uint32_t size, uint32_t stride,
                               uint32_t line) {
  return dma_2d(0, (uint32_t)(uintptr_t)l1, (uint32_t)(uintptr_t)l2, size, stride, line);
}

void rt_dma_wait(rt_dma_id_t id) {
  dma_wait_mask((uint32_t)id);
}
