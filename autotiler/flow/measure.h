// --measure K: the tiling search's Measurer on gap8-emu. Each measurement builds and runs the
// whole graph with one candidate per node (see Measurer in tiling/tiling.h) and reads every
// layer's cycles without its L3 transfer.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "flow/run.h"
#include "tiling/tiling.h"

namespace at {

class EmuMeasurer : public Measurer {
 public:
  // base: weights, input and emulator settings of the runs (target, reference check and
  // tiling are set by the measurer).
  explicit EmuMeasurer(const RunOptions& base);
  bool measure(const Graph& g, const TilingPlan& p, std::vector<double>* node_cycles,
               std::string* err) override;
  int runs() const { return runs_; }
  // Called after every run (measured or skipped) with the runs so far.
  std::function<void(int)> on_run;

 private:
  RunOptions base_;
  int runs_ = 0;   // measured
  int tried_ = 0;  // measured or skipped
};

}  // namespace at
