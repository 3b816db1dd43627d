/*
 * The HiMax camera on the CPI uDMA channel (peripheral 9) and the SPI master 0 TX channel
 * (peripheral 1), on the FC, sleeping in wfi until the next transfer ends (each end is an
 * FC event; register layout: docs/app.md). A channel holds
 * one transfer running and one queued; transfers finish in order, so the number finished
 * is the number queued minus what the config register says is still there.
 */
#include "internal.h"
#include "rt/rt.h"

#define RT_UDMA_CAM RT_MAP_UDMA_CAM
#define RT_CAM_RX_ADDR (RT_UDMA_CAM + 0x00)
#define RT_CAM_RX_SIZE (RT_UDMA_CAM + 0x04)
#define RT_CAM_RX_CFG (RT_UDMA_CAM + 0x08)
#define RT_CAM_GLOB (RT_UDMA_CAM + 0x20)
#define RT_CAM_LL (RT_UDMA_CAM + 0x24)
#define RT_CAM_UR (RT_UDMA_CAM + 0x28)
#define RT_CAM_SIZE (RT_UDMA_CAM + 0x2C)
#define RT_CAM_GLOB_ENABLE (1u << 31)
#define RT_CAM_GLOB_SLICE (1u << 7)

#define RT_UDMA_SPIM0 RT_MAP_UDMA_SPIM0
#define RT_SPI_TX_ADDR (RT_UDMA_SPIM0 + 0x10)
#define RT_SPI_TX_SIZE (RT_UDMA_SPIM0 + 0x14)
#define RT_SPI_TX_CFG (RT_UDMA_SPIM0 + 0x18)

typedef struct {
  uint32_t cfg;    /* the channel's config register */
  uint32_t queued; /* transfers queued so far */
} rt_chan_t;

static rt_chan_t cam = {RT_CAM_RX_CFG, 0};
static rt_chan_t spi = {RT_SPI_TX_CFG, 0};
static uint32_t cam_bytes;

static uint32_t chan_left(const rt_chan_t* ch) {
  const uint32_t v = RT_REG32(ch->cfg);
  return ((v & RT_UDMA_CFG_EN) ? 1u : 0u) + ((v & RT_UDMA_CFG_PENDING) ? 1u : 0u);
}

/* Starts a transfer once the channel has room; returns its id. */
static int chan_start(rt_chan_t* ch, uint32_t addr_reg, uint32_t size_reg, uint32_t l2,
                      uint32_t size) {
  while (chan_left(ch) >= 2) rt_fc_wait_event();
  RT_REG32(addr_reg) = l2;
  RT_REG32(size_reg) = size;
  RT_REG32(ch->cfg) = RT_UDMA_CFG_EN;
  return (int)(ch->queued++ & 0x7FFFFFFFu);
}

static void chan_wait(const rt_chan_t* ch, int id) {
  if (id < 0) return;
  /* Done once more than id transfers have finished: queued - left > id. */
  while (((ch->queued - chan_left(ch) - (uint32_t)id - 1u) & 0x7FFFFFFFu) >= 0x40000000u)
    rt_fc_wait_event();
}

void rt_camera_open(uint32_t x, uint32_t y, uint32_t w, uint32_t h) {
  RT_REG32(RT_UDMA_CLOCK_GATING) |= 1u << 9;
  RT_REG32(RT_CAM_LL) = x | (y << 16);
  RT_REG32(RT_CAM_UR) = (x + w - 1) | ((y + h - 1) << 16);
  RT_REG32(RT_CAM_SIZE) = (uint32_t)(RT_CAMERA_WIDTH - 1) << 16;
  RT_REG32(RT_CAM_GLOB) = RT_CAM_GLOB_ENABLE | RT_CAM_GLOB_SLICE;
  cam_bytes = w * h;
}

rt_camera_id_t rt_camera_capture_async(uint8_t* l2) {
  return chan_start(&cam, RT_CAM_RX_ADDR, RT_CAM_RX_SIZE, (uint32_t)(uintptr_t)l2, cam_bytes);
}

void rt_camera_wait(rt_camera_id_t id) {
  chan_wait(&cam, id);
}

void rt_camera_close(void) {
  RT_REG32(RT_CAM_GLOB) = 0;
}

rt_spi_id_t rt_spi_send_async(const void* l2, uint32_t size) {
  if (size == 0) return -1;
  RT_REG32(RT_UDMA_CLOCK_GATING) |= 1u << 1;
  return chan_start(&spi, RT_SPI_TX_ADDR, RT_SPI_TX_SIZE, (uint32_t)(uintptr_t)l2, size);
}

void rt_spi_wait(rt_spi_id_t id) {
  chan_wait(&spi, id);
}
