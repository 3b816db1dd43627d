// report.json: the same numbers as report.html, for machines. Field names carry their unit.
#include "explore/report.h"
#include "json/json.h"

namespace at::explore {

namespace {

json::Value op_json(const OperatingPoint& op) {
  return {{"vdd_v", op.vdd}, {"f_fc_mhz", op.f_fc_mhz}, {"f_cl_mhz", op.f_cl_mhz}};
}

json::Value frame_json(const FrameEval& f) {
  return {{"op", op_json(f.op)},
          {"frame_ms", f.frame_s * 1e3},
          {"fps", f.fps},
          {"avg_power_mw", f.avg_power_mw},
          {"peak_power_mw", f.peak_power_mw},
          {"energy_mj", f.energy_mj}};
}

json::Value fit_json(const FitResult& f) {
  json::Value params = json::Value::array(), points = json::Value::array();
  for (const NamedValue& v : describe_params(f.params))
    params.push_back({{"name", v.name}, {"value", v.value}, {"unit", v.unit}, {"fixed", v.fixed}});
  for (const FitPoint& p : f.points)
    points.push_back({{"label", p.label},
                      {"what", p.what},
                      {"paper_mw", p.paper_mw},
                      {"model_mw", p.model_mw},
                      {"error_pct", p.error_pct()}});
  return {{"algorithm", f.algorithm}, {"evaluations", f.evaluations},
          {"cost", f.cost},           {"layer_rms_mw", f.layer_rms_mw},
          {"params", params},         {"points", points}};
}

json::Value brake_json(const BrakingResult& b, const BrakingSim& s) {
  return {{"speed_mps", b.v0},
          {"time_s", b.time_s},
          {"distance_m", b.distance_m},
          {"attitude_time_s", b.attitude_time_s},
          {"cruise_pitch_deg", b.cruise_pitch_deg},
          {"brake_pitch_deg", b.brake_pitch_deg},
          {"decel_mps2", b.decel_mps2},
          {"drag_per_s", b.drag_per_s},
          {"alpha_max_radps2", b.alpha_max},
          {"sim_time_s", s.result.time_s},
          {"sim_distance_m", s.result.distance_m},
          {"sim_altitude_change_m", s.result.altitude_change_m},
          {"sim_step_s", s.dt}};
}

json::Value layer_json(const LayerFigures& l) {
  json::Value j = {{"name", l.name},
                   {"kind", layer_kind_name(l.kind)},
                   {"dtype", l.dtype},
                   {"macs", l.macs},
                   {"cluster_cycles", l.cluster_cycles}};
  if (l.predicted_cycles >= 0) {
    j["predicted_cycles"] = l.predicted_cycles;
    j["cost_model_error_pct"] = l.cluster_cycles > 0
                                    ? 100.0 * (l.predicted_cycles - l.cluster_cycles) /
                                          static_cast<double>(l.cluster_cycles)
                                    : 0.0;
  }
  j["fc_cycles"] = l.fc_cycles;
  j["l3_bytes"] = l.l3_bytes;
  j["l3_cycles"] = l.l3_cycles;
  j["l3_clock_mhz"] = l.l3_clock_mhz;
  j["dma_stall_cycles"] = l.dma_stall_cycles;
  j["peak_mac_per_cycle"] = cluster_peak_mac_per_cycle(l.dtype);
  j["mac_utilisation"] = mac_utilisation(l);
  if (!l.tiling.empty()) j["tiling"] = l.tiling;
  for (const TilingCandidate& c : l.candidates) {
    json::Value& cj = j["candidates"].emplace_back();
    cj = {{"scheme", c.scheme},
          {"tiles", c.tiles},
          {"l1_bytes", c.l1_bytes},
          {"predicted_cycles", c.predicted_cycles}};
    if (c.chosen) cj["emulated_cycles"] = l.cluster_cycles;
    cj["chosen"] = c.chosen;
  }
  return j;
}

json::Value paper_point_json(const PaperPointCompare& c) {
  return {{"label", c.paper.label},
          {"op", op_json({c.paper.vdd, c.paper.f_fc_mhz, c.paper.f_cl_mhz})},
          {"paper_fps", c.paper.fps},
          {"model_fps", c.model.fps},
          {"fps_error_pct", c.fps_error_pct()},
          {"paper_power_mw", c.paper.power_mw},
          {"model_power_mw", c.model.avg_power_mw},
          {"power_error_pct", c.power_error_pct()},
          {"model_energy_mj", c.model.energy_mj},
          {"paper_energy_mj", c.paper.power_mw / c.paper.fps}};
}

json::Value choice_json(const Report& r) {
  json::Value j = {{"feasible", r.choice.feasible}, {"how", r.choice.how}};
  if (r.choice.feasible) {
    j["chosen"] = frame_json(r.choice.chosen);
    j["max_safe_speed_mps"] = r.chosen_max_safe_speed;
  }
  json::Value& relaxed = j["relaxed"] = json::Value::array();
  for (const RelaxedPoint& p : r.choice.relaxed)
    relaxed.push_back({{"vdd_v", p.vdd},
                       {"feasible", p.feasible},
                       {"f_fc_mhz", p.op.f_fc_mhz},
                       {"f_cl_mhz", p.op.f_cl_mhz},
                       {"energy_mj", p.energy_mj},
                       {"evaluations", p.evaluations}});
  if (r.choice.grid_feasible) j["grid_best"] = frame_json(r.choice.grid_best);
  return j;
}

json::Value closed_loop_json(const Report& r) {
  const QuadrotorParams& d = r.drone;
  json::Value j;
  j["drone"] = {{"name", d.name},
                {"mass_kg", d.mass_kg},
                {"iyy_kgm2", d.iyy},
                {"arm_m", d.arm_m},
                {"rotors", d.rotors},
                {"rotor_thrust_max_n", d.rotor_thrust_max_n},
                {"thrust_to_weight", d.rotors * d.rotor_thrust_max_n / (d.mass_kg * kGravity)},
                {"motor_time_constant_s", d.motor_tau_s},
                {"attitude_margin", d.attitude_margin}};
  j["filter"] = {{"alpha", r.filter.alpha},
                 {"threshold", r.filter.threshold},
                 {"c_obstacle", r.filter.c_obstacle},
                 {"frames_to_detect", r.detect_frames},
                 {"latency_model", "worst case (N + 1) / fps"}};
  j["braking"] = brake_json(r.brake, r.brake_sim);
  j["braking_paper_speed"] = brake_json(r.brake_paper, r.brake_paper_sim);
  j["paper_brake_time_s"] = kPaperBrakeTime;
  j["paper_brake_distance_m"] = kPaperBrakeDistance;
  j["brake_time_error_pct"] = 100 * (r.brake_paper.time_s - kPaperBrakeTime) / kPaperBrakeTime;
  j["brake_distance_error_pct"] =
      100 * (r.brake_paper.distance_m - kPaperBrakeDistance) / kPaperBrakeDistance;
  j["sim_tolerance"] = r.sim_tolerance;
  j["min_fps"] = r.min_fps;
  json::Value& rates = j["paper_rates"] = json::Value::array();
  for (const RateCheck& c : r.paper_rates)
    rates.push_back({{"fps", c.fps}, {"stop_distance_m", c.stop_distance_m}, {"stops", c.stops}});
  j["paper_verdict_range_lo_m"] = r.paper_range_lo;
  j["paper_verdict_range_hi_m"] = r.paper_range_hi;
  return j;
}

json::Value l2_plan_json(const L2Plan& p) {
  json::Value stacks = json::Value::array();
  for (const L2Plan::Stack& s : p.stacks)
    stacks.push_back({{"name", s.name}, {"peak_bytes", s.peak_bytes}});
  return {{"strategy", p.strategy}, {"stacks", stacks}, {"buffers", p.buffers.size()}};
}

}  // namespace

std::string report_json(const Report& r) {
  json::Value j;
  j["graph"] = r.input.graph_name;
  j["source"] = r.input.source;
  j["dtype"] = network_dtype(r.input.layers);
  j["options"] = {{"min_fps", r.options.min_fps},
                  {"min_fps_from_closed_loop", r.options.min_fps_from_closed_loop},
                  {"max_power_mw", r.options.max_power_mw},
                  {"speed_mps", r.options.speed_mps},
                  {"free_distance_m", r.options.free_distance_m},
                  {"detect_range_m", r.range_m},
                  {"freq_step_mhz", r.options.freq_step_mhz}};
  j["frame_model"] =
      "frame_s = sum(cluster_cycles / f_cl + fc_cycles / f_fc + l3_cycles / f_l3), f_l3 = "
      "l3_clock_mhz if > 0 else f_fc / 2; "
      "fps = 1 / frame_s; energy_mj = sum(P_in * t); avg_power_mw = energy_mj / frame_s";
  json::Value& layers = j["layers"] = json::Value::array();
  for (const LayerFigures& l : r.input.layers) layers.push_back(layer_json(l));
  j["power_fit"] = fit_json(r.fit);
  j["power_fit_beta2"] = fit_json(r.fit_beta2);
  json::Value& paper = j["paper_operating_points"] = json::Value::array();
  for (const PaperPointCompare& c : r.paper_points) paper.push_back(paper_point_json(c));
  json::Value& grid = j["operating_points"] = json::Value::array();
  for (const GridPoint& g : r.grid) {
    json::Value& p = grid.emplace_back(frame_json(g.eval));
    p["max_safe_speed_mps"] = g.max_safe_speed;
  }
  j["choice"] = choice_json(r);
  j["closed_loop"] = closed_loop_json(r);
  if (r.input.has_l2_plan) j["l2_plan"] = l2_plan_json(r.input.l2_plan);
  j["charts"] = r.chart_ids;
  // Seven significant digits: more than any figure of the report is worth, and few enough
  // that the file does not change with the last bits of a double.
  return json::dump(j, 7);
}

}  // namespace at::explore
