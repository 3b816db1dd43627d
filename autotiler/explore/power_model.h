// GAP8 power per domain: leakage plus switching, with a per-layer cluster activity.
//
//   P_core = P_leak(V) + (V / 1 V)^beta * (c_fc * f_fc + f_cl * (c_cl[kind] + c_mac * u))
//   P_in   = P_core / eta
//
// P_core is the power after the SoC's DC/DC converter (the paper's per-layer table), P_in
// before it (the paper's operating points). u = MACs / (cluster cycles * peak) is the
// fraction of the cluster's MAC peak with the layer's data type the layer reaches (16 for
// Fixed16: 8 cores x 2 MAC/cycle; 32 for int8: 8 x 4), i.e. how busy the cores' SIMD
// dot-product units are, the activity the paper's 16-bit layers calibrate; kind is
// the layer's activity class. While the FC waits for an L3 transfer the cluster is clock
// gated (its switching term is 0). P_leak(1.2 V) = leak_ratio * P_leak(1.0 V), with
// leak_ratio an assumption (see docs/explore.md): one voltage's worth of layer data cannot
// separate leakage from switching.
#pragma once

#include <string>
#include <vector>

#include "explore/explore_input.h"

namespace at::explore {

struct OperatingPoint {
  double vdd = 1.0;
  double f_fc_mhz = 50;
  double f_cl_mhz = 100;
};

struct PowerParams {
  double leak_mw = 2;     // leakage at 1.0 V, both domains
  double leak_ratio = 2;  // leakage at 1.2 V over leakage at 1.0 V (fixed)
  double c_fc = 0.1;      // mW/MHz at 1.0 V: FC domain (FC core, L2, uDMA, HyperBus)
  double c_cl[kNumLayerKinds] = {0.2, 0.2, 0.1, 0.0};  // mW/MHz at 1.0 V, cluster, per kind
  double c_mac = 0.1;                                  // mW/MHz per unit of MAC utilisation
  double beta = 2;                                     // exponent of VDD in the switching power
  double eta = 0.87;                                   // DC/DC efficiency
};

// Fraction of the cluster's MAC peak with the layer's dtype that the layer reaches.
double mac_utilisation(const LayerFigures& l);

double leakage_mw(const PowerParams& p, double vdd);
// Power after the DC/DC during a layer's cluster phase and during an L3 wait.
double compute_power_mw(const PowerParams& p, const OperatingPoint& op, LayerKind kind,
                        double mac_util);
double l3_wait_power_mw(const PowerParams& p, const OperatingPoint& op);

// The fitted parameters as a flat list (name, unit, value), in one order, for reports.
struct NamedValue {
  std::string name;
  std::string unit;
  double value;
  bool fixed;  // not fitted
};
std::vector<NamedValue> describe_params(const PowerParams& p);

}  // namespace at::explore
