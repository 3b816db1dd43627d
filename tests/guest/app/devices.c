/*
 * The camera and SPI devices through the runtime: three frames captured double-buffered
 * through a 16x8 window at (10, 20) of the 324x244 frame, an FNV-1a hash of each capture,
 * and per frame a message of 4 + k bytes (the first bytes of the capture) sent over SPI.
 * Built for GAP8 (run on gap8-emu --frames DIR --spi-out FILE) and natively (against
 * rt_host with RT_CAMERA_FRAMES and RT_SPI_OUT); both must print the same lines.
 */
#include "rt/rt.h"

#define W 16
#define H 8
#define FRAMES 3

static uint8_t buf[2][W * H];

int main(void) {
  rt_camera_id_t cap;
  rt_spi_id_t spi;
  int k;
  rt_camera_open(10, 20, W, H);
  cap = rt_camera_capture_async(buf[0]);
  for (k = 0; k < FRAMES; k++) {
    uint32_t i, hash = 2166136261u;
    rt_camera_wait(cap);
    if (k + 1 < FRAMES) cap = rt_camera_capture_async(buf[(k + 1) & 1]);
    for (i = 0; i < W * H; i++) hash = (hash ^ buf[k & 1][i]) * 16777619u;
    rt_printf("frame %d hash %08x\n", k, hash);
    spi = rt_spi_send_async(buf[k & 1], 4 + (uint32_t)k);
    rt_spi_wait(spi);
  }
  rt_camera_close();
  rt_printf("done\n");
  rt_exit(0);
  return 0;
}
