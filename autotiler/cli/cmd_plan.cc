// autotiler plan GRAPH: the L2 plan (buffers, stacks, per-step occupancy) and the L3 image.
#include <ostream>

#include "cli/args.h"
#include "cli/common.h"
#include "flow/compile.h"

namespace at::cli {

int cmd_plan(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("plan", "the L2 plan (two stacks) and the L3 image of a graph");
  std::string graph, mode, planner = "two-stack";
  int64_t capacity = kDefaultL2Capacity;
  a.positional("GRAPH", "graph file", &graph);
  a.option("--mode", "MODE", "override the arithmetic: per_input_channel or int32", &mode);
  a.option("--planner", "NAME", "L2 planner (two-stack, one-stack, offset)", &planner);
  a.option_int("--l2-capacity", "BYTES", "L2 bytes the plan may use", 1, RT_L2_SIZE, &capacity);
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  Graph g;
  if (int rc = load_graph(graph, mode, &g, err); rc >= 0) return rc;
  mem::PlanOptions po;
  po.planner = planner;
  po.l2_capacity = capacity;
  mem::MemoryPlan mp;
  std::string e;
  if (!mem::plan_memory(g, po, &mp, &e)) {
    err << e << "\n";
    return 1;
  }
  out << mem::describe(g, mp);
  return 0;
}

}  // namespace at::cli
