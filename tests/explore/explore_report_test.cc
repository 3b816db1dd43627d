// report.json's consistency: its numbers obey the documented formulas, the chosen point
// meets the constraints, the paper's points are there with their errors; output is
// deterministic; report.html carries every chart.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>

#include "explore/report.h"
#include "explore_test_util.h"

namespace at::explore {
namespace {

using test::default_options;
using test::load_fixture;

Report make_report(const ExploreInput& in, const ExploreOptions& o) {
  Report r;
  std::string err;
  EXPECT_TRUE(build_report(in, o, &r, &err)) << err;
  return r;
}

double rel_diff(double a, double b) {
  return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
}

// report.json prints numbers with 7 significant digits: a relation between three of them
// holds to a few parts in 10^6.
constexpr double kJsonRel = 3e-6;

// Every relation report.json promises, checked on its own numbers (so the same check runs on
// a freshly built report and on the committed example docs/report/report.json).
void check_consistent(const YAML::Node& j, const std::string& what) {
  SCOPED_TRACE(what);
  const double min_fps = j["options"]["min_fps"].as<double>();
  const double max_mw = j["options"]["max_power_mw"].as<double>();
  // Frame time from the layers' cycles by the two-domain formula; rate and energy from it.
  const YAML::Node layers = j["layers"];
  ASSERT_GT(layers.size(), 0u);
  double cluster_cycles = 0;
  for (const YAML::Node& l : layers) {
    cluster_cycles += l["cluster_cycles"].as<double>();
    if (l["predicted_cycles"] && l["cluster_cycles"].as<double>() > 0) {
      EXPECT_NEAR(l["cost_model_error_pct"].as<double>(),
                  100 * (l["predicted_cycles"].as<double>() / l["cluster_cycles"].as<double>() - 1),
                  1e-3)
          << l["name"].as<std::string>();
    }
    for (const YAML::Node& c : l["candidates"])
      EXPECT_GT(c["l1_bytes"].as<double>(), 0) << l["name"].as<std::string>();
  }
  const YAML::Node ops = j["operating_points"];
  const double step = j["options"]["freq_step_mhz"].as<double>();
  // 1.0 V: 50..175 MHz, 1.2 V: 50..250 MHz, both clocks, in steps.
  const size_t n10 = static_cast<size_t>(std::floor(125 / step + 1e-9)) + 1;
  const size_t n12 = static_cast<size_t>(std::floor(200 / step + 1e-9)) + 1;
  ASSERT_EQ(ops.size(), n10 * n10 + n12 * n12);
  for (const YAML::Node& p : ops) {
    const double vdd = p["op"]["vdd_v"].as<double>();
    const double fc = p["op"]["f_fc_mhz"].as<double>() * 1e6;
    const double cl = p["op"]["f_cl_mhz"].as<double>() * 1e6;
    EXPECT_LE(std::max(fc, cl), (vdd < 1.1 ? 175e6 : 250e6) * (1 + 1e-12));
    EXPECT_GE(std::min(fc, cl), 50e6 * (1 - 1e-12));
    double t = 0, t_l3_fc = 0;
    for (const YAML::Node& l : layers) {
      const double l3 = l["l3_cycles"].as<double>(), l3_mhz = l["l3_clock_mhz"].as<double>();
      t += l["cluster_cycles"].as<double>() / cl + l["fc_cycles"].as<double>() / fc +
           (l3_mhz > 0 ? l3 / (l3_mhz * 1e6) : 0);
      if (l3_mhz <= 0) t_l3_fc += l3 / (fc / 2);
    }
    t += t_l3_fc;
    const double frame_ms = p["frame_ms"].as<double>();
    EXPECT_LT(rel_diff(frame_ms, t * 1e3), kJsonRel);
    EXPECT_LT(rel_diff(p["fps"].as<double>(), 1e3 / frame_ms), kJsonRel);
    // The cluster alone bounds the rate: fps <= f_cl / (sum of cluster cycles).
    EXPECT_LE(p["fps"].as<double>(), cl / cluster_cycles * (1 + 1e-9));
    EXPECT_LT(
        rel_diff(p["energy_mj"].as<double>(), p["avg_power_mw"].as<double>() * frame_ms / 1e3),
        kJsonRel);
    EXPECT_GE(p["peak_power_mw"].as<double>(), p["avg_power_mw"].as<double>() * (1 - kJsonRel));
  }

  // The chosen point satisfies the requirements and is (within 2%) the grid's best.
  const YAML::Node ch = j["choice"];
  double best = 1e300;
  for (const YAML::Node& p : ops)
    if ((min_fps <= 0 || p["fps"].as<double>() >= min_fps) &&
        (max_mw <= 0 || p["avg_power_mw"].as<double>() <= max_mw))
      best = std::min(best, p["energy_mj"].as<double>());
  ASSERT_EQ(ch["feasible"].as<bool>(), best < 1e300);
  if (best < 1e300) {
    const YAML::Node c = ch["chosen"];
    if (min_fps > 0) {
      EXPECT_GE(c["fps"].as<double>(), min_fps * (1 - kJsonRel));
    }
    if (max_mw > 0) {
      EXPECT_LE(c["avg_power_mw"].as<double>(), max_mw * (1 + kJsonRel));
    }
    EXPECT_LE(c["energy_mj"].as<double>(), best * 1.02);
    EXPECT_LT(rel_diff(ch["grid_best"]["energy_mj"].as<double>(), best), kJsonRel);
    EXPECT_LT(rel_diff(c["energy_mj"].as<double>(),
                       c["avg_power_mw"].as<double>() * c["frame_ms"].as<double>() / 1e3),
              kJsonRel);
  }

  // The paper's operating points with the model's figures and their errors.
  const YAML::Node pp = j["paper_operating_points"];
  ASSERT_EQ(pp.size(), 2u);
  EXPECT_EQ(pp[0]["paper_fps"].as<double>(), 6);
  EXPECT_EQ(pp[0]["paper_power_mw"].as<double>(), 45);
  EXPECT_EQ(pp[1]["paper_fps"].as<double>(), 18);
  EXPECT_EQ(pp[1]["paper_power_mw"].as<double>(), 272);
  for (const YAML::Node& p : pp) {
    EXPECT_NEAR(p["fps_error_pct"].as<double>(),
                100 * (p["model_fps"].as<double>() / p["paper_fps"].as<double>() - 1), 1e-4);
    EXPECT_NEAR(p["power_error_pct"].as<double>(),
                100 * (p["model_power_mw"].as<double>() / p["paper_power_mw"].as<double>() - 1),
                1e-4);
    EXPECT_LT(rel_diff(p["model_energy_mj"].as<double>(),
                       p["model_power_mw"].as<double>() / p["model_fps"].as<double>()),
              kJsonRel);
    std::printf(
        "%s: %-17s fps paper %4.1f model %5.2f (%+5.1f%%), mW paper %5.1f model %6.2f "
        "(%+5.1f%%)\n",
        what.c_str(), p["label"].as<std::string>().c_str(), p["paper_fps"].as<double>(),
        p["model_fps"].as<double>(), p["fps_error_pct"].as<double>(),
        p["paper_power_mw"].as<double>(), p["model_power_mw"].as<double>(),
        p["power_error_pct"].as<double>());
  }
  // Every fit point has its error.
  for (const YAML::Node& p : j["power_fit"]["points"]) {
    const double e = 100 * (p["model_mw"].as<double>() / p["paper_mw"].as<double>() - 1);
    EXPECT_NEAR(p["error_pct"].as<double>(), e, 1e-3);
  }

  // Braking: the model against the simulation within the stated tolerance (10%).
  const YAML::Node cl = j["closed_loop"];
  const double tol = cl["sim_tolerance"].as<double>();
  EXPECT_LE(tol, 0.10);
  for (const char* key : {"braking", "braking_paper_speed"}) {
    const YAML::Node b = cl[key];
    EXPECT_LT(rel_diff(b["time_s"].as<double>(), b["sim_time_s"].as<double>()), tol) << key;
    EXPECT_LT(rel_diff(b["distance_m"].as<double>(), b["sim_distance_m"].as<double>()), tol) << key;
  }
  // Detection: the filter p_k = (1 - a) p_(k-1) + a c first exceeds the threshold at N.
  const YAML::Node f = cl["filter"];
  const int n = f["frames_to_detect"].as<int>();
  const double a = f["alpha"].as<double>(), c_obs = f["c_obstacle"].as<double>();
  double pk = 0;
  int k = 0;
  while (k < 100 && !(pk > f["threshold"].as<double>())) {
    pk = (1 - a) * pk + a * c_obs;
    ++k;
  }
  EXPECT_EQ(n, k);
  // Minimum frame rate: v (N + 1) / (range - braking distance).
  const double v = j["options"]["speed_mps"].as<double>();
  const double range = j["options"]["detect_range_m"].as<double>();
  const double bd = cl["braking"]["distance_m"].as<double>();
  EXPECT_LT(rel_diff(cl["min_fps"].as<double>(), v * (n + 1) / (range - bd)), kJsonRel);
  // Safe speed per point: stopping from it at the point's rate uses at most the range, and
  // the speed grows with the frame rate.
  for (const YAML::Node& p : ops) {
    const double vs = p["max_safe_speed_mps"].as<double>();
    EXPECT_GT(vs, 0);
    EXPECT_LE(vs * (n + 1) / p["fps"].as<double>(), range);
  }
  // The paper's 5 / 10 Hz at 4 m/s: the distances used, and the verdict against 4 m.
  for (const YAML::Node& r : cl["paper_rates"]) {
    EXPECT_LT(rel_diff(r["stop_distance_m"].as<double>(),
                       4 * (n + 1) / r["fps"].as<double>() +
                           cl["braking_paper_speed"]["distance_m"].as<double>()),
              kJsonRel);
    EXPECT_EQ(r["stops"].as<bool>(), r["stop_distance_m"].as<double>() <= 4);
  }
}

TEST(ReportJson, ConsistentNumbers) {
  const ExploreInput in = load_fixture("dronet_paper.json");
  ExploreOptions o = default_options();
  o.min_fps = 10;
  o.max_power_mw = 150;
  check_consistent(YAML::Load(report_json(make_report(in, o))), "paper fixture");
  // Other requirements and flight conditions.
  o.min_fps = 0;
  o.max_power_mw = 40;
  o.speed_mps = 2;
  o.free_distance_m = 3;
  o.freq_step_mhz = 12.5;
  check_consistent(YAML::Load(report_json(make_report(in, o))), "power budget only");
  // The frame-rate floor from the closed loop.
  o = default_options();
  o.min_fps_from_closed_loop = true;
  o.max_power_mw = 100;
  const YAML::Node j = YAML::Load(report_json(make_report(in, o)));
  check_consistent(j, "closed-loop floor");
  EXPECT_TRUE(j["options"]["min_fps_from_closed_loop"].as<bool>());
  EXPECT_LT(
      rel_diff(j["options"]["min_fps"].as<double>(), j["closed_loop"]["min_fps"].as<double>()),
      kJsonRel);
  EXPECT_GT(j["options"]["min_fps"].as<double>(), 1);
  o = default_options();
  check_consistent(YAML::Load(report_json(make_report(load_fixture("tiny_synthetic.json"), o))),
                   "tiny");
}

// With only cluster cycles the frame rate is exactly f_cl / cycles.
TEST(ReportJson, FrameRateIsClusterClockOverCycles) {
  ExploreInput in;
  in.graph_name = "cluster_only";
  LayerFigures a, b;
  a.name = "a";
  a.macs = 1000000;
  a.cluster_cycles = 700000;
  b.name = "b";
  b.kind = LayerKind::kEltwise;
  b.cluster_cycles = 300000;
  in.layers = {a, b};
  const YAML::Node j = YAML::Load(report_json(make_report(in, default_options())));
  for (const YAML::Node& p : j["operating_points"])
    EXPECT_LT(
        rel_diff(p["fps"].as<double>(), p["op"]["f_cl_mhz"].as<double>() * 1e6 / (700000 + 300000)),
        1e-9);
}

// The committed example report (docs/report, from `scripts/update-report.sh` with the real
// weights).
TEST(ReportJson, CommittedDronetReportIsConsistent) {
  const std::string path = std::string(AT_EXPLORE_DOCS_DIR) + "/report/report.json";
  const std::string text = test::read_text(path);
  if (text.empty()) GTEST_SKIP() << "docs/report/report.json not present";
  const YAML::Node j = YAML::Load(text);
  EXPECT_EQ(j["graph"].as<std::string>(), "dronet");
  EXPECT_NE(j["source"].as<std::string>().find("gap8-emu"), std::string::npos);
  EXPECT_EQ(j["layers"].size(), 18u);
  // Emulated and predicted cycles, the chosen tiling among the candidates, per layer.
  for (const YAML::Node& l : j["layers"]) {
    EXPECT_TRUE(l["predicted_cycles"]) << l["name"].as<std::string>();
    EXPECT_TRUE(l["tiling"]) << l["name"].as<std::string>();
    int chosen = 0;
    for (const YAML::Node& c : l["candidates"]) chosen += c["chosen"].as<bool>();
    EXPECT_EQ(chosen, 1) << l["name"].as<std::string>();
  }
  check_consistent(j, "docs/report");
  const std::string html =
      test::read_text(std::string(AT_EXPLORE_DOCS_DIR) + "/report/report.html");
  for (const YAML::Node& id : j["charts"])
    EXPECT_NE(html.find("<svg id=\"" + id.as<std::string>() + "\""), std::string::npos);
}

TEST(ReportJson, InfeasibleRequirements) {
  ExploreOptions o = default_options();
  o.min_fps = 100;
  const Report r = make_report(load_fixture("dronet_paper.json"), o);
  EXPECT_FALSE(r.choice.feasible);
  const YAML::Node j = YAML::Load(report_json(r));
  EXPECT_FALSE(j["choice"]["feasible"].as<bool>());
  EXPECT_NE(report_html(r).find("No operating point meets the requirements"), std::string::npos);
}

TEST(Report, DeterministicAndComplete) {
  for (const char* fixture : {"dronet_paper.json", "tiny_synthetic.json"}) {
    const ExploreInput in = load_fixture(fixture);
    ASSERT_FALSE(in.layers.empty()) << in.graph_name;
    const ExploreOptions o = default_options();
    const Report a = make_report(in, o), b = make_report(in, o);
    const std::string ja = report_json(a), ha = report_html(a);
    EXPECT_EQ(ja, report_json(b));
    EXPECT_EQ(ha, report_html(b));
    for (const std::string& id : a.chart_ids)
      EXPECT_NE(ha.find("<svg id=\"" + id + "\""), std::string::npos) << fixture << " " << id;
    // No script, no external resource.
    EXPECT_EQ(ha.find("<script"), std::string::npos);
    EXPECT_EQ(ha.find("http://"), ha.find("http://www.w3.org/2000/svg"));
    EXPECT_EQ(ha.find("https://"), std::string::npos);
  }
  const Report t = make_report(load_fixture("tiny_synthetic.json"), default_options());
  EXPECT_EQ(t.chart_ids.back(), "chart-l2-plan");
  const std::string h = report_html(t);
  EXPECT_NE(h.find("feature-wise"), std::string::npos);  // a candidate
  EXPECT_NE(h.find("conv_a: 2 candidates"), std::string::npos);
}

}  // namespace
}  // namespace at::explore
