// `autotiler calibrate`: measures the cost model's constants on gap8-emu. Two fixed
// calibration graphs (one per arithmetic mode; every node-kernel kind, kernel sizes 1, 3, 5,
// strides 1 and 2, fused pooling, a one-channel input) run with several tilings per node
// (the K best candidates, under two L1 budgets), with the extra graphs and a seeded spread
// of single conv layers (spread_conv); every layer gives one sample, and a least-squares
// fit per coefficient row (tiling/cost_model.h) turns them into a CostTable.
// The emulator is deterministic, so the same tree gives the same table.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tiling/cost_model.h"

namespace at {

struct CalibrationOptions {
  int plans = 4;   // candidates per node and budget (runs = modes x budgets x plans)
  int rounds = 2;  // refinement rounds: the fitted model's own picks run and added
  int cores = 8;
  bool verbose = false;  // every run's cycles on stderr
  // After every emulator run: runs done so far and the runs of the whole calibration.
  std::function<void(int done, int total)> on_run;
  // Further graphs to sample (e.g. the network the table is for), each in both modes, with
  // the default L1 budget and `plans` candidates; their parameters from weights_dir.
  std::vector<std::string> graphs;
  std::string weights_dir, input_path;
  // Seeds of spread_conv layers to sample as well (each its own graph, default budget).
  std::vector<uint32_t> spread;
};

// One layer of the check run (plan 0, default budget) with the fitted table.
struct CalibrationCheck {
  std::string graph, layer, kind;
  double measured = 0, predicted = 0;  // cycles without L3
};

struct CalibrationResult {
  CostTable table;
  std::vector<CalibrationCheck> check;
  int runs = 0, samples = 0;
};

// The calibration graphs as YAML (synthetic parameters); mode is "per_input_channel" or
// "int32".
std::string calibration_graph(const std::string& mode);

// One conv layer of a seeded spread of shapes outside DroNet's, as a graph (synthetic
// parameters): kernel 1, 3 or 5, stride 1 or 2, 1 to 128 input and output channels (often
// not a multiple of 4), small and large maps, both modes, with or without a fused ReLU or
// 2x2/2 max pool, and the core count to tile it for. Calibration samples one range of seeds,
// the cost model's test another.
struct SpreadConv {
  std::string yaml;
  int cores = 8;
};
SpreadConv spread_conv(uint32_t seed);

bool calibrate(const CalibrationOptions& opt, CalibrationResult* out, std::string* err);

}  // namespace at
