// Least-squares fit of the power model (power_model.h) to the paper's measurements: the 18
// per-layer powers at 1.0 V / FC 50 / cluster 100 MHz (after the DC/DC) and the two
// operating points' average SoC powers (before it). NLopt BOBYQA (bounded, derivative-free)
// minimises sum(((model - paper) / sigma)^2) + ((beta - 2) / sigma_beta)^2. The prior on
// beta only picks, among parameter sets that fit equally well, the one closest to plain
// C V^2 f switching; the layer data are all at one voltage and cannot fix it alone.
#pragma once

#include <string>
#include <vector>

#include "explore/power_model.h"

namespace at::explore {

struct FitPoint {
  std::string label;
  std::string what;  // "layer power (after DC/DC)" or "SoC power (before DC/DC)"
  double paper_mw;
  double model_mw;
  double error_pct() const { return 100.0 * (model_mw - paper_mw) / paper_mw; }
};

struct FitOptions {
  bool fix_beta = false;  // fit with beta held at beta_value (diagnostic variant)
  double beta_value = 2.0;
  double sigma_mw = 1.0;
  double sigma_beta = 0.5;
};

struct FitResult {
  PowerParams params;
  std::vector<FitPoint> points;  // the 18 layers, then the operating points
  double cost = 0;
  double layer_rms_mw = 0;
  int evaluations = 0;
  std::string algorithm;
};

FitResult fit_power_model(const FitOptions& opt);

}  // namespace at::explore
