/*
 * GAP8 registers used by the target runtime (facts: design/GAP8.md). Private to
 * runtime/gap8. Every address comes from gap8_map.h, which the build generates from the
 * emulator's address table (runtime/emu/address_map.def), and so do the offsets of the
 * registers inside the event unit and the DMA; this file adds the barrier's registers and
 * the bit fields.
 */
#ifndef RT_GAP8_REGS_H
#define RT_GAP8_REGS_H

#include <stdint.h>

#include "gap8_map.h"

#define RT_REG32(a) (*(volatile uint32_t*)(uintptr_t)(a))

/* mhartid = cluster << 5 | core. The cluster itself has id 0; the FC 32 (31 on pulp-open). */
#define RT_HART_CORE(h) ((h)&0x1F)
#define RT_HART_CLUSTER(h) (((h) >> 5) & 0x3F)
#define RT_FC_CLUSTER_GAP8 32
#define RT_FC_CLUSTER_PULP_OPEN 31

/* Cluster control. */
#define RT_CL_CTRL RT_MAP_CL_CTRL
#define RT_CL_FETCH_ENABLE RT_MAP_CL_CTRL_FETCH_ENABLE
#define RT_CL_BOOT_ADDR(i) (RT_MAP_CL_CTRL_BOOT_ADDR0 + 4 * (i))
#define RT_CL_ICACHE_ENABLE RT_MAP_CL_ICACHE

/* Cluster timer (core clock). */
#define RT_CL_TIMER RT_MAP_CL_TIMER
#define RT_TIMER_CFG RT_MAP_CL_TIMER_CFG_OFF
#define RT_TIMER_CNT_LO RT_MAP_CL_TIMER_CNT_LO_OFF
#define RT_TIMER_ENABLE 0x1
#define RT_TIMER_RESET 0x2

/* Event unit: global view (any master, e.g. the FC) and the per-core demux view. */
#define RT_EU_GLOBAL RT_MAP_EU_GLOBAL
#define RT_EU_DEMUX RT_MAP_EU_DEMUX
#define RT_EU_MASK RT_MAP_EU_DEMUX_MASK_OFF
#define RT_EU_MASK_CLR RT_MAP_EU_DEMUX_MASK_CLR_OFF
#define RT_EU_MASK_SET RT_MAP_EU_DEMUX_MASK_SET_OFF
#define RT_EU_BUFFER RT_MAP_EU_DEMUX_BUFFER_OFF
#define RT_EU_BUFFER_CLR RT_MAP_EU_DEMUX_BUFFER_CLR_OFF
#define RT_EU_WAIT RT_MAP_EU_DEMUX_WAIT_OFF
#define RT_EU_WAIT_CLR RT_MAP_EU_DEMUX_WAIT_CLR_OFF
#define RT_EU_DISPATCH_FIFO RT_MAP_EU_DEMUX_DISPATCH_FIFO_OFF
#define RT_EU_DISPATCH_TEAM RT_MAP_EU_DEMUX_DISPATCH_TEAM_OFF
#define RT_EU_SW_EVENT(e) (RT_MAP_EU_DEMUX_SW_EVENT0_OFF + 4 * (e))
#define RT_EU_BARRIER(b) (RT_MAP_EU_DEMUX_BARRIER0_OFF + 0x20 * (b))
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
#define RT_DMA_DEMUX RT_MAP_DMA_DEMUX
#define RT_DMA_CMD RT_MAP_DMA_DEMUX_CMD_OFF
#define RT_DMA_STATUS RT_MAP_DMA_DEMUX_STATUS_OFF
#define RT_DMA_CMD_LEN_MAX 0xFFFFu
#define RT_DMA_CMD_TO_L1 (1u << 16)
#define RT_DMA_CMD_INC (1u << 17)
#define RT_DMA_CMD_2D (1u << 18)
#define RT_DMA_CMD_EVENT (1u << 19)

/* uDMA HyperBus (peripheral 3), RX channel = L3 -> L2. */
#define RT_UDMA_BASE RT_MAP_UDMA
#define RT_UDMA_CLOCK_GATING RT_MAP_UDMA_CLOCK_GATING
#define RT_UDMA_HYPER_ID 3
#define RT_UDMA_RX_ADDR RT_MAP_UDMA_HYPER_RX_ADDR
#define RT_UDMA_RX_SIZE RT_MAP_UDMA_HYPER_RX_SIZE
#define RT_UDMA_RX_CFG RT_MAP_UDMA_HYPER_RX_CFG
#define RT_UDMA_EXT_ADDR RT_MAP_UDMA_HYPER_EXT_ADDR
#define RT_UDMA_TX_ADDR RT_MAP_UDMA_HYPER_TX_ADDR
#define RT_UDMA_TX_SIZE RT_MAP_UDMA_HYPER_TX_SIZE
#define RT_UDMA_TX_CFG RT_MAP_UDMA_HYPER_TX_CFG
#define RT_UDMA_CFG_EN (1u << 4)
#define RT_UDMA_CFG_PENDING (1u << 5)

/* Console (one character per 32-bit write), exit register, debug device (region markers). */
#define RT_CONSOLE_GAP8 RT_MAP_CONSOLE_GAP8
#define RT_CONSOLE_PULP_OPEN RT_MAP_CONSOLE_PULP_OPEN
#define RT_CONSOLE_OFFSET(cluster, core) (((uint32_t)(cluster) << 7) + ((uint32_t)(core) << 3))
#define RT_EXIT_REG RT_MAP_SOC_CTRL_EXIT
#define RT_DEBUG_BASE RT_MAP_DEBUG
#define RT_DEBUG_REGION_BEGIN RT_MAP_DEBUG_REGION_BEGIN
#define RT_DEBUG_REGION_END RT_MAP_DEBUG_REGION_END
#define RT_DEBUG_REGION_NAME RT_MAP_DEBUG_REGION_NAME

static inline uint32_t rt_read_mhartid(void) {
  uint32_t h;
  __asm__ volatile("csrr %0, mhartid" : "=r"(h));
  return h;
}

#endif /* RT_GAP8_REGS_H */
