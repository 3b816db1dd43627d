// The models one by one: input format, power fit, frame model, operating-point choice,
// drone description, braking, closed loop.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "explore/braking.h"
#include "explore/closed_loop.h"
#include "explore/frame_model.h"
#include "explore/operating_points.h"
#include "explore/paper_figures.h"
#include "explore/power_fit.h"
#include "explore_test_util.h"

namespace at::explore {
namespace {

using test::load_fixture;

TEST(ExploreInput, PaperFixtureEqualsTheBuiltInTable) {
  ExploreInput in = load_fixture("dronet_paper.json");
  ASSERT_EQ(in.graph_name, "dronet");
  const std::vector<LayerFigures> t = paper_layer_figures();
  ASSERT_EQ(in.layers.size(), t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(in.layers[i].name, t[i].name);
    EXPECT_EQ(in.layers[i].kind, t[i].kind);
    EXPECT_EQ(in.layers[i].macs, t[i].macs);
    EXPECT_EQ(in.layers[i].cluster_cycles, t[i].cluster_cycles);
    EXPECT_EQ(in.layers[i].l3_bytes, t[i].l3_bytes);
    EXPECT_EQ(in.layers[i].l3_cycles, t[i].l3_cycles);
    EXPECT_DOUBLE_EQ(in.layers[i].paper_power_mw, t[i].paper_power_mw);
  }
}

TEST(ExploreInput, ErrorsAreLocated) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"{\"graph\": \"g\", \"layers\": [{\"name\": \"a\", \"kind\": \"pool\", "
       "\"cluster_cycles\": 5}]}",
       "in.json:1:49: error: unknown kind \"pool\" (expected one of conv, conv1x1, eltwise, "
       "linear)"},
      {"{\"graph\": \"g\",\n \"layers\": [{\"name\": \"a\", \"kind\": \"conv\"}]}",
       "in.json:2:13: error: missing key \"cluster_cycles\""},
      {"{\"graph\": \"g\", \"layers\": []}",
       "in.json:1:26: error: \"layers\" must be a "
       "non-empty array"},
      {"{\"graph\": \"g\", \"layers\": [{\"name\": \"a\", \"kind\": \"conv\", "
       "\"cluster_cycles\": -4}]}",
       "in.json:1:75: error: \"cluster_cycles\" must not be negative"},
      {"{\"layers\": [}", "in.json:1:13: error: illegal flow end"},
  };
  for (const Case& c : cases) {
    ExploreInput in;
    std::string err;
    EXPECT_FALSE(parse_explore_json(c.text, "in.json", &in, &err)) << c.text;
    EXPECT_EQ(err, c.message) << c.text;
  }
}

TEST(PowerFit, ErrorOnEveryPaperPoint) {
  const FitResult r = fit_power_model(FitOptions());
  ASSERT_EQ(r.points.size(), paper_layers().size() + paper_operating_points().size());
  for (const FitPoint& p : r.points)
    std::printf("fit %-18s %-26s paper %6.1f mW model %7.2f mW error %+6.1f%%\n", p.label.c_str(),
                p.what.c_str(), p.paper_mw, p.model_mw, p.error_pct());
  // The two operating points are met closely; the per-layer activity model is coarser.
  for (size_t i = paper_layers().size(); i < r.points.size(); ++i)
    EXPECT_LT(std::fabs(r.points[i].error_pct()), 3.0) << r.points[i].label;
  EXPECT_LT(r.layer_rms_mw, 6.0);
  // Physical ranges.
  EXPECT_GT(r.params.eta, 0.6);
  EXPECT_LE(r.params.eta, 1.0);
  EXPECT_GE(r.params.beta, 1.5);
  // Deterministic.
  const FitResult again = fit_power_model(FitOptions());
  EXPECT_EQ(again.cost, r.cost);
  EXPECT_EQ(again.params.beta, r.params.beta);
}

TEST(FrameModel, TwoDomainFormula) {
  const std::vector<LayerFigures> layers = paper_layer_figures();
  const PowerParams p;
  for (const OperatingPoint op : {OperatingPoint{1.0, 50, 100}, OperatingPoint{1.2, 250, 150}}) {
    FrameEval f = evaluate_frame(layers, p, op);
    double t = 0, e = 0;
    for (const LayerFigures& l : layers) {
      const double tc = l.cluster_cycles / (op.f_cl_mhz * 1e6) + l.fc_cycles / (op.f_fc_mhz * 1e6);
      const double tl = l.l3_cycles / (op.f_fc_mhz / 2 * 1e6);
      t += tc + tl;
      e += (compute_power_mw(p, op, l.kind, mac_utilisation(l)) * tc +
            l3_wait_power_mw(p, op) * tl) /
           p.eta;
    }
    EXPECT_NEAR(f.frame_s, t, 1e-12);
    EXPECT_NEAR(f.fps, 1 / t, 1e-9);
    EXPECT_NEAR(f.energy_mj, e, 1e-9);
    EXPECT_NEAR(f.avg_power_mw * f.frame_s, f.energy_mj, 1e-9);
  }
  // At the paper's table point the frame is the table's sum plus the L3 column.
  FrameEval f = evaluate_frame(layers, p, {1.0, 50, 100});
  double ms = 0;
  for (const PaperLayer& l : paper_layers()) ms += l.time_ms + l.l3_ms;
  EXPECT_NEAR(f.frame_s * 1e3, ms, 1e-6);
}

TEST(OperatingPoints, Grid) {
  const std::vector<OperatingPoint> g = operating_grid(25);
  EXPECT_EQ(g.size(), 6u * 6u + 9u * 9u);
  for (const OperatingPoint& op : g) {
    EXPECT_GE(op.f_fc_mhz, 50);
    EXPECT_GE(op.f_cl_mhz, 50);
    EXPECT_LE(op.f_fc_mhz, op.vdd < 1.1 ? 175 : 250);
    EXPECT_LE(op.f_cl_mhz, op.vdd < 1.1 ? 175 : 250);
  }
}

TEST(OperatingPoints, ChoiceMeetsTheConstraintsAndMatchesTheGrid) {
  const PowerParams p = fit_power_model(FitOptions()).params;
  const std::vector<LayerFigures> layers = paper_layer_figures();
  const Constraints cases[] = {{0, 0}, {5, 0}, {10, 0}, {10, 100}, {15, 0}, {0, 40}, {12, 60}};
  for (const Constraints& c : cases) {
    const Choice ch = choose_operating_point(layers, p, c, 25);
    ASSERT_EQ(ch.feasible, ch.grid_feasible) << c.min_fps << " " << c.max_power_mw;
    if (!ch.feasible) continue;
    EXPECT_TRUE(satisfies(ch.chosen, c));
    EXPECT_TRUE(satisfies(ch.grid_best, c));
    // The relaxed optimum's neighbours contain the grid optimum, or are within 2% of it.
    EXPECT_LE(ch.chosen.energy_mj, ch.grid_best.energy_mj * 1.02)
        << c.min_fps << " fps, " << c.max_power_mw << " mW: " << ch.how;
    std::printf(
        "min %5.1f fps, max %5.1f mW -> %.1f V %3.0f/%3.0f MHz %.2f fps %.1f mW %.3f mJ "
        "(grid best %.3f mJ; %s)\n",
        c.min_fps, c.max_power_mw, ch.chosen.op.vdd, ch.chosen.op.f_fc_mhz, ch.chosen.op.f_cl_mhz,
        ch.chosen.fps, ch.chosen.avg_power_mw, ch.chosen.energy_mj, ch.grid_best.energy_mj,
        ch.how.c_str());
  }
  // Out of reach: 30 fps.
  const Choice none = choose_operating_point(layers, p, {30, 0}, 25);
  EXPECT_FALSE(none.feasible);
  EXPECT_FALSE(none.grid_feasible);
}

QuadrotorParams crazyflie() {
  QuadrotorParams q;
  std::string err;
  EXPECT_TRUE(parse_quadrotor_urdf(default_urdf(), "crazyflie2.urdf", &q, &err)) << err;
  return q;
}

TEST(Quadrotor, ReadsTheUrdf) {
  const QuadrotorParams q = crazyflie();
  EXPECT_NEAR(q.mass_kg, 0.032, 1e-9);  // 27 g Crazyflie + 5 g PULP-Shield
  EXPECT_EQ(q.rotors, 4);
  EXPECT_NEAR(q.arm_m, 0.046, 1e-4);
  EXPECT_NEAR(q.rotor_thrust_max_n, 0.1597, 1e-9);
  EXPECT_GT(q.iyy, 16.6e-6);
  // Foerster's thrust map at full PWM gives the joint limit, and its speed map the velocity.
  EXPECT_NEAR(q.rotor_speed(q.rotor_thrust_max_n), q.rotor_speed_max, 2.0);
}

TEST(Quadrotor, BadUrdf) {
  QuadrotorParams q;
  std::string err;
  EXPECT_FALSE(parse_quadrotor_urdf("<robot", "x.urdf", &q, &err));
  EXPECT_EQ(err, "x.urdf: error: not a valid URDF document (urdfdom could not parse it)");
  const std::string no_rotors =
      "<robot name=\"r\"><link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" "
      "ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link></robot>";
  EXPECT_FALSE(parse_quadrotor_urdf(no_rotors, "x.urdf", &q, &err));
  EXPECT_EQ(err, "x.urdf: error: expected at least 4 continuous rotor joints");
}

// The closed forms against the time-stepped simulation: within 10% in time and distance
// from 2 to 8 m/s (below 2 m/s the attitude manoeuvre dominates and the simulated
// tracking loop lags the ideal bang-bang profile by more than that).
TEST(Braking, ModelAgreesWithSimulation) {
  const QuadrotorParams q = crazyflie();
  for (double v : {2.0, 4.0, 6.0, 8.0}) {
    const BrakingResult a = brake_analytic(q, v);
    const BrakingSim s = brake_simulate(q, v);
    std::printf("v0 %.1f m/s: model %.3f s %.3f m, simulation %.3f s %.3f m (altitude %+.3f m)\n",
                v, a.time_s, a.distance_m, s.result.time_s, s.result.distance_m,
                s.result.altitude_change_m);
    EXPECT_NEAR(a.time_s, s.result.time_s, 0.10 * s.result.time_s) << v;
    EXPECT_NEAR(a.distance_m, s.result.distance_m, 0.10 * s.result.distance_m) << v;
    EXPECT_LT(std::fabs(s.result.altitude_change_m), 0.2) << v;
  }
  // Against the paper (400 ms, 0.7 m at 4 m/s): reported, and within 25%.
  const BrakingResult a = brake_analytic(q, kPaperBrakeSpeed);
  std::printf("paper 0.400 s 0.700 m; model %.3f s (%+.1f%%) %.3f m (%+.1f%%)\n", a.time_s,
              100 * (a.time_s / kPaperBrakeTime - 1), a.distance_m,
              100 * (a.distance_m / kPaperBrakeDistance - 1));
  EXPECT_NEAR(a.time_s, kPaperBrakeTime, 0.25 * kPaperBrakeTime);
  EXPECT_NEAR(a.distance_m, kPaperBrakeDistance, 0.25 * kPaperBrakeDistance);
}

TEST(ClosedLoop, FilterAndLatency) {
  FilterSpec f;
  EXPECT_EQ(frames_to_detect(f), 2);  // p1 = 0.7 is not above 0.7; p2 = 0.91 is
  f.c_obstacle = 0.8;
  EXPECT_EQ(frames_to_detect(f), 2);  // 0.56, 0.728
  f.c_obstacle = 0.75;
  EXPECT_EQ(frames_to_detect(f), 3);  // 0.525, 0.6825, 0.730
  f.c_obstacle = 0.7;
  EXPECT_EQ(frames_to_detect(f), 0);  // never above
  EXPECT_DOUBLE_EQ(detection_latency(10, 2), 0.3);
}

TEST(ClosedLoop, MinFpsAndSafeSpeedAreConsistent) {
  const QuadrotorParams q = crazyflie();
  const ClosedLoop loop = make_closed_loop(q, FilterSpec());
  const double f = loop.min_fps(4, 4);
  EXPECT_TRUE(loop.stops_in_time(4, f * 1.001, 4));
  EXPECT_FALSE(loop.stops_in_time(4, f * 0.999, 4));
  EXPECT_NEAR(loop.stop_distance(4, f), 4, 1e-9);
  for (double fps : {6.0, 10.0, 18.0}) {
    const double v = loop.max_safe_speed(fps, 4);
    EXPECT_NEAR(loop.stop_distance(v, fps), 4, 1e-6) << fps;
  }
  std::printf("min fps at 4 m/s, 4 m: %.2f; 5 Hz uses %.2f m, 10 Hz %.2f m\n", f,
              loop.stop_distance(4, 5), loop.stop_distance(4, 10));
  // The paper's verdict holds for a detection range between those two distances.
  EXPECT_TRUE(loop.stops_in_time(4, 10, 2.5));
  EXPECT_FALSE(loop.stops_in_time(4, 5, 2.5));
}

}  // namespace
}  // namespace at::explore
