/* Smallest GAP8 program: prints from the FC and from cluster core 0, exits with 0. */
#include "rt/rt.h"

static void on_cluster(void* arg) {
  int* out = (int*)arg;
  *out = rt_core_id() + 100;
  rt_printf("hello from cluster core %d of %d\n", rt_core_id(), rt_nb_cores());
}

int main(void) {
  int v = 0;
  rt_printf("hello from the FC (core id %d, fc %d)\n", rt_core_id(), rt_is_fc());
  rt_cluster_call(on_cluster, &v);
  rt_printf("cluster returned %d\n", v);
  return v == 100 ? 0 : 1;
}
