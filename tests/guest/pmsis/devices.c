/*
 * tests/guest/app/devices.c written against PMSIS (runtime/pmsis): three frames captured
 * double-buffered through a 16x8 window at (10, 20) of the 324x244 frame, an FNV-1a hash of
 * each capture, and per frame a message of 4 + k bytes sent over SPI. Built for GAP8 (run on
 * gap8-emu --frames DIR --spi-out FILE) and natively (RT_CAMERA_FRAMES, RT_SPI_OUT); both
 * must print what the runtime-API program prints.
 */
#include <stdio.h>

#include "bsp/camera.h"
#include "bsp/camera/himax.h"
#include "pmsis.h"

#define W 16
#define H 8
#define FRAMES 3

static uint8_t buf[2][W * H];

static void app_main(void) {
  struct pi_device camera, spi;
  struct pi_himax_conf cam_conf;
  struct pi_spi_conf spi_conf;
  pi_task_t cap, sent;
  int k;
  pi_himax_conf_init(&cam_conf);
  pi_open_from_conf(&camera, &cam_conf);
  if (pi_camera_open(&camera)) pmsis_exit(1);
  pi_spi_conf_init(&spi_conf);
  pi_open_from_conf(&spi, &spi_conf);
  if (pi_spi_open(&spi)) pmsis_exit(1);
  pi_camera_set_crop(&camera, 10, 20, W, H);
  pi_camera_control(&camera, PI_CAMERA_CMD_START, 0);
  pi_camera_capture_async(&camera, buf[0], W * H, pi_task_block(&cap));
  for (k = 0; k < FRAMES; k++) {
    uint32_t i, hash = 2166136261u;
    pi_task_wait_on(&cap);
    if (k + 1 < FRAMES)
      pi_camera_capture_async(&camera, buf[(k + 1) & 1], W * H, pi_task_block(&cap));
    for (i = 0; i < W * H; i++) hash = (hash ^ buf[k & 1][i]) * 16777619u;
    printf("frame %d hash %08x\n", k, (unsigned)hash);
    pi_spi_send_async(&spi, buf[k & 1], 8 * (4 + (size_t)k), PI_SPI_CS_AUTO, pi_task_block(&sent));
    pi_task_wait_on(&sent);
  }
  pi_camera_control(&camera, PI_CAMERA_CMD_STOP, 0);
  pi_camera_close(&camera);
  pi_spi_close(&spi);
  printf("done\n");
  pmsis_exit(0);
}

int main(void) {
  return pmsis_kickoff((void*)app_main);
}
