/*
 * The HyperFlash of the board (bsp/flash/hyperflash.h), as far as a read-only file system
 * on it needs. The emulator has no flash: here the flash's one file is the L3 image the
 * emulator (--l3) or the host program (RT_L3_IMAGE) is given, which also fills the HyperRAM
 * at start-up; docs/board.md.
 */
#ifndef BSP_FLASH_HYPERFLASH_H
#define BSP_FLASH_HYPERFLASH_H

#include "pmsis.h"

#ifdef __cplusplus
extern "C" {
#endif

struct pi_flash_conf {
  int unused;
};

struct pi_hyperflash_conf {
  struct pi_flash_conf flash;
  int hyper_itf;
  int hyper_cs;
};

void pi_hyperflash_conf_init(struct pi_hyperflash_conf* conf);
int pi_flash_open(struct pi_device* device);
void pi_flash_close(struct pi_device* device);

#ifdef __cplusplus
}
#endif

#endif /* BSP_FLASH_HYPERFLASH_H */
