/*
 * The GAP SDK's camera API (bsp/camera.h), the subset the camera application uses: start
 * and stop the sensor, a crop window, captures into L2 that end with a task.
 */
#ifndef BSP_CAMERA_H
#define BSP_CAMERA_H

#include "pmsis.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  PI_CAMERA_CMD_ON = 0,
  PI_CAMERA_CMD_OFF = 1,
  PI_CAMERA_CMD_START = 2,
  PI_CAMERA_CMD_STOP = 3
} pi_camera_cmd_e;

struct pi_camera_conf {
  int unused;
};

int32_t pi_camera_open(struct pi_device* device);
void pi_camera_close(struct pi_device* device);
int32_t pi_camera_control(struct pi_device* device, pi_camera_cmd_e cmd, void* arg);
/* The window of each frame the CPI delivers (the frame slice), before START. */
int32_t pi_camera_set_crop(struct pi_device* device, uint8_t offset_x, uint8_t offset_y,
                           uint16_t width, uint16_t height);
/* Queues the capture of the next frame's window into buffer (bufferlen bytes). */
void pi_camera_capture_async(struct pi_device* device, void* buffer, uint32_t bufferlen,
                             pi_task_t* task);

#ifdef __cplusplus
}
#endif

#endif /* BSP_CAMERA_H */
