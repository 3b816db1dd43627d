/*
 * Console, exit, time and region markers on the host. Each core (and the FC) has its own
 * line buffer flushed to stdout at a newline, as the emulator prints its consoles. Regions
 * are recorded; with RT_HOST_REGIONS=1 in the environment a summary goes to stderr at exit.
 */
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "format.h"
#include "internal.h"
#include "rt/rt.h"
#include "rt/rt_host.h"

#define RT_LINE_MAX 256
#define RT_REGIONS_MAX 256

typedef struct {
  char buf[RT_LINE_MAX];
  int len;
} rt_line_t;

static rt_line_t lines[RT_MAX_CORES + 1]; /* [0] = FC, [1 + i] = cluster core i */
static pthread_mutex_t out_lock = PTHREAD_MUTEX_INITIALIZER;

static void flush_line(rt_line_t* l) {
  if (l->len == 0) return;
  pthread_mutex_lock(&out_lock);
  fwrite(l->buf, 1, (size_t)l->len, stdout);
  fflush(stdout);
  pthread_mutex_unlock(&out_lock);
  l->len = 0;
}

void rt_putc(char c) {
  rt_line_t* l = &lines[rt_host_core + 1];
  l->buf[l->len++] = c;
  if (c == '\n' || l->len == RT_LINE_MAX) flush_line(l);
}

void rt_host_console_flush_all(void) {
  for (int i = 0; i <= RT_MAX_CORES; i++) flush_line(&lines[i]);
}

/* ---- regions ---------------------------------------------------------------------------- */

typedef struct {
  int id;
  const char* name;
  uint32_t begins;
  uint64_t first_ns, last_ns;
  int open; /* cores inside */
} rt_region_t;

static rt_region_t regions[RT_REGIONS_MAX];
static int region_count;
static pthread_mutex_t region_lock = PTHREAD_MUTEX_INITIALIZER;

static uint64_t now_ns(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

static rt_region_t* region_find(int id, int create) {
  for (int i = 0; i < region_count; i++)
    if (regions[i].id == id) return &regions[i];
  if (!create) return NULL;
  if (region_count == RT_REGIONS_MAX)
    rt_host_fatal("rt_region_begin: more than %d regions", RT_REGIONS_MAX);
  rt_region_t* r = &regions[region_count++];
  memset(r, 0, sizeof *r);
  r->id = id;
  return r;
}

static void regions_report(void) {
  const char* e = getenv("RT_HOST_REGIONS");
  if (!e || strcmp(e, "1") != 0) return;
  for (int i = 0; i < region_count; i++) {
    const rt_region_t* r = &regions[i];
    fprintf(stderr, "region %d %s: %u times, %.3f ms wall (first begin to last end)\n", r->id,
            r->name ? r->name : "?", r->begins, (double)(r->last_ns - r->first_ns) / 1e6);
  }
}

void rt_region_begin(int id, const char* name) {
  uint64_t t = now_ns();
  pthread_mutex_lock(&region_lock);
  rt_region_t* r = region_find(id, 1);
  if (!r->name) r->name = name;
  if (r->begins == 0) r->first_ns = t;
  if (r->open++ == 0) r->begins++;
  pthread_mutex_unlock(&region_lock);
}

void rt_region_end(int id) {
  uint64_t t = now_ns();
  pthread_mutex_lock(&region_lock);
  rt_region_t* r = region_find(id, 0);
  if (!r || r->open == 0) {
    pthread_mutex_unlock(&region_lock);
    rt_host_fatal("rt_region_end: region %d was not begun", id);
  }
  r->open--;
  r->last_ns = t;
  pthread_mutex_unlock(&region_lock);
}

int rt_host_region_count(void) {
  return region_count;
}

int rt_host_region_info(int i, int* id, const char** name, uint32_t* begins) {
  if (i < 0 || i >= region_count) return 0;
  *id = regions[i].id;
  *name = regions[i].name;
  *begins = regions[i].begins;
  return 1;
}

/* ---- time, exit, errors ----------------------------------------------------------------- */

static uint64_t start_ns;
static pthread_once_t init_once = PTHREAD_ONCE_INIT;

static void at_exit(void) {
  rt_host_console_flush_all();
  regions_report();
}

static void init(void) {
  start_ns = now_ns();
  atexit(at_exit);
}

/* Runs before main so that the console is flushed even when main just returns. */
__attribute__((constructor)) static void rt_host_init(void) {
  pthread_once(&init_once, init);
}

uint32_t rt_cycles(void) {
  return (uint32_t)(now_ns() - start_ns);
}

void rt_exit(int status) {
  fflush(stdout);
  exit(status);
}

void rt_host_fatal(const char* fmt, ...) {
  rt_host_console_flush_all();
  fflush(stdout);
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "rt error: ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n");
  va_end(ap);
  fflush(stderr);
  _Exit(3);
}
