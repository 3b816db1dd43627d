// report.json: the same numbers as report.html, for machines. Field names carry their unit.
#include "explore/json_writer.h"
#include "explore/report.h"

namespace at {
namespace explore {

namespace {

void Op(JsonWriter& w, const char* key, const OperatingPoint& op) {
  w.BeginObject(key);
  w.Num("vdd_v", op.vdd);
  w.Num("f_fc_mhz", op.f_fc_mhz);
  w.Num("f_cl_mhz", op.f_cl_mhz);
  w.EndObject();
}

void Frame(JsonWriter& w, const char* key, const FrameEval& f) {
  w.BeginObject(key);
  Op(w, "op", f.op);
  w.Num("frame_ms", f.frame_s * 1e3);
  w.Num("fps", f.fps);
  w.Num("avg_power_mw", f.avg_power_mw);
  w.Num("peak_power_mw", f.peak_power_mw);
  w.Num("energy_mj", f.energy_mj);
  w.EndObject();
}

void Fit(JsonWriter& w, const char* key, const FitResult& f) {
  w.BeginObject(key);
  w.Str("algorithm", f.algorithm);
  w.Int("evaluations", f.evaluations);
  w.Num("cost", f.cost);
  w.Num("layer_rms_mw", f.layer_rms_mw);
  w.BeginArray("params");
  for (const NamedValue& v : DescribeParams(f.params)) {
    w.BeginObject();
    w.Str("name", v.name);
    w.Num("value", v.value);
    w.Str("unit", v.unit);
    w.Bool("fixed", v.fixed);
    w.EndObject();
  }
  w.EndArray();
  w.BeginArray("points");
  for (const FitPoint& p : f.points) {
    w.BeginObject();
    w.Str("label", p.label);
    w.Str("what", p.what);
    w.Num("paper_mw", p.paper_mw);
    w.Num("model_mw", p.model_mw);
    w.Num("error_pct", p.error_pct());
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
}

void Brake(JsonWriter& w, const char* key, const BrakingResult& b, const BrakingSim& s) {
  w.BeginObject(key);
  w.Num("speed_mps", b.v0);
  w.Num("time_s", b.time_s);
  w.Num("distance_m", b.distance_m);
  w.Num("attitude_time_s", b.attitude_time_s);
  w.Num("cruise_pitch_deg", b.cruise_pitch_deg);
  w.Num("brake_pitch_deg", b.brake_pitch_deg);
  w.Num("decel_mps2", b.decel_mps2);
  w.Num("drag_per_s", b.drag_per_s);
  w.Num("alpha_max_radps2", b.alpha_max);
  w.Num("sim_time_s", s.result.time_s);
  w.Num("sim_distance_m", s.result.distance_m);
  w.Num("sim_altitude_change_m", s.result.altitude_change_m);
  w.Num("sim_step_s", s.dt);
  w.EndObject();
}

}  // namespace

std::string ReportJson(const Report& r) {
  JsonWriter w;
  w.BeginObject();
  w.Str("graph", r.input.graph_name);
  w.Str("source", r.input.source);
  w.BeginObject("options");
  w.Num("min_fps", r.options.min_fps);
  w.Bool("min_fps_from_closed_loop", r.options.min_fps_from_closed_loop);
  w.Num("max_power_mw", r.options.max_power_mw);
  w.Num("speed_mps", r.options.speed_mps);
  w.Num("free_distance_m", r.options.free_distance_m);
  w.Num("detect_range_m", r.range_m);
  w.Num("freq_step_mhz", r.options.freq_step_mhz);
  w.EndObject();
  w.Str("frame_model",
        "frame_s = sum(cluster_cycles / f_cl + fc_cycles / f_fc + l3_cycles / f_l3), f_l3 = "
        "l3_clock_mhz if > 0 else f_fc / 2; "
        "fps = 1 / frame_s; energy_mj = sum(P_in * t); avg_power_mw = energy_mj / frame_s");

  w.BeginArray("layers");
  for (size_t i = 0; i < r.input.layers.size(); ++i) {
    const LayerFigures& l = r.input.layers[i];
    w.BeginObject();
    w.Str("name", l.name);
    w.Str("kind", LayerKindName(l.kind));
    w.Int("macs", l.macs);
    w.Int("cluster_cycles", l.cluster_cycles);
    if (l.predicted_cycles >= 0) {
      w.Int("predicted_cycles", l.predicted_cycles);
      w.Num("cost_model_error_pct", l.cluster_cycles > 0
                                        ? 100.0 * (l.predicted_cycles - l.cluster_cycles) /
                                              static_cast<double>(l.cluster_cycles)
                                        : 0.0);
    }
    w.Int("fc_cycles", l.fc_cycles);
    w.Int("l3_bytes", l.l3_bytes);
    w.Int("l3_cycles", l.l3_cycles);
    w.Num("l3_clock_mhz", l.l3_clock_mhz);
    w.Int("dma_stall_cycles", l.dma_stall_cycles);
    w.Num("mac_utilisation", MacUtilisation(l));
    if (!l.tiling.empty()) w.Str("tiling", l.tiling);
    if (!l.candidates.empty()) {
      w.BeginArray("candidates");
      for (const TilingCandidate& c : l.candidates) {
        w.BeginObject();
        w.Str("scheme", c.scheme);
        w.Str("tiles", c.tiles);
        w.Int("l1_bytes", c.l1_bytes);
        w.Int("predicted_cycles", c.predicted_cycles);
        if (c.chosen) w.Int("emulated_cycles", l.cluster_cycles);
        w.Bool("chosen", c.chosen);
        w.EndObject();
      }
      w.EndArray();
    }
    w.EndObject();
  }
  w.EndArray();

  Fit(w, "power_fit", r.fit);
  Fit(w, "power_fit_beta2", r.fit_beta2);

  w.BeginArray("paper_operating_points");
  for (const PaperPointCompare& c : r.paper_points) {
    w.BeginObject();
    w.Str("label", c.paper.label);
    Op(w, "op", {c.paper.vdd, c.paper.f_fc_mhz, c.paper.f_cl_mhz});
    w.Num("paper_fps", c.paper.fps);
    w.Num("model_fps", c.model.fps);
    w.Num("fps_error_pct", c.fps_error_pct());
    w.Num("paper_power_mw", c.paper.power_mw);
    w.Num("model_power_mw", c.model.avg_power_mw);
    w.Num("power_error_pct", c.power_error_pct());
    w.Num("model_energy_mj", c.model.energy_mj);
    w.Num("paper_energy_mj", c.paper.power_mw / c.paper.fps);
    w.EndObject();
  }
  w.EndArray();

  w.BeginArray("operating_points");
  for (const GridPoint& g : r.grid) {
    w.BeginObject();
    Op(w, "op", g.eval.op);
    w.Num("frame_ms", g.eval.frame_s * 1e3);
    w.Num("fps", g.eval.fps);
    w.Num("avg_power_mw", g.eval.avg_power_mw);
    w.Num("peak_power_mw", g.eval.peak_power_mw);
    w.Num("energy_mj", g.eval.energy_mj);
    w.Num("max_safe_speed_mps", g.max_safe_speed);
    w.EndObject();
  }
  w.EndArray();

  w.BeginObject("choice");
  w.Bool("feasible", r.choice.feasible);
  w.Str("how", r.choice.how);
  if (r.choice.feasible) {
    Frame(w, "chosen", r.choice.chosen);
    w.Num("max_safe_speed_mps", r.chosen_max_safe_speed);
  }
  w.BeginArray("relaxed");
  for (const RelaxedPoint& p : r.choice.relaxed) {
    w.BeginObject();
    w.Num("vdd_v", p.vdd);
    w.Bool("feasible", p.feasible);
    w.Num("f_fc_mhz", p.op.f_fc_mhz);
    w.Num("f_cl_mhz", p.op.f_cl_mhz);
    w.Num("energy_mj", p.energy_mj);
    w.Int("evaluations", p.evaluations);
    w.EndObject();
  }
  w.EndArray();
  if (r.choice.grid_feasible) Frame(w, "grid_best", r.choice.grid_best);
  w.EndObject();

  w.BeginObject("closed_loop");
  w.BeginObject("drone");
  w.Str("name", r.drone.name);
  w.Num("mass_kg", r.drone.mass_kg);
  w.Num("iyy_kgm2", r.drone.iyy);
  w.Num("arm_m", r.drone.arm_m);
  w.Int("rotors", r.drone.rotors);
  w.Num("rotor_thrust_max_n", r.drone.rotor_thrust_max_n);
  w.Num("thrust_to_weight",
        r.drone.rotors * r.drone.rotor_thrust_max_n / (r.drone.mass_kg * kGravity));
  w.Num("motor_time_constant_s", r.drone.motor_tau_s);
  w.Num("attitude_margin", r.drone.attitude_margin);
  w.EndObject();
  w.BeginObject("filter");
  w.Num("alpha", r.filter.alpha);
  w.Num("threshold", r.filter.threshold);
  w.Num("c_obstacle", r.filter.c_obstacle);
  w.Int("frames_to_detect", r.detect_frames);
  w.Str("latency_model", "worst case (N + 1) / fps");
  w.EndObject();
  Brake(w, "braking", r.brake, r.brake_sim);
  Brake(w, "braking_paper_speed", r.brake_paper, r.brake_paper_sim);
  w.Num("paper_brake_time_s", kPaperBrakeTime);
  w.Num("paper_brake_distance_m", kPaperBrakeDistance);
  w.Num("brake_time_error_pct", 100 * (r.brake_paper.time_s - kPaperBrakeTime) / kPaperBrakeTime);
  w.Num("brake_distance_error_pct",
        100 * (r.brake_paper.distance_m - kPaperBrakeDistance) / kPaperBrakeDistance);
  w.Num("sim_tolerance", r.sim_tolerance);
  w.Num("min_fps", r.min_fps);
  w.BeginArray("paper_rates");
  for (const RateCheck& c : r.paper_rates) {
    w.BeginObject();
    w.Num("fps", c.fps);
    w.Num("stop_distance_m", c.stop_distance_m);
    w.Bool("stops", c.stops);
    w.EndObject();
  }
  w.EndArray();
  w.Num("paper_verdict_range_lo_m", r.paper_range_lo);
  w.Num("paper_verdict_range_hi_m", r.paper_range_hi);
  w.EndObject();

  if (r.input.has_l2_plan) {
    w.BeginObject("l2_plan");
    w.Str("strategy", r.input.l2_plan.strategy);
    w.BeginArray("stacks");
    for (const L2Plan::Stack& s : r.input.l2_plan.stacks) {
      w.BeginObject();
      w.Str("name", s.name);
      w.Int("peak_bytes", s.peak_bytes);
      w.EndObject();
    }
    w.EndArray();
    w.Int("buffers", static_cast<int64_t>(r.input.l2_plan.buffers.size()));
    w.EndObject();
  }
  w.BeginArray("charts");
  for (const std::string& id : r.chart_ids) w.Str(id);
  w.EndArray();
  w.EndObject();
  return w.Take();
}

}  // namespace explore
}  // namespace at
