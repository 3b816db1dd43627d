/*
 * The runtime API that generated code and basic kernels are written against.
 *
 * Two backends implement it with identical results: GAP8 (runtime/gap8/, bare metal on the
 * FC and the 8 cluster cores, run on gap8-emu) and the host (runtime/host/, threads for the
 * cluster cores, DMA as checked copies). C99, no dynamic allocation outside rt_*_alloc.
 *
 * Execution model, as on GAP8: main() runs on the fabric controller (FC). The FC moves data
 * L3 -> L2 with the uDMA and hands work to the cluster with rt_cluster_call(); the function
 * given there runs on cluster core 0 (the master), which forks basic kernels onto the team
 * with rt_team_fork(). Only cluster code may use the cluster DMA (rt_dma_*); only the FC
 * may use the uDMA (rt_l3_*).
 */
#ifndef RT_RT_H
#define RT_RT_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RT_MAX_CORES 8
#define RT_L1_SIZE (64 * 1024)
#define RT_L2_SIZE (512 * 1024)
/* Bytes rt_l1_alloc can hand out in all: L1 minus the cluster stacks (2 KB for core 0,
 * 1 KB for each other core) and 64 bytes of runtime variables. The L1 budget of a tiling.
 * runtime/gap8/gap8.ld reserves the same stacks and variables, so the two sizes agree. */
#define RT_L1_HEAP_SIZE (RT_L1_SIZE - 2048 - 7 * 1024 - 64)

/* ---- identity ------------------------------------------------------------------------ */

/* Core index inside the cluster (0..7); on the FC, -1. */
int rt_core_id(void);
/* Number of cores in the team of the current fork (1 outside a fork on the cluster). */
int rt_nb_cores(void);
int rt_is_fc(void);

/* ---- cluster ------------------------------------------------------------------------- */

typedef void (*rt_fn_t)(void* arg);

/* FC: runs fn(arg) on cluster core 0 and returns once it has finished. */
void rt_cluster_call(rt_fn_t fn, void* arg);
/* FC: starts fn(arg) on cluster core 0 and returns at once; rt_cluster_wait() joins it.
 * Lets the FC drive uDMA transfers while the cluster computes. */
void rt_cluster_call_async(rt_fn_t fn, void* arg);
void rt_cluster_wait(void);

/* Cluster core 0: runs fn(arg) on cores 0..nb_cores-1 (core 0 included) and returns after
 * all of them have returned (an implicit barrier). nb_cores in 1..RT_MAX_CORES. */
void rt_team_fork(int nb_cores, rt_fn_t fn, void* arg);
/* Inside a fork: waits until every core of the team has reached the barrier. */
void rt_team_barrier(void);

/* ---- cluster DMA, L2 <-> L1 ---------------------------------------------------------- */

/* A transfer in flight; wait for it exactly once. */
typedef int rt_dma_id_t;

/* 1D copy of size bytes. */
rt_dma_id_t rt_dma_l2_to_l1(void* l1, const void* l2, uint32_t size);
rt_dma_id_t rt_dma_l1_to_l2(void* l2, const void* l1, uint32_t size);
/* 2D on the L2 side, contiguous on the L1 side: size bytes in total, taken as lines of
 * line bytes whose starts are stride bytes apart in L2. */
rt_dma_id_t rt_dma_l2_to_l1_2d(void* l1, const void* l2, uint32_t size, uint32_t stride,
                               uint32_t line);
rt_dma_id_t rt_dma_l1_to_l2_2d(void* l2, const void* l1, uint32_t size, uint32_t stride,
                               uint32_t line);
void rt_dma_wait(rt_dma_id_t id);

/* ---- uDMA, L3 (HyperRAM) -> L2 ------------------------------------------------------- */

/* The HyperRAM holds the weights image given to the emulator (or to the host program) at
 * start-up; offsets are bytes from its start. */
typedef int rt_l3_id_t;
rt_l3_id_t rt_l3_read_async(void* l2, uint32_t l3_offset, uint32_t size);
void rt_l3_wait(rt_l3_id_t id);
void rt_l3_read(void* l2, uint32_t l3_offset, uint32_t size);
/* FC: L2 -> HyperRAM, returns once the bytes are there (after every queued read has ended).
 * For loading the L3 image at boot (a PMSIS program copies it from flash). */
void rt_l3_write(uint32_t l3_offset, const void* l2, uint32_t size);

/* ---- camera and SPI (the DroNet application, docs/app.md) ---------------------------- */

/* The HiMax sensor: 324x244, 8-bit grey. GAP8: the CPI interface through its uDMA channel
 * (gap8-emu --frames DIR); host: the PGM files of $RT_CAMERA_FRAMES in order. */
#define RT_CAMERA_WIDTH 324
#define RT_CAMERA_HEIGHT 244
/* FC: delivers the window at (x, y) of w x h pixels of each frame (the CPI frame slice) and
 * starts the sensor. */
void rt_camera_open(uint32_t x, uint32_t y, uint32_t w, uint32_t h);
/* FC: queues the capture of the next frame into l2 (w * h bytes, row after row); at most
 * two captures are queued. Wait for each exactly once, in any order. */
typedef int rt_camera_id_t;
rt_camera_id_t rt_camera_capture_async(uint8_t* l2);
void rt_camera_wait(rt_camera_id_t id);
void rt_camera_close(void);

/* FC: sends size bytes from l2 to the drone's MCU over SPI master 0 (GAP8: the uDMA TX
 * channel, recorded by gap8-emu --spi-out FILE; host: appended to $RT_SPI_OUT). The bytes
 * must stay unchanged until rt_spi_wait returns. */
typedef int rt_spi_id_t;
rt_spi_id_t rt_spi_send_async(const void* l2, uint32_t size);
void rt_spi_wait(rt_spi_id_t id);

/* ---- memory -------------------------------------------------------------------------- */

/* Linear allocators: generated code plans its own offsets and takes one block up front.
 * Return NULL when the request does not fit. */
void* rt_l1_alloc(uint32_t size);
void rt_l1_free_all(void);
void* rt_l2_alloc(uint32_t size);

/* ---- time and regions ---------------------------------------------------------------- */

/* Cycles of the calling core's clock domain since start-up (cluster timer on the cluster,
 * FC timer on the FC). */
uint32_t rt_cycles(void);
/* Marks a named region (e.g. one layer) so that the emulator reports its cycles, stalls and
 * instructions. Regions are identified by id; name must stay valid for the whole run. */
void rt_region_begin(int id, const char* name);
void rt_region_end(int id);

/* ---- console and exit ---------------------------------------------------------------- */

void rt_putc(char c);
void rt_puts(const char* s); /* writes s, no newline added */
/* printf subset: %d %i %u %x %s %c %%, with optional width and '0' flag, and 'l'. */
int rt_printf(const char* fmt, ...);
void rt_exit(int status);

#ifdef __cplusplus
}
#endif

#endif /* RT_RT_H */
