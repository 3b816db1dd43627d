#include "explore/report.h"

#include <cmath>
#include <fstream>

namespace at {
namespace explore {

bool BuildReport(const ExploreInput& in, const ExploreOptions& opt, Report* out, std::string* err) {
  Report r;
  r.input = in;
  r.options = opt;
  if (!ParseQuadrotorUrdf(opt.urdf_text, opt.urdf_name, &r.drone, err)) return false;

  r.fit = FitPowerModel(FitOptions());
  FitOptions b2;
  b2.fix_beta = true;
  b2.beta_value = 2.0;
  r.fit_beta2 = FitPowerModel(b2);
  const PowerParams& p = r.fit.params;

  for (const PaperOperatingPoint& o : PaperOperatingPoints())
    r.paper_points.push_back({o, EvaluateFrame(in.layers, p, {o.vdd, o.f_fc_mhz, o.f_cl_mhz})});

  r.filter = FilterSpec();
  r.filter.alpha = kPaperFilterAlpha;
  r.filter.threshold = kPaperStopThreshold;
  const ClosedLoop loop = MakeClosedLoop(r.drone, r.filter);
  r.detect_frames = loop.frames;
  r.range_m = opt.detect_range_m > 0 ? opt.detect_range_m : opt.free_distance_m;

  r.min_fps = loop.MinFps(opt.speed_mps, r.range_m);
  // The frame-rate floor the drone needs, when asked for; a stop that braking alone cannot
  // make has no floor that helps, so none is set and the report says so.
  if (opt.min_fps_from_closed_loop) r.options.min_fps = std::isfinite(r.min_fps) ? r.min_fps : 0;

  for (const OperatingPoint& op : OperatingGrid(opt.freq_step_mhz)) {
    GridPoint g;
    g.eval = EvaluateFrame(in.layers, p, op);
    g.max_safe_speed = loop.MaxSafeSpeed(g.eval.fps, r.range_m);
    r.grid.push_back(g);
  }
  Constraints c{r.options.min_fps, r.options.max_power_mw};
  r.choice = ChooseOperatingPoint(in.layers, p, c, opt.freq_step_mhz);
  if (r.choice.feasible)
    r.chosen_max_safe_speed = loop.MaxSafeSpeed(r.choice.chosen.fps, r.range_m);

  r.brake = BrakeAnalytic(r.drone, opt.speed_mps);
  r.brake_sim = BrakeSimulate(r.drone, opt.speed_mps);
  r.brake_paper = BrakeAnalytic(r.drone, kPaperBrakeSpeed);
  r.brake_paper_sim = BrakeSimulate(r.drone, kPaperBrakeSpeed);
  for (double f : {kPaperRateFails, kPaperRateOk}) {
    RateCheck rc;
    rc.fps = f;
    rc.stop_distance_m = loop.StopDistance(kPaperBrakeSpeed, f);
    rc.stops = rc.stop_distance_m <= kPaperFreeDistance;
    r.paper_rates.push_back(rc);
  }
  // The paper's verdict needs the obstacle seen within [stop distance at 10 Hz, at 5 Hz).
  r.paper_range_lo = loop.StopDistance(kPaperBrakeSpeed, kPaperRateOk);
  r.paper_range_hi = loop.StopDistance(kPaperBrakeSpeed, kPaperRateFails);

  r.chart_ids = {"chart-energy-heatmap", "chart-fps",     "chart-power-time", "chart-layer-power",
                 "chart-layer-cycles",   "chart-braking", "chart-safe-speed"};
  if (in.has_l2_plan) r.chart_ids.push_back("chart-l2-plan");
  *out = r;
  return true;
}

bool WriteReport(const Report& r, const std::string& dir, std::string* err) {
  for (const auto& [name, text] :
       {std::pair<std::string, std::string>{"report.json", ReportJson(r)},
        {"report.html", ReportHtml(r)}}) {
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

}  // namespace explore
}  // namespace at
