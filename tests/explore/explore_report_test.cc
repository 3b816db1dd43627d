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

using test::DefaultOptions;
using test::LoadFixture;

Report Build(const ExploreInput& in, const ExploreOptions& o) {
  Report r;
  std::string err;
  EXPECT_TRUE(BuildReport(in, o, &r, &err)) << err;
  return r;
}

double Rel(double a, double b) {
  return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
}

TEST(ReportJson, ConsistentNumbers) {
  const ExploreInput in = LoadFixture("dronet_paper.json");
  ExploreOptions o = DefaultOptions();
  o.min_fps = 10;
  o.max_power_mw = 150;
  const YAML::Node j = YAML::Load(ReportJson(Build(in, o)));

  // Frame time from the layers' cycles by the two-domain formula; rate and energy from it.
  const YAML::Node layers = j["layers"];
  ASSERT_EQ(layers.size(), in.layers.size());
  const YAML::Node ops = j["operating_points"];
  ASSERT_EQ(ops.size(), 6u * 6u + 9u * 9u);
  for (const YAML::Node& p : ops) {
    const double fc = p["op"]["f_fc_mhz"].as<double>() * 1e6;
    const double cl = p["op"]["f_cl_mhz"].as<double>() * 1e6;
    double t = 0;
    for (const YAML::Node& l : layers)
      t += l["cluster_cycles"].as<double>() / cl + l["fc_cycles"].as<double>() / fc +
           l["l3_cycles"].as<double>() / (l["l3_clock_mhz"].as<double>() > 0
                                              ? l["l3_clock_mhz"].as<double>() * 1e6
                                              : fc / 2);
    const double frame_ms = p["frame_ms"].as<double>();
    EXPECT_LT(Rel(frame_ms, t * 1e3), 1e-6);
    EXPECT_LT(Rel(p["fps"].as<double>(), 1e3 / frame_ms), 1e-6);
    EXPECT_LT(Rel(p["energy_mj"].as<double>(), p["avg_power_mw"].as<double>() * frame_ms / 1e3),
              1e-6);
    EXPECT_GE(p["peak_power_mw"].as<double>(), p["avg_power_mw"].as<double>() * (1 - 1e-6));
  }

  // The chosen point satisfies the requirements and is the grid's best.
  const YAML::Node ch = j["choice"];
  ASSERT_TRUE(ch["feasible"].as<bool>());
  const YAML::Node c = ch["chosen"];
  EXPECT_GE(c["fps"].as<double>(), 10 * (1 - 1e-6));
  EXPECT_LE(c["avg_power_mw"].as<double>(), 150 * (1 + 1e-6));
  double best = 1e300;
  for (const YAML::Node& p : ops)
    if (p["fps"].as<double>() >= 10 && p["avg_power_mw"].as<double>() <= 150)
      best = std::min(best, p["energy_mj"].as<double>());
  EXPECT_LE(c["energy_mj"].as<double>(), best * 1.02);
  EXPECT_LT(Rel(ch["grid_best"]["energy_mj"].as<double>(), best), 1e-6);

  // The paper's operating points with the model's figures and their errors.
  const YAML::Node pp = j["paper_operating_points"];
  ASSERT_EQ(pp.size(), 2u);
  for (const YAML::Node& p : pp) {
    const double e = 100 * (p["model_fps"].as<double>() / p["paper_fps"].as<double>() - 1);
    EXPECT_NEAR(p["fps_error_pct"].as<double>(), e, 1e-4);
    EXPECT_LT(std::fabs(e), 10) << p["label"].as<std::string>();
    EXPECT_LT(std::fabs(p["power_error_pct"].as<double>()), 5) << p["label"].as<std::string>();
    std::printf(
        "%-17s fps paper %4.1f model %5.2f (%+5.1f%%), mW paper %5.1f model %6.2f "
        "(%+5.1f%%)\n",
        p["label"].as<std::string>().c_str(), p["paper_fps"].as<double>(),
        p["model_fps"].as<double>(), p["fps_error_pct"].as<double>(),
        p["paper_power_mw"].as<double>(), p["model_power_mw"].as<double>(),
        p["power_error_pct"].as<double>());
  }
  // Every fit point has its error.
  for (const YAML::Node& p : j["power_fit"]["points"]) {
    const double e = 100 * (p["model_mw"].as<double>() / p["paper_mw"].as<double>() - 1);
    EXPECT_NEAR(p["error_pct"].as<double>(), e, 1e-3);
  }

  // Braking: the model against the simulation within the stated tolerance.
  const YAML::Node b = j["closed_loop"]["braking_paper_speed"];
  const double tol = j["closed_loop"]["sim_tolerance"].as<double>();
  EXPECT_LT(Rel(b["time_s"].as<double>(), b["sim_time_s"].as<double>()), tol);
  EXPECT_LT(Rel(b["distance_m"].as<double>(), b["sim_distance_m"].as<double>()), tol);
  // Minimum frame rate: v (N + 1) / (range - braking distance).
  const YAML::Node cl = j["closed_loop"];
  const double n = cl["filter"]["frames_to_detect"].as<double>();
  const double bd = cl["braking"]["distance_m"].as<double>();
  EXPECT_LT(Rel(cl["min_fps"].as<double>(), 4 * (n + 1) / (4 - bd)), 1e-6);
}

TEST(ReportJson, InfeasibleRequirements) {
  ExploreOptions o = DefaultOptions();
  o.min_fps = 100;
  const Report r = Build(LoadFixture("dronet_paper.json"), o);
  EXPECT_FALSE(r.choice.feasible);
  const YAML::Node j = YAML::Load(ReportJson(r));
  EXPECT_FALSE(j["choice"]["feasible"].as<bool>());
  EXPECT_NE(ReportHtml(r).find("No operating point meets the requirements"), std::string::npos);
}

TEST(Report, DeterministicAndComplete) {
  for (const char* fixture : {"dronet_paper.json", "tiny_synthetic.json"}) {
    const ExploreInput in = LoadFixture(fixture);
    ASSERT_FALSE(in.layers.empty()) << in.graph_name;
    const ExploreOptions o = DefaultOptions();
    const Report a = Build(in, o), b = Build(in, o);
    const std::string ja = ReportJson(a), ha = ReportHtml(a);
    EXPECT_EQ(ja, ReportJson(b));
    EXPECT_EQ(ha, ReportHtml(b));
    for (const std::string& id : a.chart_ids)
      EXPECT_NE(ha.find("<svg id=\"" + id + "\""), std::string::npos) << fixture << " " << id;
    // No script, no external resource.
    EXPECT_EQ(ha.find("<script"), std::string::npos);
    EXPECT_EQ(ha.find("http://"), ha.find("http://www.w3.org/2000/svg"));
    EXPECT_EQ(ha.find("https://"), std::string::npos);
  }
  const Report t = Build(LoadFixture("tiny_synthetic.json"), DefaultOptions());
  EXPECT_EQ(t.chart_ids.back(), "chart-l2-plan");
  const std::string h = ReportHtml(t);
  EXPECT_NE(h.find("feature-wise"), std::string::npos);  // a candidate
  EXPECT_NE(h.find("conv_a: 2 candidates"), std::string::npos);
}

}  // namespace
}  // namespace at::explore
