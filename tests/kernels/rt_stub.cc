// Test double of the cluster part of the runtime API, used only while no host runtime
// (rt_host) is built: a team is a set of threads, the barrier a pthread barrier.
#include <pthread.h>

#include <thread>
#include <vector>

#include "rt/rt.h"

namespace {
thread_local int tl_core = 0;
thread_local int tl_team = 1;
pthread_barrier_t* g_barrier = nullptr;
}  // namespace

extern "C" {
int rt_core_id(void) {
  return tl_core;
}
int rt_nb_cores(void) {
  return tl_team;
}
int rt_is_fc(void) {
  return 0;
}
void rt_cluster_call(rt_fn_t fn, void* arg) {
  fn(arg);
}
void rt_team_barrier(void) {
  if (tl_team > 1) pthread_barrier_wait(g_barrier);
}
void rt_team_fork(int n, rt_fn_t fn, void* arg) {
  pthread_barrier_t b;
  pthread_barrier_init(&b, nullptr, unsigned(n));
  g_barrier = &b;
  std::vector<std::thread> th;
  for (int i = 1; i < n; ++i)
    th.emplace_back([=] {
      tl_core = i;
      tl_team = n;
      fn(arg);
    });
  tl_core = 0;
  tl_team = n;
  fn(arg);
  for (auto& t : th) t.join();
  tl_team = 1;
  g_barrier = nullptr;
  pthread_barrier_destroy(&b);
}
}
