#include "explore/operating_points.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>

namespace at::explore {

const std::vector<VoltageLevel>& voltage_levels() {
  static const std::vector<VoltageLevel> kLevels = {{1.0, 50, 175}, {1.2, 50, 250}};
  return kLevels;
}

static std::vector<double> frequencies(const VoltageLevel& v, double step) {
  std::vector<double> f;
  for (int i = 0;; ++i) {
    const double x = v.f_min_mhz + i * step;
    if (x > v.f_max_mhz + 1e-9) break;
    f.push_back(x);
  }
  return f;
}

std::vector<OperatingPoint> operating_grid(double step_mhz) {
  std::vector<OperatingPoint> g;
  for (const VoltageLevel& v : voltage_levels())
    for (double fc : frequencies(v, step_mhz))
      for (double cl : frequencies(v, step_mhz)) g.push_back({v.vdd, fc, cl});
  return g;
}

bool satisfies(const FrameEval& f, const Constraints& c) {
  // A relative tolerance keeps a point that meets a bound exactly from failing by rounding.
  if (c.min_fps > 0 && f.fps < c.min_fps * (1 - 1e-9)) return false;
  if (c.max_power_mw > 0 && f.avg_power_mw > c.max_power_mw * (1 + 1e-9)) return false;
  return true;
}

namespace {

struct Ctx {
  const std::vector<LayerFigures>* layers;
  const PowerParams* p;
  const Constraints* c;
  double vdd;
  int evaluations = 0;
};

FrameEval evaluate_at(const Ctx& ctx, const std::vector<double>& x) {
  return evaluate_frame(*ctx.layers, *ctx.p, {ctx.vdd, x[0], x[1]});
}

double energy_cost(const std::vector<double>& x, std::vector<double>& grad, void* d) {
  (void)grad;
  Ctx* ctx = static_cast<Ctx*>(d);
  ++ctx->evaluations;
  return evaluate_at(*ctx, x).energy_mj;
}

// Constraints in NLopt's form g(x) <= 0, normalised so COBYLA's steps are comparable.
double fps_constraint(const std::vector<double>& x, std::vector<double>& grad, void* d) {
  (void)grad;
  Ctx* ctx = static_cast<Ctx*>(d);
  return 1.0 - evaluate_at(*ctx, x).fps / ctx->c->min_fps;
}

double power_constraint(const std::vector<double>& x, std::vector<double>& grad, void* d) {
  (void)grad;
  Ctx* ctx = static_cast<Ctx*>(d);
  return evaluate_at(*ctx, x).avg_power_mw / ctx->c->max_power_mw - 1.0;
}

}  // namespace

Choice choose_operating_point(const std::vector<LayerFigures>& layers, const PowerParams& p,
                              const Constraints& c, double step_mhz) {
  Choice ch;
  // Exhaustive grid search (the cross-check).
  for (const OperatingPoint& op : operating_grid(step_mhz)) {
    FrameEval f = evaluate_frame(layers, p, op);
    if (satisfies(f, c) && (!ch.grid_feasible || f.energy_mj < ch.grid_best.energy_mj)) {
      ch.grid_best = f;
      ch.grid_feasible = true;
    }
  }
  // Continuous relaxation per voltage, then the surrounding grid points.
  std::vector<FrameEval> near;
  for (const VoltageLevel& v : voltage_levels()) {
    Ctx ctx{&layers, &p, &c, v.vdd};
    nlopt::opt solver(nlopt::LN_COBYLA, 2);
    solver.set_lower_bounds({v.f_min_mhz, v.f_min_mhz});
    solver.set_upper_bounds({v.f_max_mhz, v.f_max_mhz});
    solver.set_min_objective(energy_cost, &ctx);
    if (c.min_fps > 0) solver.add_inequality_constraint(fps_constraint, &ctx, 1e-9);
    if (c.max_power_mw > 0) solver.add_inequality_constraint(power_constraint, &ctx, 1e-9);
    solver.set_xtol_abs(1e-6);
    solver.set_maxeval(5000);
    std::vector<double> x = {v.f_max_mhz, v.f_max_mhz};  // fastest: meets a frame-rate floor
    double e = 0;
    try {
      solver.optimize(x, e);
    } catch (const std::exception&) {
      // Keep the last point; its feasibility is checked below.
    }
    RelaxedPoint r;
    r.vdd = v.vdd;
    r.op = {v.vdd, x[0], x[1]};
    FrameEval f = evaluate_frame(layers, p, r.op);
    r.energy_mj = f.energy_mj;
    // COBYLA meets constraints only to its tolerance: judge the relaxed point loosely.
    Constraints loose = c;
    loose.min_fps *= 1 - 1e-6;
    loose.max_power_mw *= 1 + 1e-6;
    r.feasible = satisfies(f, loose);
    r.evaluations = ctx.evaluations;
    ch.relaxed.push_back(r);
    if (!r.feasible) continue;
    for (int i = 0; i < 4; ++i) {
      auto snap = [&](double f_mhz, bool up) {
        const double k = (f_mhz - v.f_min_mhz) / step_mhz;
        double s = v.f_min_mhz + step_mhz * (up ? std::ceil(k - 1e-9) : std::floor(k + 1e-9));
        return std::min(std::max(s, v.f_min_mhz), v.f_max_mhz);
      };
      OperatingPoint op{v.vdd, snap(x[0], i & 1), snap(x[1], i & 2)};
      // The grid's top may not be a multiple of the step: keep only grid points.
      if (std::fmod(op.f_fc_mhz - v.f_min_mhz, step_mhz) > 1e-9 ||
          std::fmod(op.f_cl_mhz - v.f_min_mhz, step_mhz) > 1e-9)
        continue;
      near.push_back(evaluate_frame(layers, p, op));
    }
  }
  for (const FrameEval& f : near) {
    if (satisfies(f, c) && (!ch.feasible || f.energy_mj < ch.chosen.energy_mj)) {
      ch.chosen = f;
      ch.feasible = true;
      ch.how = "nearest grid point of the relaxed optimum";
    }
  }
  if (!ch.feasible && ch.grid_feasible) {
    ch.chosen = ch.grid_best;
    ch.feasible = true;
    ch.how = "grid search (no grid point next to the relaxed optimum is feasible)";
  }
  if (!ch.feasible) ch.how = "no operating point meets the constraints";
  return ch;
}

}  // namespace at::explore
