#include "explore/power_model.h"

#include <cmath>

#include "explore/frame_model.h"

namespace at::explore {

double mac_utilisation(const LayerFigures& l) {
  if (l.cluster_cycles <= 0) return 0;
  return static_cast<double>(l.macs) /
         (static_cast<double>(l.cluster_cycles) * cluster_peak_mac_per_cycle(l.dtype));
}

double leakage_mw(const PowerParams& p, double vdd) {
  // Geometric interpolation between the two calibrated voltages.
  return p.leak_mw * std::pow(p.leak_ratio, (vdd - 1.0) / 0.2);
}

static double voltage_factor(const PowerParams& p, double vdd) {
  return std::pow(vdd, p.beta);
}

double compute_power_mw(const PowerParams& p, const OperatingPoint& op, LayerKind kind,
                        double mac_util) {
  const double cl = p.c_cl[static_cast<int>(kind)] + p.c_mac * mac_util;
  return leakage_mw(p, op.vdd) +
         voltage_factor(p, op.vdd) * (p.c_fc * op.f_fc_mhz + cl * op.f_cl_mhz);
}

double l3_wait_power_mw(const PowerParams& p, const OperatingPoint& op) {
  return leakage_mw(p, op.vdd) + voltage_factor(p, op.vdd) * p.c_fc * op.f_fc_mhz;
}

std::vector<NamedValue> describe_params(const PowerParams& p) {
  std::vector<NamedValue> v = {
      {"leak_mw", "mW at 1.0 V", p.leak_mw, false},
      {"leak_ratio", "P_leak(1.2 V) / P_leak(1.0 V)", p.leak_ratio, true},
      {"c_fc", "mW/MHz at 1.0 V", p.c_fc, false},
  };
  for (int k = 0; k < kNumLayerKinds; ++k)
    v.push_back({std::string("c_cl_") + layer_kind_name(static_cast<LayerKind>(k)),
                 "mW/MHz at 1.0 V", p.c_cl[k], false});
  v.push_back({"c_mac", "mW/MHz per unit MAC utilisation", p.c_mac, false});
  v.push_back({"beta", "exponent of VDD", p.beta, false});
  v.push_back({"eta", "DC/DC efficiency", p.eta, false});
  return v;
}

}  // namespace at::explore
