#include "explore/frame_model.h"

#include <algorithm>

namespace at::explore {

FrameEval evaluate_frame(const std::vector<LayerFigures>& layers, const PowerParams& p,
                         const OperatingPoint& op) {
  FrameEval f;
  f.op = op;
  const double cl_hz = op.f_cl_mhz * 1e6, fc_hz = op.f_fc_mhz * 1e6;
  const double wait_mw = l3_wait_power_mw(p, op);
  double core_mj = 0;
  for (const LayerFigures& l : layers) {
    LayerEval e;
    e.compute_s =
        static_cast<double>(l.cluster_cycles) / cl_hz + static_cast<double>(l.fc_cycles) / fc_hz;
    e.l3_s = static_cast<double>(l.l3_cycles) / (l3_clock_mhz(l, op.f_fc_mhz) * 1e6);
    e.compute_core_mw = compute_power_mw(p, op, l.kind, mac_utilisation(l));
    e.l3_core_mw = wait_mw;
    const double core = e.compute_core_mw * e.compute_s + e.l3_core_mw * e.l3_s;  // mW*s = mJ
    core_mj += core;
    e.energy_mj = core / p.eta;
    f.frame_s += e.compute_s + e.l3_s;
    f.energy_mj += e.energy_mj;
    if (e.compute_s > 0) f.peak_power_mw = std::max(f.peak_power_mw, e.compute_core_mw / p.eta);
    if (e.l3_s > 0) f.peak_power_mw = std::max(f.peak_power_mw, e.l3_core_mw / p.eta);
    f.layers.push_back(e);
  }
  if (f.frame_s > 0) {
    f.fps = 1.0 / f.frame_s;
    f.avg_power_mw = f.energy_mj / f.frame_s;
    f.core_avg_mw = core_mj / f.frame_s;
  }
  return f;
}

}  // namespace at::explore
