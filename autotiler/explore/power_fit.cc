#include "explore/power_fit.h"

#include <nlopt.hpp>

#include <cmath>

#include "explore/frame_model.h"
#include "explore/paper_figures.h"

namespace at::explore {

namespace {

// The fitted parameters: one table gives their order, bounds and start values.
struct ParamSpec {
  const char* name;
  double lower, upper, start;
};
constexpr ParamSpec kSpecs[] = {
    {"leak_mw", 0.5, 20, 2},      {"c_fc", 0, 1, 0.1},         {"c_cl_conv", 0, 1, 0.25},
    {"c_cl_conv1x1", 0, 1, 0.25}, {"c_cl_eltwise", 0, 1, 0.1}, {"c_cl_linear", 0, 1, 0.02},
    {"c_mac", 0, 2, 0.1},         {"beta", 1.5, 5, 2.5},       {"eta", 0.6, 1, 0.85},
};
constexpr int kNumParams = sizeof(kSpecs) / sizeof(kSpecs[0]);
constexpr int kBeta = 7;

PowerParams from_vector(const std::vector<double>& x) {
  PowerParams p;
  p.leak_mw = x[0];
  p.c_fc = x[1];
  for (int k = 0; k < kNumLayerKinds; ++k) p.c_cl[k] = x[2 + k];
  p.c_mac = x[6];
  p.beta = x[7];
  p.eta = x[8];
  return p;
}

struct Problem {
  FitOptions opt;
  std::vector<LayerFigures> layers = paper_layer_figures();
  int evaluations = 0;
};

std::vector<FitPoint> fit_points(const PowerParams& p, const std::vector<LayerFigures>& layers) {
  std::vector<FitPoint> pts;
  const OperatingPoint layer_op{kPaperLayerVdd, kPaperLayerFcMhz, kPaperLayerClMhz};
  for (const LayerFigures& l : layers)
    pts.push_back({l.name, "layer power (after DC/DC)", l.paper_power_mw,
                   compute_power_mw(p, layer_op, l.kind, mac_utilisation(l))});
  for (const PaperOperatingPoint& o : paper_operating_points()) {
    FrameEval f = evaluate_frame(layers, p, {o.vdd, o.f_fc_mhz, o.f_cl_mhz});
    pts.push_back({o.label, "SoC power (before DC/DC)", o.power_mw, f.avg_power_mw});
  }
  return pts;
}

double fit_cost(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  (void)grad;  // derivative-free algorithm
  Problem* pr = static_cast<Problem*>(data);
  ++pr->evaluations;
  PowerParams p = from_vector(x);
  double c = 0;
  for (const FitPoint& f : fit_points(p, pr->layers)) {
    const double r = (f.model_mw - f.paper_mw) / pr->opt.sigma_mw;
    c += r * r;
  }
  const double rb = (p.beta - 2.0) / pr->opt.sigma_beta;
  return c + rb * rb;
}

}  // namespace

FitResult fit_power_model(const FitOptions& opt) {
  Problem pr;
  pr.opt = opt;
  std::vector<double> lo, hi, x;
  for (int i = 0; i < kNumParams; ++i) {
    lo.push_back(kSpecs[i].lower);
    hi.push_back(kSpecs[i].upper);
    x.push_back(kSpecs[i].start);
  }
  if (opt.fix_beta) {
    // BOBYQA needs lower < upper: pin beta by a bound of negligible width.
    lo[kBeta] = opt.beta_value;
    hi[kBeta] = opt.beta_value + 1e-12;
    x[kBeta] = opt.beta_value;
  }
  nlopt::opt solver(nlopt::LN_BOBYQA, kNumParams);
  solver.set_lower_bounds(lo);
  solver.set_upper_bounds(hi);
  solver.set_min_objective(fit_cost, &pr);
  solver.set_xtol_rel(1e-12);
  solver.set_ftol_abs(1e-14);
  solver.set_maxeval(40000);
  double cost = 0;
  try {
    solver.optimize(x, cost);
  } catch (const nlopt::roundoff_limited&) {
    // The best point found so far is in x; good enough for a fit reported with its errors.
  }
  FitResult r;
  r.params = from_vector(x);
  r.points = fit_points(r.params, pr.layers);
  std::vector<double> unused;
  r.cost = fit_cost(x, unused, &pr);
  r.evaluations = pr.evaluations;
  r.algorithm = std::string("NLopt ") + solver.get_algorithm_name();
  double ss = 0;
  int n = 0;
  for (const FitPoint& f : r.points) {
    if (f.what[0] != 'l') continue;
    ss += (f.model_mw - f.paper_mw) * (f.model_mw - f.paper_mw);
    ++n;
  }
  r.layer_rms_mw = n ? std::sqrt(ss / n) : 0;
  return r;
}

}  // namespace at::explore
