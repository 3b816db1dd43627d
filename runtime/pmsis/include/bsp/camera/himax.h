/* The HiMax HM01B0 sensor of the AI-deck (bsp/camera/himax.h): its configuration. */
#ifndef BSP_CAMERA_HIMAX_H
#define BSP_CAMERA_HIMAX_H

#include "bsp/camera.h"

#ifdef __cplusplus
extern "C" {
#endif

struct pi_himax_conf {
  struct pi_camera_conf camera;
  int i2c_itf;
  int cpi_itf;
};

void pi_himax_conf_init(struct pi_himax_conf* conf);

#ifdef __cplusplus
}
#endif

#endif /* BSP_CAMERA_HIMAX_H */
