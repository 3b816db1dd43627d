// Time and energy of one frame at an operating point.
//
// Each layer has a cluster phase and an L3 phase, not overlapped (as in the paper's
// release, which fetches a layer's weights before running it):
//   t_layer = cluster_cycles / f_cl + fc_cycles / f_fc + l3_cycles / f_l3,
//   f_l3 = f_fc / kHyperBusDivider (the HyperBus clock comes from the SoC clock, as on the
//          paper's board), or the layer's fixed l3_clock_mhz when it gives one (the
//          emulator's HyperBus has its own fixed bandwidth),
//   frame time T = sum of t_layer, frame rate = 1 / T,
//   energy per frame E = sum over phases of P_in * t  (P_in: power before the DC/DC),
//   average power = E / T.
#pragma once

#include <vector>

#include "explore/explore_input.h"
#include "explore/power_model.h"

namespace at::explore {

constexpr double kHyperBusDivider = 2;  // HyperBus clock = SoC (FC) clock / 2

inline double hyperbus_mhz(double f_fc_mhz) {
  return f_fc_mhz / kHyperBusDivider;
}
// The clock a layer's L3 cycles count at, at an FC frequency.
inline double l3_clock_mhz(const LayerFigures& l, double f_fc_mhz) {
  return l.l3_clock_mhz > 0 ? l.l3_clock_mhz : hyperbus_mhz(f_fc_mhz);
}

struct LayerEval {
  double compute_s = 0;        // cluster phase + FC-only work
  double l3_s = 0;             // L3 transfers
  double compute_core_mw = 0;  // after DC/DC, during the compute phase
  double l3_core_mw = 0;
  double energy_mj = 0;  // before DC/DC
};

struct FrameEval {
  OperatingPoint op;
  double frame_s = 0;
  double fps = 0;
  double energy_mj = 0;      // before DC/DC
  double avg_power_mw = 0;   // before DC/DC
  double peak_power_mw = 0;  // highest phase power, before DC/DC
  double core_avg_mw = 0;    // after DC/DC
  std::vector<LayerEval> layers;
};

FrameEval evaluate_frame(const std::vector<LayerFigures>& layers, const PowerParams& p,
                         const OperatingPoint& op);

}  // namespace at::explore
