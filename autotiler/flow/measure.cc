#include "flow/measure.h"

namespace at {

EmuMeasurer::EmuMeasurer(const RunOptions& base) : base_(base) {
  base_.target = Target::kEmu;
  base_.check_reference = false;  // timing only; the chosen tiling is checked by its own run
  base_.compile.tiling.measure_k = 0;
  base_.compile.tiling.measurer = nullptr;
  base_.work_dir.clear();
  base_.keep_work_dir = false;
}

bool EmuMeasurer::measure(const Graph& g, const TilingPlan& p, std::vector<double>* node_cycles,
                          std::string* err) {
  RunOptions o = base_;
  o.tiling = &p;
  node_cycles->clear();
  Compiled c;
  if (!compile_tiled(g, p, o.compile, &c, err)) {
    if (on_run) on_run(++tried_);
    return true;  // skipped: *err says why
  }
  RunResult r;
  if (!run_graph(g, o, &r, err)) {
    *err = "--measure run " + std::to_string(tried_ + 1) + ": " + *err;
    return false;
  }
  ++runs_;
  if (on_run) on_run(++tried_);
  node_cycles->clear();
  for (const LayerResult& l : r.layers)
    node_cycles->push_back(double(l.cycles >= l.l3_cycles ? l.cycles - l.l3_cycles : 0));
  return true;
}

}  // namespace at
