/*
 * The cluster on the host: 8 persistent threads, one per core. Thread 0 serves cluster
 * calls from the FC (the main thread) and forks onto threads 0..n-1; a fork ends with a
 * barrier of the team, as on GAP8.
 */
#include <pthread.h>
#include <stdint.h>

#include "internal.h"
#include "rt/rt.h"

__thread int rt_host_core = -1;
__thread int rt_host_team = 1;

typedef struct {
  pthread_mutex_t lock;
  pthread_cond_t cond;
  int count;      /* participants */
  int waiting;    /* arrived in this phase */
  unsigned phase; /* bumps when a phase completes */
} rt_host_barrier_t;

static pthread_once_t start_once = PTHREAD_ONCE_INIT;
static pthread_t threads[RT_MAX_CORES];

/* FC -> core 0 mailbox. */
static pthread_mutex_t call_lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t call_cond = PTHREAD_COND_INITIALIZER;
static rt_fn_t call_fn;
static void* call_arg;
static int call_pending;
static int call_busy; /* a call was posted and has not finished */

/* Core 0 -> workers: one fork at a time, numbered by generation. */
static pthread_mutex_t fork_lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t fork_cond = PTHREAD_COND_INITIALIZER;
static uint64_t fork_gen;
static rt_fn_t fork_fn;
static void* fork_arg;
static int fork_n;

static rt_host_barrier_t team_bar = {PTHREAD_MUTEX_INITIALIZER, PTHREAD_COND_INITIALIZER, 1, 0, 0};

static void barrier_wait(rt_host_barrier_t* b) {
  pthread_mutex_lock(&b->lock);
  unsigned phase = b->phase;
  if (++b->waiting == b->count) {
    b->waiting = 0;
    b->phase++;
    pthread_cond_broadcast(&b->cond);
  } else {
    while (phase == b->phase) pthread_cond_wait(&b->cond, &b->lock);
  }
  pthread_mutex_unlock(&b->lock);
}

static void* worker_main(void* p) {
  int core = (int)(intptr_t)p;
  rt_host_core = core;
  uint64_t seen = 0;
  for (;;) {
    pthread_mutex_lock(&fork_lock);
    while (fork_gen == seen) pthread_cond_wait(&fork_cond, &fork_lock);
    seen = fork_gen;
    rt_fn_t fn = fork_fn;
    void* arg = fork_arg;
    int n = fork_n;
    pthread_mutex_unlock(&fork_lock);
    if (core < n) {
      rt_host_team = n;
      fn(arg);
      barrier_wait(&team_bar);
      rt_host_team = 1;
    }
  }
  return 0;
}

static void* master_main(void* p) {
  (void)p;
  rt_host_core = 0;
  for (;;) {
    pthread_mutex_lock(&call_lock);
    while (!call_pending) pthread_cond_wait(&call_cond, &call_lock);
    call_pending = 0;
    rt_fn_t fn = call_fn;
    void* arg = call_arg;
    pthread_mutex_unlock(&call_lock);
    fn(arg);
    pthread_mutex_lock(&call_lock);
    call_busy = 0;
    pthread_cond_broadcast(&call_cond);
    pthread_mutex_unlock(&call_lock);
  }
  return 0;
}

static void start_cluster(void) {
  for (int i = 0; i < RT_MAX_CORES; i++) {
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setdetachstate(&attr, PTHREAD_CREATE_DETACHED);
    if (pthread_create(&threads[i], &attr, i == 0 ? master_main : worker_main,
                       (void*)(intptr_t)i) != 0)
      rt_host_fatal("rt_cluster_call: cannot start the cluster threads");
    pthread_attr_destroy(&attr);
  }
}

void rt_cluster_call_async(rt_fn_t fn, void* arg) {
  if (rt_host_core >= 0) {
    fn(arg); /* already on the cluster: a plain call, as on GAP8 */
    return;
  }
  pthread_once(&start_once, start_cluster);
  pthread_mutex_lock(&call_lock);
  if (call_busy) {
    pthread_mutex_unlock(&call_lock);
    rt_host_fatal("rt_cluster_call_async: the previous cluster call has not been waited for");
  }
  call_fn = fn;
  call_arg = arg;
  call_pending = 1;
  call_busy = 1;
  pthread_cond_broadcast(&call_cond);
  pthread_mutex_unlock(&call_lock);
}

void rt_cluster_wait(void) {
  if (rt_host_core >= 0) return;
  pthread_mutex_lock(&call_lock);
  while (call_busy) pthread_cond_wait(&call_cond, &call_lock);
  pthread_mutex_unlock(&call_lock);
}

void rt_cluster_call(rt_fn_t fn, void* arg) {
  rt_cluster_call_async(fn, arg);
  rt_cluster_wait();
}

void rt_team_fork(int nb_cores, rt_fn_t fn, void* arg) {
  if (rt_host_core != 0)
    rt_host_fatal("rt_team_fork: called on core %d, not on cluster core 0", rt_host_core);
  if (rt_host_team != 1) rt_host_fatal("rt_team_fork: nested fork");
  if (nb_cores < 1) nb_cores = 1;
  if (nb_cores > RT_MAX_CORES) nb_cores = RT_MAX_CORES;
  if (nb_cores == 1) {
    fn(arg);
    return;
  }
  pthread_mutex_lock(&team_bar.lock);
  team_bar.count = nb_cores;
  pthread_mutex_unlock(&team_bar.lock);
  pthread_mutex_lock(&fork_lock);
  fork_fn = fn;
  fork_arg = arg;
  fork_n = nb_cores;
  fork_gen++;
  pthread_cond_broadcast(&fork_cond);
  pthread_mutex_unlock(&fork_lock);
  rt_host_team = nb_cores;
  fn(arg);
  barrier_wait(&team_bar);
  rt_host_team = 1;
}

void rt_team_barrier(void) {
  if (rt_host_core < 0) rt_host_fatal("rt_team_barrier: called on the FC");
  if (rt_host_team <= 1) return;
  barrier_wait(&team_bar);
}

int rt_core_id(void) {
  return rt_host_core;
}

int rt_nb_cores(void) {
  return rt_host_team;
}

int rt_is_fc(void) {
  return rt_host_core < 0;
}
