/* Stack guard check: cluster core 1 recurses until it leaves its 1 KB stack; gap8-emu must stop
 * the run with a stack overflow (exit code 103) instead of letting it corrupt core 0's stack. */
#include "rt/rt.h"

static int deep(volatile int* p, int n) {
  volatile int pad[16];
  pad[0] = n;
  if (n == 0) return *p;
  return deep(pad, n - 1) + pad[0];
}

static void body(void* arg) {
  int* out = (int*)arg;
  if (rt_core_id() == 1) out[1] = deep(out, 100); /* ~100 x 80 B, well past 1 KB */
}

static void cluster_main(void* arg) {
  rt_team_fork(2, body, arg);
}

int main(void) {
  static int out[2];
  rt_cluster_call(cluster_main, out);
  rt_printf("no overflow detected (%d)\n", out[1]);
  return 0;
}
