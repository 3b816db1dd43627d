/* uDMA HyperBus RX (L3 -> L2) and TX (L2 -> L3) from the FC, polling the channel config
 * register (bit 4 busy). The host test gives an L3 image whose byte i is (i * 13) & 0xff. */
#include "cl.h"
#include "tst.h"

#define UDMA_RX_SADDR 0x1A102180u
#define UDMA_RX_SIZE 0x1A102184u
#define UDMA_RX_CFG 0x1A102188u
#define UDMA_TX_SADDR 0x1A102190u
#define UDMA_TX_SIZE 0x1A102194u
#define UDMA_TX_CFG 0x1A102198u
#define UDMA_EXT 0x1A1021A0u

static uint8_t buf[4096] __attribute__((aligned(4)));
static uint8_t back[256] __attribute__((aligned(4)));
const char n_rx[] = "udma_rx_4k";

int main(void) {
  REG(0x1A102780) = 1u << 3; /* clock of peripheral 3 */
  REG(UDMA_EXT) = 100;
  REG(UDMA_RX_SADDR) = (uint32_t)(uintptr_t)buf;
  REG(UDMA_RX_SIZE) = sizeof buf;
  tst_region_begin(1, n_rx);
  REG(UDMA_RX_CFG) = 0x10;
  while (REG(UDMA_RX_CFG) & 0x10) {
  }
  tst_region_end(1);
  for (uint32_t i = 0; i < sizeof buf; i++) tst_check("rx", buf[i], ((100 + i) * 13) & 0xff);
  /* TX a block out, RX it back elsewhere */
  for (uint32_t i = 0; i < 256; i++) buf[i] = (uint8_t)(255 - i);
  REG(UDMA_EXT) = 5000000;
  REG(UDMA_TX_SADDR) = (uint32_t)(uintptr_t)buf;
  REG(UDMA_TX_SIZE) = 256;
  REG(UDMA_TX_CFG) = 0x10;
  while (REG(UDMA_TX_CFG) & 0x10) {
  }
  REG(UDMA_RX_SADDR) = (uint32_t)(uintptr_t)back;
  REG(UDMA_RX_SIZE) = 256;
  REG(UDMA_RX_CFG) = 0x10;
  while (REG(UDMA_RX_CFG) & 0x10) {
  }
  for (uint32_t i = 0; i < 256; i++) tst_check("tx.rx", back[i], 255 - i);
  return tst_done();
}
