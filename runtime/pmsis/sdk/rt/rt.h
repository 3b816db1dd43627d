/*
 * The part of the project's runtime API (rt/rt.h) that the basic kernels use, on PMSIS: a
 * GAP SDK application builds the kernels against this header. Written into the output
 * folder of `autotiler generate --api pmsis` (the kernels' sources beside it).
 */
#ifndef RT_RT_H
#define RT_RT_H

#include "pmsis.h"

#define RT_MAX_CORES 8

/* Core index in the cluster and team size of the current fork. */
static inline int rt_core_id(void) {
  return pi_core_id();
}
static inline int rt_nb_cores(void) {
  return pi_cl_team_nb_cores();
}
static inline void rt_team_barrier(void) {
  pi_cl_team_barrier();
}

#endif /* RT_RT_H */
