#include "harness.h"

namespace bktest {
namespace {
struct Call {
  int n;
  rt_fn_t fn;
  void* arg;
};
void on_cluster(void* p) {
  Call* c = static_cast<Call*>(p);
  rt_team_fork(c->n, c->fn, c->arg);
}
}  // namespace

void run_team(int n, rt_fn_t fn, void* arg) {
  Call c{n, fn, arg};
  rt_cluster_call(on_cluster, &c);
}

}  // namespace bktest
