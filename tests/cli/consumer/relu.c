/* A program of a project using the installed AutoTiler: a kernel of the installed basic
 * kernels run on the cluster of the installed host runtime; it prints the ReLU of a vector. */
#include "bk/bk.h"
#include "rt/rt.h"

static int16_t in[8] = {-3, -2, -1, 0, 1, 2, 3, 4};
static int16_t out[8];

static void on_cluster(void* arg) {
  rt_team_fork(8, bk_relu_q16, arg);
}

int main(void) {
  bk_eltwise_args_t a = {in, 0, out, 8, 0};
  int i;
  if (bk_relu_check(&a)) return 1;
  rt_cluster_call(on_cluster, &a);
  for (i = 0; i < 8; i++) rt_printf("%d%s", out[i], i == 7 ? "\n" : " ");
  return 0;
}
