// autotiler plan GRAPH: the L2 plan (buffers, stacks or offsets, per-step occupancy, weight
// streaming decisions), the L3 image, and with --svg the picture of the plan. The plan is
// the one `generate` would emit (the tiling decides the weight chunks), so the two agree.
#include <fstream>
#include <ostream>

#include "cli/args.h"
#include "cli/common.h"
#include "cli/memory_flags.h"
#include "cli/tiling_flags.h"
#include "flow/compile.h"
#include "memory/plan_svg.h"
#include "tiling/fuse8.h"

namespace at::cli {

void add_memory_flags(Args& a, MemoryFlags* f) {
  std::string names;
  for (const std::string& n : mem::planner_names()) names += (names.empty() ? "" : ", ") + n;
  a.option_choice("--planner", "NAME", "L2 planner (" + names + ")", mem::planner_names(),
                  &f->planner);
  a.option_int("--l2-capacity", "BYTES", "L2 bytes the plan may use (prefetch fills up to it)", 1,
               RT_L2_SIZE, &f->l2_capacity);
  a.flag("--reorder", "choose the execution order with the fewest bytes live at once", &f->reorder);
  a.flag("--inplace", "element-wise nodes write over an input that dies there", &f->inplace);
  a.flag("--prefetch", "fetch a layer's weights from L3 while the previous layer runs",
         &f->prefetch);
  a.option_int("--chunk-bytes", "BYTES", "stream weights larger than this in chunks", 1, RT_L2_SIZE,
               &f->chunk_bytes);
  a.flag("--stream",
         "--prefetch and weight chunks of at most --chunk-bytes (default " +
             std::to_string(kStreamChunkBytes) + ")",
         &f->stream);
}

void apply_memory_flags(const MemoryFlags& f, mem::PlanOptions* po) {
  po->planner = f.planner;
  if (f.l2_capacity > 0) po->l2_capacity = f.l2_capacity;
  po->reorder = f.reorder;
  po->inplace_eltwise = f.inplace;
  po->prefetch_weights = f.prefetch || f.stream;
  po->weight_chunk_bytes = f.chunk_bytes > 0 ? f.chunk_bytes : f.stream ? kStreamChunkBytes : 0;
}

CompileOptions compile_options(int64_t l1_budget, int64_t cores, const MemoryFlags& f,
                               const std::string& source_name) {
  CompileOptions opt;
  opt.tiling.l1_budget = l1_budget;
  opt.tiling.cores = int(cores);
  apply_memory_flags(f, &opt.memory);
  opt.source_name = source_name;
  return opt;
}

int cmd_plan(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("plan", "the L2 plan and the L3 image of a graph");
  std::string graph, mode, svg;
  bool json = false;
  MemoryFlags mf;
  int64_t budget = kDefaultL1Budget, cores = 8;
  a.positional("GRAPH", "graph file", &graph);
  a.option("--mode", "MODE", "override the arithmetic: per_input_channel or int32", &mode);
  add_l1_and_cores_flags(a, &budget, &cores);
  add_memory_flags(a, &mf);
  a.option("--svg", "FILE", "write the plan's picture (L2 occupancy per step) to FILE", &svg);
  a.flag("--json", "the plan as JSON", &json);
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  Graph g;
  if (int rc = load_graph(graph, mode, &g, err); rc >= 0) return rc;
  std::vector<int> origin;  // int8: epilogues fused (tiling/fuse8.h)
  g = fuse_int8_epilogues(g, &origin);
  const CompileOptions opt = compile_options(budget, cores, mf, source_name_for(graph));
  Compiled c;
  std::string e;
  if (!compile_graph(g, opt, &c, &e)) {
    err << e << "\n";
    return 1;
  }
  if (!svg.empty()) {
    std::ofstream f(svg, std::ios::binary | std::ios::trunc);
    f << mem::plan_svg(g, c.memory);
    if (!f) {
      err << "autotiler plan: error: cannot write " << svg << "\n";
      return 1;
    }
  }
  out << (json ? mem::describe_json(g, c.memory) : mem::describe(g, c.memory));
  return 0;
}

}  // namespace at::cli
