/* State shared by the host backend's source files (not part of the API). */
#ifndef RT_HOST_INTERNAL_H
#define RT_HOST_INTERNAL_H

#include <stdint.h>

/* Calling thread's core: -1 on the FC (the main thread), 0..7 on the cluster threads. */
extern __thread int rt_host_core;
/* Team size of the fork the calling thread is in (1 outside a fork). */
extern __thread int rt_host_team;

/* Reports a runtime usage error (what the GAP8 would do wrong or fault on) and exits with
 * status 3. */
void rt_host_fatal(const char* fmt, ...) __attribute__((noreturn, format(printf, 1, 2)));

/* Flushes every core's pending console line (at exit). */
void rt_host_console_flush_all(void);

#endif /* RT_HOST_INTERNAL_H */
