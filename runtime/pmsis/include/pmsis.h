/*
 * pmsis.h: the subset of PMSIS (GreenWaves's API for GAP8 programs) that autotiler's
 * generated code uses with --api pmsis, implemented on the project's runtime (rt/rt.h), so
 * that one program runs on gap8-emu (rt_gap8) and natively (rt_host). On a board the GAP SDK
 * provides pmsis.h and these files are not used.
 *
 * The declarations are the project's own (pmsis_rt/api.h, written from the API's
 * documentation) unless PMSIS_VENDOR_API is defined: then they come from the vendor's
 * headers (pmsis_api/include on the include path), so that compiling a program checks it,
 * and the bodies below, against the vendor's declarations. pmsis_rt/implem.h gives what the
 * API leaves to a chip's implementation: the structures behind its types and the bodies of
 * its inline functions. docs/board.md lists the subset and what each call does here.
 */
#ifndef PMSIS_H
#define PMSIS_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#ifdef PMSIS_VENDOR_API
/* In this order: each header needs the types of the ones before it. */
/* clang-format off */
#include "pmsis/pmsis_types.h"
#include "pmsis/device.h"
#include "pmsis/task.h"
#include "pmsis/cluster/cl_pmsis_types.h"
#include "pmsis/cluster/cluster_sync/fc_to_cl_delegate.h"
#include "pmsis/cluster/cluster_team/cl_team.h"
#include "pmsis/cluster/dma/cl_dma.h"
#include "pmsis/rtos/malloc/cl_l1_malloc.h"
#include "pmsis/rtos/malloc/l2_malloc.h"
#include "pmsis/drivers/perf.h"
#include "pmsis/chips/gap8/perf.h"
#include "pmsis/drivers/spi.h"
#include "pmsis/rtos/os_frontend_api/os.h"
/* clang-format on */
#else
#include "pmsis_rt/api.h"
#endif

#include "pmsis_rt/implem.h"

#endif /* PMSIS_H */
