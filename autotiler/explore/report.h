// Everything the exploration report shows, computed once; the JSON and HTML writers only
// format it, so both carry the same numbers.
#pragma once

#include <string>
#include <vector>

#include "explore/braking.h"
#include "explore/closed_loop.h"
#include "explore/explore_input.h"
#include "explore/operating_points.h"
#include "explore/paper_figures.h"
#include "explore/power_fit.h"
#include "explore/quadrotor.h"

namespace at::explore {

struct PaperPointCompare {
  PaperOperatingPoint paper;
  FrameEval model;  // the input network at the paper's operating point
  double fps_error_pct() const { return 100 * (model.fps - paper.fps) / paper.fps; }
  double power_error_pct() const {
    return 100 * (model.avg_power_mw - paper.power_mw) / paper.power_mw;
  }
};

struct GridPoint {
  FrameEval eval;
  double max_safe_speed = 0;  // m/s, for the free distance
};

struct RateCheck {
  double fps;
  double stop_distance_m;  // from the first sighting to standstill
  bool stops;
};

struct Report {
  ExploreInput input;
  ExploreOptions options;
  FitResult fit;        // the model used
  FitResult fit_beta2;  // diagnostic: the same fit with beta = 2
  std::vector<PaperPointCompare> paper_points;
  std::vector<GridPoint> grid;
  Choice choice;
  // Closed loop.
  QuadrotorParams drone;
  FilterSpec filter;
  int detect_frames = 0;
  double range_m = 0;
  BrakingResult brake;  // at options.speed_mps
  BrakingSim brake_sim;
  BrakingResult brake_paper;  // at the paper's 4 m/s
  BrakingSim brake_paper_sim;
  double min_fps = 0;                             // to stop within range at options.speed_mps
  std::vector<RateCheck> paper_rates;             // 5 and 10 Hz at 4 m/s, 4 m free
  double paper_range_lo = 0, paper_range_hi = 0;  // detection ranges that give the paper's
                                                  // verdict (10 Hz stops, 5 Hz does not)
  double chosen_max_safe_speed = 0;
  double sim_tolerance = 0.10;  // relative, analytic vs simulation
  std::vector<std::string> chart_ids;
};

// Fails only on a bad URDF (err: "name: error: ...").
bool build_report(const ExploreInput& in, const ExploreOptions& opt, Report* out, std::string* err);

std::string report_json(const Report& r);
// Writes dir/report.json and dir/report.html (dir must exist).
bool write_report(const Report& r, const std::string& dir, std::string* err);
std::string report_html(const Report& r);

}  // namespace at::explore
