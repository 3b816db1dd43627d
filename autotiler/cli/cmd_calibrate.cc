// autotiler calibrate [-o FILE]: measures the cost model's constants on gap8-emu and writes
// them as the checked-in table (default autotiler/tiling/cost_table.inc, run from the repo).
#include <fstream>
#include <memory>
#include <ostream>

#include "app/progress.h"
#include "cli/args.h"
#include "cli/common.h"
#include "flow/calibrate.h"
#include "flow/compile.h"
#include "flow/output_file.h"
#include "flow/toolchain.h"
#include "ref/input.h"
#include "ref/weights.h"

namespace at::cli {

int cmd_calibrate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("calibrate", "measure the cost model's constants on gap8-emu (writes cost_table.inc)");
  std::string file = "autotiler/tiling/cost_table.inc";
  int64_t plans = 4, rounds = 2, spread = 64;
  bool verbose = false;
  std::string graph, weights, input;
  a.option("-o", "FILE", "where to write the table (default autotiler/tiling/cost_table.inc)",
           &file);
  a.option_int("--plans", "K", "tilings per node and L1 budget", 1, 64, &plans);
  a.option_int("--rounds", "R", "refinement rounds: the fitted model's picks are run and added", 0,
               8, &rounds);
  a.option_int("--spread", "N",
               "also sample N conv layers of the seeded spread of shapes (seeds 1001..1000+N; "
               "the cost model's test takes seeds from 1)",
               0, 1000, &spread);
  bool progress = false, no_progress = false;
  a.flag("--verbose", "every run's cycles on stderr", &verbose);
  a.flag("--progress", "progress on stderr even when it is not a terminal", &progress);
  a.flag("--no-progress", "no progress on stderr, not even on a terminal", &no_progress);
  a.option("--graph", "FILE", "also sample this graph (both modes, default L1 budget)", &graph);
  a.option("--weights", "DIR", "with --graph: folder of its weight files", &weights);
  a.option("--input", "FRAME", "with --graph: input frame (default synthetic)", &input);
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  if (int rc = a.check_applies({{"--weights", !graph.empty(), "with --graph"},
                                {"--input", !graph.empty(), "with --graph"}},
                               err);
      rc >= 0)
    return rc;
  // Every input and the output are checked before the minutes of emulator runs.
  std::string why;
  OutputFile table_file;
  if (!table_file.open(file, &why)) {
    err << why << "\n";
    return 1;
  }
  if (!target_available(Target::kEmu, &why)) {
    err << "autotiler calibrate: error: " << why << "\n";
    return 1;
  }
  if (!graph.empty()) {
    Graph g;
    if (int rc = load_graph(graph, "", &g, err); rc >= 0) return rc;
    ref::WeightSet w;
    std::vector<int16_t> in;
    if (!ref::load_weights(g, weights, &w, &why) ||
        (!input.empty() && !ref::load_input(g, input, &in, &why))) {
      err << why;
      return 1;
    }
  }
  CalibrationOptions o;
  o.plans = int(plans);
  o.rounds = int(rounds);
  o.verbose = verbose;
  for (int64_t i = 1; i <= spread; ++i) o.spread.push_back(uint32_t(1000 + i));
  if (!graph.empty()) o.graphs.push_back(graph);
  o.weights_dir = weights;
  o.input_path = input;
  const bool tty = app::stderr_is_tty();
  std::unique_ptr<app::Progress> bar;
  o.on_run = [&](int done, int total) {
    if (!bar)
      bar = std::make_unique<app::Progress>(
          err, tty, app::show_progress(tty, progress, no_progress), "calibrate", total, "runs");
    bar->update(done);
  };
  CalibrationResult r;
  std::string e;
  const bool ok = calibrate(o, &r, &e);
  if (bar) bar->finish();
  if (!ok) {
    err << e << "\n";
    return 1;
  }
  r.table.source = "autotiler calibrate --plans " + std::to_string(plans) + " --rounds " +
                   std::to_string(rounds) + " --spread " + std::to_string(spread) +
                   (graph.empty() ? std::string() : " --graph " + source_name_for(graph)) +
                   " (gap8-emu, " + std::to_string(r.runs) + " runs, " + std::to_string(r.samples) +
                   " samples)";
  table_file.stream() << cost_table_source(r.table);
  if (!table_file.commit(&e)) {
    err << e << "\n";
    return 1;
  }
  out << "wrote " << file << " (" << r.runs << " runs, " << r.samples << " samples)\n";
  out << "check (the model's picks, default L1 budget): cycles without L3\n";
  char line[200];
  std::snprintf(line, sizeof line, "%-26s %-6s %-7s %10s %10s %7s\n", "graph", "layer", "kernel",
                "measured", "predicted", "error");
  out << line;
  for (const CalibrationCheck& c : r.check) {
    std::snprintf(line, sizeof line, "%-26s %-6s %-7s %10.0f %10.0f %+6.1f%%\n", c.graph.c_str(),
                  c.layer.c_str(), c.kind.c_str(), c.measured, c.predicted,
                  c.measured > 0 ? 100.0 * (c.predicted - c.measured) / c.measured : 0.0);
    out << line;
  }
  return 0;
}

}  // namespace at::cli
