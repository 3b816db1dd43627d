/* The HyperRAM of the board (bsp/ram/hyperram.h): its configuration. */
#ifndef BSP_RAM_HYPERRAM_H
#define BSP_RAM_HYPERRAM_H

#include "bsp/ram.h"

#ifdef __cplusplus
extern "C" {
#endif

struct pi_hyperram_conf {
  struct pi_ram_conf ram;
  int hyper_itf;
  int hyper_cs;
  uint32_t ram_size; /* bytes the allocator hands out: 8 MB */
};

void pi_hyperram_conf_init(struct pi_hyperram_conf* conf);

#ifdef __cplusplus
}
#endif

#endif /* BSP_RAM_HYPERRAM_H */
