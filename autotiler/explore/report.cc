#include "explore/report.h"

#include <cmath>
#include <fstream>

namespace at::explore {

bool build_report(const ExploreInput& in, const ExploreOptions& opt, Report* out,
                  std::string* err) {
  Report r;
  r.input = in;
  r.options = opt;
  if (!parse_quadrotor_urdf(opt.urdf_text, opt.urdf_name, &r.drone, err)) return false;

  r.fit = fit_power_model(FitOptions());
  FitOptions b2;
  b2.fix_beta = true;
  b2.beta_value = 2.0;
  r.fit_beta2 = fit_power_model(b2);
  const PowerParams& p = r.fit.params;

  for (const PaperOperatingPoint& o : paper_operating_points())
    r.paper_points.push_back({o, evaluate_frame(in.layers, p, {o.vdd, o.f_fc_mhz, o.f_cl_mhz})});

  r.filter = FilterSpec();
  r.filter.alpha = kPaperFilterAlpha;
  r.filter.threshold = kPaperStopThreshold;
  const ClosedLoop loop = make_closed_loop(r.drone, r.filter);
  r.detect_frames = loop.frames;
  r.range_m = opt.detect_range_m > 0 ? opt.detect_range_m : opt.free_distance_m;

  r.min_fps = loop.min_fps(opt.speed_mps, r.range_m);
  // The frame-rate floor the drone needs, when asked for; a stop that braking alone cannot
  // make has no floor that helps, so none is set and the report says so.
  if (opt.min_fps_from_closed_loop) r.options.min_fps = std::isfinite(r.min_fps) ? r.min_fps : 0;

  for (const OperatingPoint& op : operating_grid(opt.freq_step_mhz)) {
    GridPoint g;
    g.eval = evaluate_frame(in.layers, p, op);
    g.max_safe_speed = loop.max_safe_speed(g.eval.fps, r.range_m);
    r.grid.push_back(g);
  }
  Constraints c{r.options.min_fps, r.options.max_power_mw};
  r.choice = choose_operating_point(in.layers, p, c, opt.freq_step_mhz);
  if (r.choice.feasible)
    r.chosen_max_safe_speed = loop.max_safe_speed(r.choice.chosen.fps, r.range_m);

  r.brake = brake_analytic(r.drone, opt.speed_mps);
  r.brake_sim = brake_simulate(r.drone, opt.speed_mps);
  r.brake_paper = brake_analytic(r.drone, kPaperBrakeSpeed);
  r.brake_paper_sim = brake_simulate(r.drone, kPaperBrakeSpeed);
  for (double f : {kPaperRateFails, kPaperRateOk}) {
    RateCheck rc;
    rc.fps = f;
    rc.stop_distance_m = loop.stop_distance(kPaperBrakeSpeed, f);
    rc.stops = rc.stop_distance_m <= kPaperFreeDistance;
    r.paper_rates.push_back(rc);
  }
  // The paper's verdict needs the obstacle seen within [stop distance at 10 Hz, at 5 Hz).
  r.paper_range_lo = loop.stop_distance(kPaperBrakeSpeed, kPaperRateOk);
  r.paper_range_hi = loop.stop_distance(kPaperBrakeSpeed, kPaperRateFails);

  r.chart_ids = {"chart-energy-heatmap", "chart-fps",     "chart-power-time", "chart-layer-power",
                 "chart-layer-cycles",   "chart-braking", "chart-safe-speed"};
  if (in.has_l2_plan) r.chart_ids.push_back("chart-l2-plan");
  *out = r;
  return true;
}

bool write_report(const Report& r, const std::string& dir, std::string* err) {
  for (const auto& [name, text] :
       {std::pair<std::string, std::string>{"report.json", report_json(r)},
        {"report.html", report_html(r)}}) {
    const std::string path = dir + "/" + name;
    std::ofstream f(path, std::ios::binary);
    f << text;
    if (!f) {
      *err = path + ": error: cannot write";
      return false;
    }
  }
  return true;
}

}  // namespace at::explore
