// The figures the PULP-DroNet paper measured on GAP8 (design/DRONET.md, the paper's Table
// of per-layer power and time, and its two operating points). They calibrate the power
// model and are printed beside the model's figures in the report.
#pragma once

#include <vector>

#include "explore/explore_input.h"

namespace at::explore {

struct PaperLayer {
  const char* name;
  LayerKind kind;
  long long macs;
  long long l3_bytes;  // weights + biases, int16
  double time_ms;      // execution time at VDD 1.0 V, FC 50 MHz, cluster 100 MHz
  double l3_ms;        // L3 -> L2 time at the same point
  double power_mw;     // average power, after the DC/DC converter
};
const std::vector<PaperLayer>& paper_layers();

// The operating point the per-layer table was measured at.
constexpr double kPaperLayerVdd = 1.0;
constexpr double kPaperLayerFcMhz = 50;
constexpr double kPaperLayerClMhz = 100;

struct PaperOperatingPoint {
  const char* label;
  double vdd, f_fc_mhz, f_cl_mhz;
  double fps;       // frames per second
  double power_mw;  // SoC, before the DC/DC converter
  double board_mw;  // the whole PULP-Shield
};
const std::vector<PaperOperatingPoint>& paper_operating_points();

// Closed-loop figures.
constexpr double kPaperBrakeSpeed = 4.0;     // m/s
constexpr double kPaperBrakeTime = 0.400;    // s
constexpr double kPaperBrakeDistance = 0.7;  // m
constexpr double kPaperFreeDistance = 4.0;   // m
constexpr double kPaperFilterAlpha = 0.7;
constexpr double kPaperStopThreshold = 0.7;
constexpr double kPaperRateOk = 10.0;    // Hz: the drone stops in time
constexpr double kPaperRateFails = 5.0;  // Hz: it does not

// The per-layer table as LayerFigures (cycles = time x clock; L3 cycles in HyperBus cycles
// at FC 50 MHz). Used for the fit and as the DroNet fixture.
std::vector<LayerFigures> paper_layer_figures();

}  // namespace at::explore
