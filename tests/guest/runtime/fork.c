/*
 * Fork and barrier check, for the host backend and GAP8 alike: forks onto 1..8 cores; each
 * core records its id and the team size, then runs phases separated by barriers in which
 * it checks that every other core has reached the same phase.
 */
#include "rt/rt.h"

#define PHASES 5

typedef struct {
  volatile int32_t phase[RT_MAX_CORES];
  int32_t seen_id[RT_MAX_CORES];
  int32_t seen_n[RT_MAX_CORES];
  int32_t errors[RT_MAX_CORES];
  int32_t calls;
} fork_job_t;

static void body(void* arg) {
  fork_job_t* j = (fork_job_t*)arg;
  int core = rt_core_id(), n = rt_nb_cores();
  j->seen_id[core] = core;
  j->seen_n[core] = n;
  for (int p = 1; p <= PHASES; p++) {
    j->phase[core] = p;
    rt_team_barrier();
    for (int c = 0; c < n; c++)
      if (j->phase[c] != p) j->errors[core]++;
    rt_team_barrier();
  }
}

static void run(fork_job_t* j, int n) {
  for (int c = 0; c < RT_MAX_CORES; c++) {
    j->phase[c] = 0;
    j->seen_id[c] = -1;
    j->seen_n[c] = -1;
    j->errors[c] = 0;
  }
  rt_team_fork(n, body, j);
  j->calls = rt_nb_cores(); /* back to 1 after the fork */
}

static void cluster_main(void* arg) {
  fork_job_t* jobs = (fork_job_t*)arg;
  for (int n = 1; n <= RT_MAX_CORES; n++) run(&jobs[n - 1], n);
  /* Out-of-range team sizes are clamped. */
  run(&jobs[RT_MAX_CORES], 0);
  run(&jobs[RT_MAX_CORES + 1], 99);
}

int main(void) {
  static fork_job_t jobs[RT_MAX_CORES + 2];
  rt_cluster_call(cluster_main, jobs);
  int failures = 0;
  for (int n = 1; n <= RT_MAX_CORES + 2; n++) {
    fork_job_t* j = &jobs[n - 1];
    int expect = n <= RT_MAX_CORES ? n : n == RT_MAX_CORES + 1 ? 1 : RT_MAX_CORES;
    int ids_ok = 1, errors = 0;
    for (int c = 0; c < RT_MAX_CORES; c++) {
      int in_team = c < expect;
      if (in_team ? (j->seen_id[c] != c || j->seen_n[c] != expect) : j->seen_id[c] != -1)
        ids_ok = 0;
      errors += j->errors[c];
    }
    rt_printf("fork %d: team %d ids %s barrier errors %d\n",
              n <= RT_MAX_CORES       ? n
              : n == RT_MAX_CORES + 1 ? 0
                                      : 99,
              expect, ids_ok ? "ok" : "BAD", errors);
    if (!ids_ok || errors) failures++;
  }
  rt_printf("after fork nb_cores %d, on FC core %d nb %d\n", jobs[0].calls, rt_core_id(),
            rt_nb_cores());
  rt_printf("%s\n", failures ? "fork FAILED" : "fork ok");
  return failures ? 1 : 0;
}
