/*
 * GAP8 register map used by the target runtime (facts: design/GAP8.md). Private to
 * runtime/gap8; the emulator implements the same addresses.
 */
#ifndef RT_GAP8_REGS_H
#define RT_GAP8_REGS_H

#include <stdint.h>

#define RT_REG32(a) (*(volatile uint32_t*)(uintptr_t)(a))

/* mhartid = cluster << 5 | core. The cluster itself has id 0; the FC 32 (31 on pulp-open). */
#define RT_HART_CORE(h) ((h)&0x1F)
#define RT_HART_CLUSTER(h) (((h) >> 5) & 0x3F)
#define RT_FC_CLUSTER_GAP8 32
#define RT_FC_CLUSTER_PULP_OPEN 31

/* Cluster control. */
#define RT_CL_CTRL 0x10200000u
#define RT_CL_FETCH_ENABLE (RT_CL_CTRL + 0x08)
#define RT_CL_BOOT_ADDR(i) (RT_CL_CTRL + 0x40 + 4 * (i))
#define RT_CL_ICACHE_ENABLE 0x10201400u

/* Cluster timer (core clock). */
#define RT_CL_TIMER 0x10200400u
#define RT_TIMER_CFG 0x0
#define RT_TIMER_CNT_LO 0x8
#define RT_TIMER_ENABLE 0x1
#define RT_TIMER_RESET 0x2

/* Event unit: global view (any master, e.g. the FC) and the per-core demux view. */
#define RT_EU_GLOBAL 0x10200800u
#define RT_EU_DEMUX 0x10204000u
#define RT_EU_MASK 0x00
#define RT_EU_MASK_CLR 0x04
#define RT_EU_MASK_SET 0x08
#define RT_EU_BUFFER 0x1C
#define RT_EU_BUFFER_CLR 0x28
#define RT_EU_WAIT 0x38
#define RT_EU_WAIT_CLR 0x3C
#define RT_EU_DISPATCH_FIFO 0x80
#define RT_EU_DISPATCH_TEAM 0x84
#define RT_EU_SW_EVENT(e) (0x100 + 4 * (e))
#define RT_EU_BARRIER(b) (0x200 + 0x20 * (b))
#define RT_EU_BAR_MASK 0x00
#define RT_EU_BAR_STATUS 0x04
#define RT_EU_BAR_TARGET 0x0C
#define RT_EU_BAR_TRIG_WAIT_CLR 0x1C

/* Event bits. */
#define RT_EVT_SW_CLUSTER_CALL 0 /* FC -> core 0: a cluster call is in the mailbox */
#define RT_EVT_DMA 8
#define RT_EVT_BARRIER 16
#define RT_EVT_DISPATCH 18

/* Cluster DMA (mchan v6), per-core channel. */
#define RT_DMA_DEMUX 0x10204400u
#define RT_DMA_CMD 0x0
#define RT_DMA_STATUS 0x4
#define RT_DMA_CMD_LEN_MAX 0xFFFFu
#define RT_DMA_CMD_TO_L1 (1u << 16)
#define RT_DMA_CMD_INC (1u << 17)
#define RT_DMA_CMD_2D (1u << 18)
#define RT_DMA_CMD_EVENT (1u << 19)

/* uDMA HyperBus (peripheral 3), RX channel = L3 -> L2. */
#define RT_UDMA_BASE 0x1A102000u
#define RT_UDMA_CLOCK_GATING (RT_UDMA_BASE + 0x780)
#define RT_UDMA_HYPER_ID 3
#define RT_UDMA_RX_ADDR (RT_UDMA_BASE + RT_UDMA_HYPER_ID * 0x80 + 0x00)
#define RT_UDMA_RX_SIZE (RT_UDMA_BASE + RT_UDMA_HYPER_ID * 0x80 + 0x04)
#define RT_UDMA_RX_CFG (RT_UDMA_BASE + RT_UDMA_HYPER_ID * 0x80 + 0x08)
#define RT_UDMA_EXT_ADDR (RT_UDMA_BASE + RT_UDMA_HYPER_ID * 0x80 + 0x20)
#define RT_UDMA_CFG_EN (1u << 4)
#define RT_UDMA_CFG_PENDING (1u << 5)

/* Console (one character per 32-bit write), exit register, debug device (region markers). */
#define RT_CONSOLE_GAP8 0x1A110000u
#define RT_CONSOLE_PULP_OPEN 0x1A10F000u
#define RT_CONSOLE_OFFSET(cluster, core) (((uint32_t)(cluster) << 7) + ((uint32_t)(core) << 3))
#define RT_EXIT_REG 0x1A1040A0u
#define RT_DEBUG_BASE 0x1A1F0000u
#define RT_DEBUG_REGION_BEGIN (RT_DEBUG_BASE + 0x0)
#define RT_DEBUG_REGION_END (RT_DEBUG_BASE + 0x4)
#define RT_DEBUG_REGION_NAME (RT_DEBUG_BASE + 0x8)

static inline uint32_t rt_read_mhartid(void) {
  uint32_t h;
  __asm__ volatile("csrr %0, mhartid" : "=r"(h));
  return h;
}

#endif /* RT_GAP8_REGS_H */
