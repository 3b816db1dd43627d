/*
 * The PMSIS subset (pmsis.h) and the board-support subset (bsp/) on the project's runtime:
 * one implementation over rt/rt.h, linked with rt_gap8 for gap8-emu and with rt_host for the
 * host. Written from the API's documentation; limits of this implementation are noted where
 * they are (one asynchronous cluster task at a time, linear allocators).
 */
/* The functions themselves: not the inline bodies of pmsis_rt/implem.h. */
#define PI_RT_NO_INLINE 1
#include "pmsis.h"

#include "bsp/camera.h"
#include "bsp/camera/himax.h"
#include "bsp/flash/hyperflash.h"
#include "bsp/fs.h"
#include "bsp/ram.h"
#include "bsp/ram/hyperram.h"

/* ---- performance counters (pmsis_rt/implem.h) --------------------------------------- */

#ifdef PI_RT_PERF_TIMER
#include "gap8_map.h"

/* The configuration word of the calling core's domain's timer: bit 0 enable, bit 1 reset. */
static volatile uint32_t* perf_timer_cfg(void) {
  return (volatile uint32_t*)(uintptr_t)(rt_is_fc() ? RT_MAP_FC_TIMER_CFG : RT_MAP_CL_TIMER_CFG);
}

void pi_rt_perf_reset(void) {
  volatile uint32_t* cfg = perf_timer_cfg();
  *cfg = (*cfg & 1u) | 2u;
}

void pi_rt_perf_enable(int on) {
  volatile uint32_t* cfg = perf_timer_cfg();
  *cfg = (*cfg & ~1u) | (on ? 1u : 0u);
}
#else
/* The count of a domain: rt_cycles() - base while running, frozen while stopped. */
static struct { uint32_t base, frozen, running; } perf_fc, perf_cl;

void pi_rt_perf_reset(void) {
  if (rt_is_fc()) {
    perf_fc.base = rt_cycles();
    perf_fc.frozen = 0;
  } else {
    perf_cl.base = rt_cycles();
    perf_cl.frozen = 0;
  }
}

void pi_rt_perf_enable(int on) {
  const uint32_t now = rt_cycles();
  if (rt_is_fc()) {
    if (on && !perf_fc.running) perf_fc.base = now - perf_fc.frozen;
    if (!on && perf_fc.running) perf_fc.frozen = now - perf_fc.base;
    perf_fc.running = on != 0;
  } else {
    if (on && !perf_cl.running) perf_cl.base = now - perf_cl.frozen;
    if (!on && perf_cl.running) perf_cl.frozen = now - perf_cl.base;
    perf_cl.running = on != 0;
  }
}

unsigned int pi_rt_perf_count(void) {
  if (rt_is_fc()) return perf_fc.running ? rt_cycles() - perf_fc.base : perf_fc.frozen;
  return perf_cl.running ? rt_cycles() - perf_cl.base : perf_cl.frozen;
}
#endif

void pi_rt_unsupported(const char* what) {
  rt_printf("pmsis error: %s is not implemented\n", what);
  rt_exit(3);
}

int pi_core_id(void) {
  return rt_is_fc() ? 0 : rt_core_id();
}

int pi_cluster_id(void) {
  return rt_is_fc() ? 32 : 0;
}

void pi_open_from_conf(struct pi_device* device, void* conf) {
  device->api = 0;
  device->config = conf;
  device->data = 0;
}

/* ---- cluster ------------------------------------------------------------------------ */

void pi_cluster_conf_init(struct pi_cluster_conf* conf) {
  conf->device_type = PI_DEVICE_CLUSTER_TYPE;
  conf->id = 0;
}

/* The runtime boots the cluster at its first call. */
int pi_cluster_open(struct pi_device* device) {
  (void)device;
  return 0;
}

int pi_cluster_close(struct pi_device* device) {
  (void)device;
  return 0;
}

int pi_cluster_send_task_to_cl(struct pi_device* device, struct pi_cluster_task* task) {
  (void)device;
  rt_cluster_call(task->entry, task->arg);
  return 0;
}

/* One task in flight at a time (the runtime's cluster call). */
int pi_cluster_send_task_to_cl_async(struct pi_device* device, struct pi_cluster_task* task,
                                     pi_task_t* end) {
  (void)device;
  rt_cluster_call_async(task->entry, task->arg);
  end->kind = PI_RT_TASK_CLUSTER;
  end->id = 0;
  return 0;
}

void pi_cl_team_fork(int nb_cores, void (*entry)(void*), void* arg) {
  rt_team_fork(nb_cores > 0 ? nb_cores : RT_MAX_CORES, entry, arg);
}

void pi_cl_team_barrier(void) {
  rt_team_barrier();
}

int pi_cl_team_nb_cores(void) {
  return rt_nb_cores();
}

/* ---- memory ------------------------------------------------------------------------- */

/* The runtime's L1 allocator is linear: blocks are given back together, when the last one
 * still held is freed (generated code holds one block per node function). The count is in
 * L1 on GAP8, next to the runtime's variables: cluster core 0 allocates. */
#ifdef __riscv
int pi_rt_l1_blocks __attribute__((section(".l1.bss")));
#else
int pi_rt_l1_blocks;
#endif

void* pi_cl_l1_malloc(struct pi_device* device, uint32_t size) {
  void* p = rt_l1_alloc(size);
  (void)device;
  pi_rt_l1_blocks += p != 0;
  return p;
}

void pi_cl_l1_free(struct pi_device* device, void* chunk, int size) {
  (void)device;
  (void)size;
  if (chunk && pi_rt_l1_blocks > 0 && --pi_rt_l1_blocks == 0) rt_l1_free_all();
}

/* L2 is handed out for good (the runtime's L2 heap). */
void* pi_l2_malloc(int size) {
  return size > 0 ? rt_l2_alloc((uint32_t)size) : 0;
}

void pi_l2_free(void* chunk, int size) {
  (void)chunk;
  (void)size;
}

/* ---- HyperRAM ----------------------------------------------------------------------- */

#define PI_RT_L3_SIZE (8u * 1024u * 1024u)

static uint32_t ram_next; /* bytes of the HyperRAM handed out */

void pi_hyperram_conf_init(struct pi_hyperram_conf* conf) {
  conf->hyper_itf = 0;
  conf->hyper_cs = 0;
  conf->ram_size = PI_RT_L3_SIZE;
}

int pi_ram_open(struct pi_device* device) {
  (void)device;
  ram_next = 0;
  return 0;
}

void pi_ram_close(struct pi_device* device) {
  (void)device;
}

int pi_ram_alloc(struct pi_device* device, uint32_t* addr, uint32_t size) {
  (void)device;
  if (size > PI_RT_L3_SIZE - ram_next) return -1;
  *addr = ram_next;
  ram_next += (size + 7u) & ~7u;
  return 0;
}

int pi_ram_free(struct pi_device* device, uint32_t addr, uint32_t size) {
  (void)device;
  if (addr + ((size + 7u) & ~7u) == ram_next) ram_next = addr;
  return 0;
}

void pi_ram_read(struct pi_device* device, uint32_t pi_ram_addr, void* addr, uint32_t size) {
  (void)device;
  rt_l3_read(addr, pi_ram_addr, size);
}

void pi_ram_read_async(struct pi_device* device, uint32_t pi_ram_addr, void* addr, uint32_t size,
                       pi_task_t* task) {
  (void)device;
  task->kind = PI_RT_TASK_L3;
  task->id = rt_l3_read_async(addr, pi_ram_addr, size);
}

void pi_ram_write(struct pi_device* device, uint32_t pi_ram_addr, void* addr, uint32_t size) {
  (void)device;
  rt_l3_write(pi_ram_addr, addr, size);
}

/* ---- flash and its read-only file system -------------------------------------------- */

/* The file's bytes are the image the HyperRAM starts with (bsp/fs.h), read from there. */
static pi_fs_file_t the_file;
static int fs_mounted;

void pi_hyperflash_conf_init(struct pi_hyperflash_conf* conf) {
  conf->hyper_itf = 0;
  conf->hyper_cs = 1;
}

int pi_flash_open(struct pi_device* device) {
  (void)device;
  return 0;
}

void pi_flash_close(struct pi_device* device) {
  (void)device;
}

void pi_fs_conf_init(struct pi_fs_conf* conf) {
  conf->type = PI_FS_READ_ONLY;
  conf->flash = 0;
}

int32_t pi_fs_mount(struct pi_device* device) {
  (void)device;
  fs_mounted = 1;
  return 0;
}

void pi_fs_unmount(struct pi_device* device) {
  (void)device;
  fs_mounted = 0;
}

pi_fs_file_t* pi_fs_open(struct pi_device* device, const char* file, int flags) {
  (void)device;
  (void)flags;
  if (!fs_mounted || !file) return 0;
  the_file.size = PI_RT_L3_SIZE;
  the_file.offset = 0;
  return &the_file;
}

void pi_fs_close(pi_fs_file_t* file) {
  (void)file;
}

int32_t pi_fs_read(pi_fs_file_t* file, void* buffer, uint32_t size) {
  uint32_t n = file->size - file->offset;
  if (n > size) n = size;
  if (n) rt_l3_read(buffer, file->offset, n);
  file->offset += n;
  return (int32_t)n;
}

/* ---- camera and SPI ----------------------------------------------------------------- */

static struct { uint32_t x, y, w, h; } crop = {0, 0, RT_CAMERA_WIDTH, RT_CAMERA_HEIGHT};

void pi_himax_conf_init(struct pi_himax_conf* conf) {
  conf->i2c_itf = 1;
  conf->cpi_itf = 0;
}

int32_t pi_camera_open(struct pi_device* device) {
  (void)device;
  return 0;
}

void pi_camera_close(struct pi_device* device) {
  (void)device;
}

int32_t pi_camera_set_crop(struct pi_device* device, uint8_t offset_x, uint8_t offset_y,
                           uint16_t width, uint16_t height) {
  (void)device;
  crop.x = offset_x;
  crop.y = offset_y;
  crop.w = width;
  crop.h = height;
  return 0;
}

int32_t pi_camera_control(struct pi_device* device, pi_camera_cmd_e cmd, void* arg) {
  (void)device;
  (void)arg;
  if (cmd == PI_CAMERA_CMD_START) rt_camera_open(crop.x, crop.y, crop.w, crop.h);
  if (cmd == PI_CAMERA_CMD_STOP) rt_camera_close();
  return 0;
}

/* bufferlen is the window's size: the runtime's capture writes exactly that. */
void pi_camera_capture_async(struct pi_device* device, void* buffer, uint32_t bufferlen,
                             pi_task_t* task) {
  (void)device;
  (void)bufferlen;
  task->kind = PI_RT_TASK_CAMERA;
  task->id = rt_camera_capture_async((uint8_t*)buffer);
}

void pi_spi_conf_init(struct pi_spi_conf* conf) {
  conf->max_baudrate = 10000000;
  conf->wordsize = PI_SPI_WORDSIZE_8;
  conf->big_endian = 0;
  conf->polarity = PI_SPI_POLARITY_0;
  conf->phase = PI_SPI_PHASE_0;
  conf->cs = 0;
  conf->itf = 0;
  conf->max_rcv_chunk_size = 0;
  conf->max_snd_chunk_size = 0;
}

int pi_spi_open(struct pi_device* device) {
  (void)device;
  return 0;
}

void pi_spi_close(struct pi_device* device) {
  (void)device;
}

/* len is in bits, as in PMSIS; the runtime sends whole bytes. */
void pi_spi_send_async(struct pi_device* device, void* data, size_t len, pi_spi_flags_e flag,
                       pi_task_t* task) {
  (void)device;
  (void)flag;
  task->kind = PI_RT_TASK_SPI;
  task->id = rt_spi_send_async(data, (uint32_t)((len + 7) / 8));
}
