// autotiler tile GRAPH [--candidates]: the tiling decision of every node kernel.
#include <ostream>

#include "cli/args.h"
#include "cli/common.h"
#include "cli/memory_flags.h"
#include "cli/tiling_flags.h"
#include "flow/measure.h"
#include "tiling/fuse8.h"
#include "tiling/tiling.h"

namespace at::cli {

void add_l1_and_cores_flags(Args& a, int64_t* l1_budget, int64_t* cores) {
  a.option_int("--l1-budget", "BYTES", "L1 bytes a node may use", 256, RT_L1_SIZE, l1_budget);
  a.option_int("--cores", "N", "cluster cores", 1, RT_MAX_CORES, cores);
}

void add_tiling_flags(Args& a, TilingFlags* f) {
  a.option("--mode", "MODE", "override the arithmetic: per_input_channel or int32", &f->mode);
  add_l1_and_cores_flags(a, &f->l1_budget, &f->cores);
  a.option_int("--measure", "K",
               "run the K best candidates of every node on gap8-emu, keep the fastest measured", 0,
               1000, &f->measure);
  a.flag("--progress", "with --measure: progress on stderr even when it is not a terminal",
         &f->progress);
  a.flag("--no-progress", "with --measure: no progress on stderr, not even on a terminal",
         &f->no_progress);
}

TilingOptions tiling_options(const TilingFlags& f) {
  TilingOptions o;
  o.l1_budget = f.l1_budget;
  o.cores = int(f.cores);
  return o;
}

std::shared_ptr<app::Progress> measure_with(const TilingFlags& f, EmuMeasurer* m, TilingOptions* o,
                                            std::ostream& diag) {
  if (f.measure <= 0) return nullptr;
  o->measure_k = int(f.measure);
  o->measurer = m;
  const bool tty = app::stderr_is_tty();
  auto bar = std::make_shared<app::Progress>(
      diag, tty, app::show_progress(tty, f.progress, f.no_progress), "measure", f.measure, "runs");
  m->on_run = [bar](int done) { bar->update(done); };
  return bar;
}

int cmd_tile(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("tile", "tiling decisions per node kernel (and every candidate)");
  std::string graph, weights, input;
  bool candidates = false;
  TilingFlags tf;
  a.positional("GRAPH", "graph file", &graph);
  a.flag("--candidates", "list every feasible candidate with its L1 bytes and predicted cycles",
         &candidates);
  add_tiling_flags(a, &tf);
  MemoryFlags mf;
  add_memory_flags(a, &mf);
  a.option("--weights", "DIR", "with --measure: folder of the weight files", &weights);
  a.option("--input", "FRAME", "with --measure: input frame (default synthetic)", &input);
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  // The memory options shape the plans the --measure runs build (the same as generate's).
  std::vector<Args::Applies> applies;
  for (const char* o : {"--weights", "--input", "--planner", "--l2-capacity", "--reorder",
                        "--inplace", "--prefetch", "--chunk-bytes", "--stream"})
    applies.push_back({o, tf.measure > 0, "with --measure"});
  for (const char* o : {"--progress", "--no-progress"})
    applies.push_back({o, tf.measure > 0, "with --measure"});
  if (int rc = a.check_applies(applies, err); rc >= 0) return rc;
  Graph g;
  if (int rc = load_graph(graph, tf.mode, &g, err); rc >= 0) return rc;
  std::vector<int> origin;  // int8: epilogues fused (tiling/fuse8.h)
  g = fuse_int8_epilogues(g, &origin);
  TilingOptions opt = tiling_options(tf);
  RunOptions ro;
  ro.compile.tiling = opt;
  apply_memory_flags(mf, &ro.compile.memory);
  ro.weights_dir = weights;
  ro.input_path = input;
  EmuMeasurer measurer(ro);
  const std::shared_ptr<app::Progress> bar = measure_with(tf, &measurer, &opt, err);
  TilingPlan p;
  std::string e;
  const bool ok = tile_graph(g, opt, &p, &e);
  if (bar) bar->finish();
  if (!ok) {
    err << e << "\n";
    return 1;
  }
  out << describe(g, p, candidates);
  return 0;
}

}  // namespace at::cli
