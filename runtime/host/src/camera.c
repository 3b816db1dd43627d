/*
 * The camera and the SPI link on the host: frames are the PGM files of the folder named by
 * RT_CAMERA_FRAMES, in the emulator's order (the number before ".pgm", then the name), one
 * per capture; what is sent on SPI is appended to the file named by RT_SPI_OUT. Transfers
 * complete at once, so waits return immediately.
 */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "rt/rt.h"

static char** frames;
static size_t nb_frames, next_frame;
static uint32_t win_x, win_y, win_w, win_h;
static int cam_open;
static FILE* spi_out;

static long frame_number(const char* name) {
  size_t end = strlen(name) - 4, b = end;
  while (b > 0 && isdigit((unsigned char)name[b - 1])) --b;
  return b == end ? -1 : strtol(name + b, NULL, 10);
}

static int frame_cmp(const void* pa, const void* pb) {
  const char* a = *(const char* const*)pa;
  const char* b = *(const char* const*)pb;
  long na = frame_number(a), nb = frame_number(b);
  if (na != nb) return na < nb ? -1 : 1;
  return strcmp(a, b);
}

void rt_camera_open(uint32_t x, uint32_t y, uint32_t w, uint32_t h) {
  const char* dir = getenv("RT_CAMERA_FRAMES");
  if (!dir || !*dir) rt_host_fatal("rt_camera_open: RT_CAMERA_FRAMES names no frames folder");
  if (w == 0 || h == 0 || x + w > RT_CAMERA_WIDTH || y + h > RT_CAMERA_HEIGHT)
    rt_host_fatal("rt_camera_open: window %ux%u at (%u, %u) outside the 324x244 frame", w, h, x, y);
  DIR* d = opendir(dir);
  if (!d) rt_host_fatal("RT_CAMERA_FRAMES: cannot open '%s'", dir);
  struct dirent* e;
  size_t cap = 0;
  while ((e = readdir(d)) != NULL) {
    size_t n = strlen(e->d_name);
    if (n <= 4 || strcmp(e->d_name + n - 4, ".pgm") != 0) continue;
    if (nb_frames == cap) {
      cap = cap ? 2 * cap : 64;
      frames = (char**)realloc(frames, cap * sizeof *frames);
      if (!frames) rt_host_fatal("rt_camera_open: out of memory");
    }
    frames[nb_frames] = (char*)malloc(n + 1);
    if (!frames[nb_frames]) rt_host_fatal("rt_camera_open: out of memory");
    memcpy(frames[nb_frames++], e->d_name, n + 1);
  }
  closedir(d);
  if (!nb_frames) rt_host_fatal("RT_CAMERA_FRAMES: no .pgm frames in '%s'", dir);
  qsort(frames, nb_frames, sizeof *frames, frame_cmp);
  win_x = x, win_y = y, win_w = w, win_h = h;
  cam_open = 1;
}

/* Reads one binary 8-bit PGM header field. */
static int pgm_field(FILE* f, unsigned* v) {
  int ch = fgetc(f);
  for (;;) {
    while (ch != EOF && isspace(ch)) ch = fgetc(f);
    if (ch != '#') break;
    while (ch != EOF && ch != '\n') ch = fgetc(f);
  }
  if (ch == EOF || !isdigit(ch)) return 0;
  *v = 0;
  while (ch != EOF && isdigit(ch) && *v < 100000)
    *v = *v * 10 + (unsigned)(ch - '0'), ch = fgetc(f);
  return isspace(ch) != 0;  // the one whitespace byte after the field
}

rt_camera_id_t rt_camera_capture_async(uint8_t* l2) {
  if (!cam_open) rt_host_fatal("rt_camera_capture_async: the camera is not open");
  if (next_frame >= nb_frames)
    rt_host_fatal("rt_camera_capture_async: no frame left (%zu in RT_CAMERA_FRAMES)", nb_frames);
  const char* dir = getenv("RT_CAMERA_FRAMES");
  const char* name = frames[next_frame];
  size_t len = strlen(dir) + strlen(name) + 2;
  char* path = (char*)malloc(len);
  if (!path) rt_host_fatal("rt_camera_capture_async: out of memory");
  snprintf(path, len, "%s/%s", dir, name);
  FILE* f = fopen(path, "rb");
  unsigned w = 0, h = 0, maxval = 0;
  if (!f || fgetc(f) != 'P' || fgetc(f) != '5' || !pgm_field(f, &w) || !pgm_field(f, &h) ||
      !pgm_field(f, &maxval) || w != RT_CAMERA_WIDTH || h != RT_CAMERA_HEIGHT || maxval < 1 ||
      maxval > 255)
    rt_host_fatal("camera: %s: not a 324x244 8-bit binary PGM", path);
  static uint8_t frame[RT_CAMERA_WIDTH * RT_CAMERA_HEIGHT];
  if (fread(frame, 1, sizeof frame, f) != sizeof frame)
    rt_host_fatal("camera: %s: short PGM raster", path);
  /* The checks of the emulator's camera and the AutoTiler's reader (host_io/pgm.h). */
  if (fgetc(f) != EOF) rt_host_fatal("camera: %s: bytes after the PGM raster", path);
  for (size_t i = 0; i < sizeof frame; i++)
    if (frame[i] > maxval)
      rt_host_fatal("camera: %s: PGM pixel %zu is %u, above maxval %u", path, i, frame[i], maxval);
  fclose(f);
  free(path);
  for (uint32_t y = 0; y < win_h; y++)
    memcpy(l2 + (size_t)y * win_w, frame + (size_t)(win_y + y) * RT_CAMERA_WIDTH + win_x, win_w);
  return (rt_camera_id_t)(next_frame++ & 0x7FFFFFFF);
}

void rt_camera_wait(rt_camera_id_t id) {
  (void)id;
}

void rt_camera_close(void) {
  cam_open = 0;
}

rt_spi_id_t rt_spi_send_async(const void* l2, uint32_t size) {
  if (!spi_out) {
    const char* p = getenv("RT_SPI_OUT");
    if (!p || !*p) return -1; /* nobody listens: the bytes go nowhere */
    spi_out = fopen(p, "wb");
    if (!spi_out) rt_host_fatal("RT_SPI_OUT: cannot write '%s'", p);
  }
  if (fwrite(l2, 1, size, spi_out) != size || fflush(spi_out) != 0)
    rt_host_fatal("RT_SPI_OUT: write failed");
  return 0;
}

void rt_spi_wait(rt_spi_id_t id) {
  (void)id;
}
