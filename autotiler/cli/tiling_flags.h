// The tiling options shared by `autotiler tile` and `run` (one declaration, so the two
// commands take the same flags): --mode, --l1-budget, --cores, --measure. Defined in
// cmd_tile.cc.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>

#include "app/progress.h"
#include "cli/args.h"
#include "flow/measure.h"
#include "tiling/tiling.h"

namespace at::cli {

struct TilingFlags {
  std::string mode;  // empty: the graph's
  int64_t l1_budget = kDefaultL1Budget, cores = 8, measure = 0;
  bool progress = false, no_progress = false;  // of the --measure runs
};

void add_tiling_flags(Args& a, TilingFlags* f);
// --l1-budget and --cores alone (plan, generate), with the same ranges as add_tiling_flags.
void add_l1_and_cores_flags(Args& a, int64_t* l1_budget, int64_t* cores);
// The L1 budget and the cores.
TilingOptions tiling_options(const TilingFlags& f);
// With --measure K: the K best candidates of every node measured by m, the runs' progress
// on diag (app/progress.h); finish() the returned display after the tiling (nullptr without
// --measure).
std::shared_ptr<app::Progress> measure_with(const TilingFlags& f, EmuMeasurer* m, TilingOptions* o,
                                            std::ostream& diag);

}  // namespace at::cli
