/*
 * The project's declarations of the PMSIS subset (pmsis.h), with the names, types and
 * signatures of the vendor's API. Only what generated code and the application use.
 */
#ifndef PMSIS_RT_API_H
#define PMSIS_RT_API_H

#include <stddef.h>
#include <stdint.h>
#include <sys/types.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- devices and tasks -------------------------------------------------------------- */

typedef enum {
  PI_DEVICE_UNKWN_TYPE,
  PI_DEVICE_CLUSTER_TYPE,
  PI_DEVICE_HYPERBUS_TYPE,
  PI_DEVICE_SPI_TYPE,
  PI_DEVICE_CPI_TYPE,
  PI_DEVICE_I2C_TYPE,
  PI_DEVICE_GPIO_TYPE,
  PI_DEVICE_PWM_TYPE
} pi_device_e;

typedef struct pi_device {
  struct pi_device_api* api;
  void* config; /* the configuration given to pi_open_from_conf */
  void* data;
} pi_device_t;

/* Binds a device to its configuration; the driver's open function does the rest. */
void pi_open_from_conf(struct pi_device* device, void* conf);

/* An event to wait for: pi_task_block prepares it, an asynchronous call takes it and
 * pi_task_wait_on returns once that call has finished. */
typedef struct pi_task pi_task_t;
static inline pi_task_t* pi_task_block(pi_task_t* task);
static inline void pi_task_wait_on(pi_task_t* task);

/* main() hands the application's entry to the OS (pmsis_kickoff) and the entry ends the
 * program with pmsis_exit. */
static inline int pmsis_kickoff(void* arg);
static inline void pmsis_exit(int err);

/* ---- cluster ------------------------------------------------------------------------ */

struct pi_cluster_conf {
  pi_device_e device_type;
  int id; /* cluster 0 */
};

struct pi_cluster_task {
  void (*entry)(void*);
  void* arg;
  void* stacks;              /* NULL: the runtime's */
  uint32_t stack_size;       /* cluster controller (core 0) */
  uint32_t slave_stack_size; /* every other core */
  int nb_cores;              /* 0: all */
};

void pi_cluster_conf_init(struct pi_cluster_conf* conf);
int pi_cluster_open(struct pi_device* device);
int pi_cluster_close(struct pi_device* device);
static inline struct pi_cluster_task* pi_cluster_task(struct pi_cluster_task* task,
                                                      void (*entry)(void*), void* arg);
/* Runs task->entry(task->arg) on cluster core 0; returns when it has finished. */
int pi_cluster_send_task_to_cl(struct pi_device* device, struct pi_cluster_task* task);
/* Starts it and returns at once; pi_task_wait_on(end) waits for its end. */
int pi_cluster_send_task_to_cl_async(struct pi_device* device, struct pi_cluster_task* task,
                                     pi_task_t* end);

/* Cluster core 0: entry(arg) on cores 0..nb_cores-1, returns after all have returned. */
void pi_cl_team_fork(int nb_cores, void (*entry)(void*), void* arg);
void pi_cl_team_barrier(void);
int pi_cl_team_nb_cores(void);

/* ---- cluster DMA -------------------------------------------------------------------- */

typedef enum { PI_CL_DMA_DIR_LOC2EXT = 0, PI_CL_DMA_DIR_EXT2LOC = 1 } pi_cl_dma_dir_e;

/* One transfer: alive until pi_cl_dma_cmd_wait has returned for it. */
typedef struct pi_cl_dma_cmd_s pi_cl_dma_cmd_t;
/* ext: L2 address, loc: L1 address. 2D: size bytes in lines of length bytes whose starts
 * are stride bytes apart on the ext side, contiguous on the loc side. */
static inline void pi_cl_dma_cmd(uint32_t ext, uint32_t loc, uint32_t size, pi_cl_dma_dir_e dir,
                                 pi_cl_dma_cmd_t* cmd);
static inline void pi_cl_dma_cmd_2d(uint32_t ext, uint32_t loc, uint32_t size, uint32_t stride,
                                    uint32_t length, pi_cl_dma_dir_e dir, pi_cl_dma_cmd_t* cmd);
static inline void pi_cl_dma_cmd_wait(pi_cl_dma_cmd_t* cmd);

/* ---- memory ------------------------------------------------------------------------- */

void* pi_cl_l1_malloc(struct pi_device* device, uint32_t size);
void pi_cl_l1_free(struct pi_device* device, void* chunk, int size);
void* pi_l2_malloc(int size);
void pi_l2_free(void* chunk, int size);

/* ---- performance counters ----------------------------------------------------------- */

typedef enum {
  PI_PERF_CYCLES = 16, /* the timer shared by the calling core's domain */
  PI_PERF_ACTIVE_CYCLES = 0,
  PI_PERF_INSTR = 1
} pi_perf_event_e;

static inline void pi_perf_conf(unsigned events);
static inline void pi_perf_reset(void);
static inline void pi_perf_start(void);
static inline void pi_perf_stop(void);
static inline unsigned int pi_perf_read(int id);

/* ---- SPI master --------------------------------------------------------------------- */

typedef enum {
  PI_SPI_WORDSIZE_8 = 0,
  PI_SPI_WORDSIZE_16 = 1,
  PI_SPI_WORDSIZE_32 = 2
} pi_spi_wordsize_e;
typedef enum { PI_SPI_POLARITY_0 = 0, PI_SPI_POLARITY_1 = 1 } pi_spi_polarity_e;
typedef enum { PI_SPI_PHASE_0 = 0, PI_SPI_PHASE_1 = 1 } pi_spi_phase_e;

struct pi_spi_conf {
  int max_baudrate;
  char wordsize;
  char big_endian;
  pi_spi_polarity_e polarity;
  pi_spi_phase_e phase;
  signed char cs;
  signed char itf;
  int max_rcv_chunk_size;
  int max_snd_chunk_size;
};

typedef enum {
  PI_SPI_CS_AUTO = 0 << 0,
  PI_SPI_CS_KEEP = 1 << 0,
  PI_SPI_CS_NONE = 2 << 0,
  PI_SPI_LINES_SINGLE = 0 << 2
} pi_spi_flags_e;

void pi_spi_conf_init(struct pi_spi_conf* conf);
int pi_spi_open(struct pi_device* device);
void pi_spi_close(struct pi_device* device);
/* Sends len bits (the vendor's unit) from data; the bytes stay unchanged until task ends. */
void pi_spi_send_async(struct pi_device* device, void* data, size_t len, pi_spi_flags_e flag,
                       pi_task_t* task);

#ifdef __cplusplus
}
#endif

#endif /* PMSIS_RT_API_H */
