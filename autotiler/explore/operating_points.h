// The GAP8 operating points swept by the report, and the choice of the one that minimises
// energy per frame under a frame-rate floor and a power budget.
#pragma once

#include <string>
#include <vector>

#include "explore/frame_model.h"

namespace at::explore {

struct VoltageLevel {
  double vdd;
  double f_min_mhz;
  double f_max_mhz;  // both FC and cluster
};
// 1.0 V up to ~175 MHz, 1.2 V up to 250 MHz (the frequencies the paper ran GAP8 at).
const std::vector<VoltageLevel>& voltage_levels();

// Every (VDD, FC, cluster) point of the grid, in a fixed order (VDD, FC, cluster).
std::vector<OperatingPoint> operating_grid(double step_mhz);

struct Constraints {
  double min_fps = 0;       // <= 0: none
  double max_power_mw = 0;  // <= 0: none (average power before the DC/DC)
};
bool satisfies(const FrameEval& f, const Constraints& c);

struct RelaxedPoint {
  double vdd = 0;
  bool feasible = false;
  OperatingPoint op;  // continuous frequencies
  double energy_mj = 0;
  int evaluations = 0;
};

struct Choice {
  bool feasible = false;
  std::vector<RelaxedPoint> relaxed;  // one per voltage level
  FrameEval chosen;                   // on the grid
  std::string how;                    // "nearest grid point of the relaxed optimum" or fallback
  FrameEval grid_best;                // exhaustive search of the grid, as a cross-check
  bool grid_feasible = false;
};

// Continuous relaxation with NLopt (COBYLA: energy per frame, constraints fps >= min and
// power <= max, frequencies within the voltage's range), then the grid points around the
// relaxed optimum (floor/ceil of each frequency) are evaluated and the feasible one with the
// lowest energy is chosen. If none of them is feasible the exhaustive grid optimum is used.
Choice choose_operating_point(const std::vector<LayerFigures>& layers, const PowerParams& p,
                              const Constraints& c, double step_mhz);

}  // namespace at::explore
