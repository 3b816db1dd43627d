/*
 * The GAP SDK's file-system API (bsp/fs.h), read-only: the files `make flash` puts on the
 * HyperFlash (READFS_FILES in the application's Makefile), opened by name and read into
 * L2. Here the file system holds one file, of any name, whose bytes are the L3 image the
 * run is given (bsp/flash/hyperflash.h).
 */
#ifndef BSP_FS_H
#define BSP_FS_H

#include "pmsis.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { PI_FS_READ_ONLY = 0, PI_FS_HOST = 1 } pi_fs_type_e;

struct pi_fs_conf {
  pi_fs_type_e type;
  struct pi_device* flash;
};

typedef struct pi_fs_file_s {
  uint32_t size;   /* bytes in the file */
  uint32_t offset; /* the next read's */
} pi_fs_file_t;

void pi_fs_conf_init(struct pi_fs_conf* conf);
int32_t pi_fs_mount(struct pi_device* device);
void pi_fs_unmount(struct pi_device* device);
pi_fs_file_t* pi_fs_open(struct pi_device* device, const char* file, int flags);
void pi_fs_close(pi_fs_file_t* file);
/* Reads up to size bytes at the file's offset into L2; the bytes read, 0 at the end. */
int32_t pi_fs_read(pi_fs_file_t* file, void* buffer, uint32_t size);

#ifdef __cplusplus
}
#endif

#endif /* BSP_FS_H */
