// report.html: one self-contained page (inline CSS and SVG, no script, no network).
#include <algorithm>
#include <cmath>
#include <map>

#include "explore/report.h"
#include "explore/svg.h"

namespace at::explore {

namespace {

using Pts = std::vector<std::pair<double, double>>;

std::string pct(double v) {
  return (v >= 0 ? "+" : "") + fixed(v, 1) + "%";
}

std::string op_text(const OperatingPoint& op) {
  return fixed(op.vdd, 1) + " V, FC " + fixed(op.f_fc_mhz, 0) + " MHz, CL " +
         fixed(op.f_cl_mhz, 0) + " MHz";
}

std::string cell(const std::string& s, bool num = true) {
  return std::string(num ? "<td class=\"n\">" : "<td>") + s + "</td>";
}

// A: energy per frame over (FC, cluster) frequency, one panel per VDD.
std::string heat_map(const Report& r) {
  std::map<double, std::vector<const GridPoint*>> by_v;
  double e_lo = 1e300, e_hi = 0;
  for (const GridPoint& g : r.grid) {
    by_v[g.eval.op.vdd].push_back(&g);
    e_lo = std::min(e_lo, g.eval.energy_mj);
    e_hi = std::max(e_hi, g.eval.energy_mj);
  }
  const int cell = 40, panel_gap = 90, left = 70, top = 40;
  int width = left + 20, height = 0;
  for (const auto& kv : by_v) {
    const int n = static_cast<int>(std::lround(std::sqrt(kv.second.size())));
    width += n * cell + panel_gap;
    height = std::max(height, top + n * cell + 60);
  }
  Svg svg("chart-energy-heatmap", width, height + 30,
          "Energy per frame (mJ) over FC and cluster "
          "frequency, per VDD");
  int x0 = left;
  for (const auto& kv : by_v) {
    std::vector<double> fcs, cls;
    for (const GridPoint* g : kv.second) {
      if (std::find(fcs.begin(), fcs.end(), g->eval.op.f_fc_mhz) == fcs.end())
        fcs.push_back(g->eval.op.f_fc_mhz);
      if (std::find(cls.begin(), cls.end(), g->eval.op.f_cl_mhz) == cls.end())
        cls.push_back(g->eval.op.f_cl_mhz);
    }
    const int n_fc = static_cast<int>(fcs.size()), n_cl = static_cast<int>(cls.size());
    svg.text(x0 + n_cl * cell / 2.0, top - 22, "VDD " + fixed(kv.first, 1) + " V", 12, "middle");
    for (const GridPoint* g : kv.second) {
      const int i =
          static_cast<int>(std::find(cls.begin(), cls.end(), g->eval.op.f_cl_mhz) - cls.begin());
      const int j =
          static_cast<int>(std::find(fcs.begin(), fcs.end(), g->eval.op.f_fc_mhz) - fcs.begin());
      const double t = (g->eval.energy_mj - e_lo) / std::max(1e-12, e_hi - e_lo);
      const double x = x0 + i * cell, y = top + (n_fc - 1 - j) * cell;
      const bool chosen = r.choice.feasible && r.choice.chosen.op.vdd == g->eval.op.vdd &&
                          r.choice.chosen.op.f_fc_mhz == g->eval.op.f_fc_mhz &&
                          r.choice.chosen.op.f_cl_mhz == g->eval.op.f_cl_mhz;
      svg.rect(x, y, cell - 1, cell - 1, ramp_color(t),
               op_text(g->eval.op) + ": " + fixed(g->eval.energy_mj, 2) + " mJ/frame, " +
                   fixed(g->eval.fps, 1) + " fps",
               chosen ? "#e6194b" : "none");
      svg.text(x + cell / 2.0, y + cell / 2.0 + 4, fixed(g->eval.energy_mj, 1), 10, "middle",
               t > 0.6 ? "#222" : "#fff");
    }
    for (int i = 0; i < n_cl; ++i)
      svg.text(x0 + i * cell + cell / 2.0, top + n_fc * cell + 14, fixed(cls[i], 0), 10, "middle");
    for (int j = 0; j < n_fc; ++j)
      svg.text(x0 - 4, top + (n_fc - 1 - j) * cell + cell / 2.0 + 4, fixed(fcs[j], 0), 10, "end");
    svg.text(x0 + n_cl * cell / 2.0, top + n_fc * cell + 32, "cluster MHz", 11, "middle");
    svg.text(x0 - 40, top + n_fc * cell / 2.0, "FC MHz", 11, "middle", "#222", -90);
    x0 += n_cl * cell + panel_gap;
  }
  svg.text(left, height + 20,
           "colour: " + fixed(e_lo, 2) + " mJ (dark) to " + fixed(e_hi, 2) +
               " mJ (yellow); red frame: the chosen point",
           10);
  return svg.finish();
}

// B1: frame rate of every configuration, coloured by power.
std::string fps_chart(const Report& r) {
  const int n = static_cast<int>(r.grid.size());
  const double bw = 7, left = 60, top = 20, h = 220;
  const int width = static_cast<int>(left + n * bw + 30);
  double fps_hi = 0, p_lo = 1e300, p_hi = 0;
  for (const GridPoint& g : r.grid) {
    fps_hi = std::max(fps_hi, g.eval.fps);
    p_lo = std::min(p_lo, g.eval.avg_power_mw);
    p_hi = std::max(p_hi, g.eval.avg_power_mw);
  }
  Svg svg("chart-fps", width, static_cast<int>(top + h + 70),
          "Frame rate per configuration, coloured by average power");
  Scale y{0, fps_hi * 1.1, top + h, top};
  Scale x{0, static_cast<double>(n), left, left + n * bw};
  svg.axes({0, 1, left, left + n * bw}, y, "", "frames per second", false);
  double prev_v = -1, prev_fc = -1;
  for (int i = 0; i < n; ++i) {
    const FrameEval& f = r.grid[i].eval;
    const double t = (f.avg_power_mw - p_lo) / std::max(1e-12, p_hi - p_lo);
    svg.rect(x(i) + 0.5, y(f.fps), bw - 1, y(0) - y(f.fps), ramp_color(t),
             op_text(f.op) + ": " + fixed(f.fps, 2) + " fps, " + fixed(f.avg_power_mw, 1) + " mW");
    // A group per (VDD, FC), the cluster frequency rising within it.
    if (f.op.vdd != prev_v || f.op.f_fc_mhz != prev_fc) {
      svg.line(x(i), top + h, x(i), top + h + 16, "#888");
      svg.text(x(i) + 2, top + h + 12, fixed(f.op.f_fc_mhz, 0), 9);
      prev_fc = f.op.f_fc_mhz;
    }
    if (f.op.vdd != prev_v) {
      svg.text(x(i), top + h + 30, "VDD " + fixed(f.op.vdd, 1) + " V", 10);
      prev_v = f.op.vdd;
    }
  }
  if (r.options.min_fps > 0) {
    svg.line(left, y(r.options.min_fps), left + n * bw, y(r.options.min_fps), "#e6194b", 1, true);
    svg.text(left + n * bw, y(r.options.min_fps) - 4, "required " + fixed(r.options.min_fps, 1), 10,
             "end", "#e6194b");
  }
  svg.text(left, top + h + 46,
           "groups: FC MHz; within a group the cluster clock rises from 50 MHz in steps. "
           "Colour: " +
               fixed(p_lo, 0) + " mW (dark) to " + fixed(p_hi, 0) + " mW (yellow)",
           10);
  return svg.finish();
}

// B2: power against time per frame, iso-energy lines P = E / t.
std::string power_time_chart(const Report& r) {
  const double left = 70, top = 20, w = 620, h = 340;
  double t_hi = 0, p_hi = 0;
  for (const GridPoint& g : r.grid) {
    t_hi = std::max(t_hi, g.eval.frame_s * 1e3);
    p_hi = std::max(p_hi, g.eval.avg_power_mw);
  }
  for (const PaperPointCompare& c : r.paper_points) {
    t_hi = std::max(t_hi, 1e3 / c.paper.fps);
    p_hi = std::max(p_hi, c.paper.power_mw);
  }
  Svg svg("chart-power-time", static_cast<int>(left + w + 150), static_cast<int>(top + h + 50),
          "Average power against time per frame, with iso-energy lines (mJ/frame)");
  Scale x{0, t_hi * 1.08, left, left + w}, y{0, p_hi * 1.1, top + h, top};
  svg.axes(x, y, "time per frame (ms)", "average power (mW)");
  double e_hi = 0;
  for (const GridPoint& g : r.grid) e_hi = std::max(e_hi, g.eval.energy_mj);
  for (double e : nice_ticks(0, e_hi * 1.2, 6)) {
    if (e <= 0) continue;
    Pts pts;
    for (int i = 0; i <= 60; ++i) {
      const double t_ms = x.d1 * (0.02 + 0.98 * i / 60.0);
      const double p_mw = e / (t_ms * 1e-3);
      if (p_mw <= y.d1) pts.push_back({x(t_ms), y(p_mw)});
    }
    if (pts.size() < 2) continue;
    svg.polyline(pts, "#9a9a9a", 1, true);
    svg.text(pts.back().first + 3, pts.back().second - 3, fixed(e, 1) + " mJ", 9, "start", "#777");
  }
  for (const GridPoint& g : r.grid) {
    const FrameEval& f = g.eval;
    svg.circle(x(f.frame_s * 1e3), y(f.avg_power_mw), 3.5, f.op.vdd < 1.1 ? "#3b528b" : "#f58231",
               op_text(f.op) + ": " + fixed(f.frame_s * 1e3, 1) + " ms, " +
                   fixed(f.avg_power_mw, 1) + " mW, " + fixed(f.energy_mj, 2) + " mJ");
  }
  for (const PaperPointCompare& c : r.paper_points) {
    const double px = x(1e3 / c.paper.fps), py = y(c.paper.power_mw);
    svg.line(px - 6, py - 6, px + 6, py + 6, "#000", 2);
    svg.line(px - 6, py + 6, px + 6, py - 6, "#000", 2);
    svg.text(px + 8, py - 6, std::string("paper: ") + c.paper.label, 10);
  }
  if (r.choice.feasible) {
    const FrameEval& f = r.choice.chosen;
    svg.circle(x(f.frame_s * 1e3), y(f.avg_power_mw), 7, "none", "chosen", "#e6194b");
  }
  svg.legend(left + w + 20, top + 20, {{"1.0 V", "#3b528b"}, {"1.2 V", "#f58231"}});
  svg.text(left + w + 20, top + 60, "x: paper", 10);
  svg.text(left + w + 20, top + 76, "red ring: chosen", 10);
  return svg.finish();
}

// Per-layer power at the calibration point: paper against model.
std::string layer_power_chart(const Report& r) {
  std::vector<const FitPoint*> layers;
  for (const FitPoint& p : r.fit.points)
    if (p.what[0] == 'l') layers.push_back(&p);
  const double left = 60, top = 20, h = 220, gw = 34;
  const int n = static_cast<int>(layers.size());
  Svg svg("chart-layer-power", static_cast<int>(left + n * gw + 120),
          static_cast<int>(top + h + 90),
          "Per-layer power at 1.0 V, FC 50 MHz, cluster 100 MHz: paper and fitted model");
  double hi = 0;
  for (const FitPoint* p : layers) hi = std::max({hi, p->paper_mw, p->model_mw});
  Scale y{0, hi * 1.1, top + h, top};
  svg.axes({0, 1, left, left + n * gw}, y, "", "mW (after DC/DC)", false);
  for (int i = 0; i < n; ++i) {
    const double x = left + i * gw + 3;
    svg.rect(x, y(layers[i]->paper_mw), 13, y(0) - y(layers[i]->paper_mw), "#3b528b",
             layers[i]->label + ": paper " + fixed(layers[i]->paper_mw, 1) + " mW");
    svg.rect(x + 14, y(layers[i]->model_mw), 13, y(0) - y(layers[i]->model_mw), "#5ec962",
             layers[i]->label + ": model " + fixed(layers[i]->model_mw, 1) + " mW");
    svg.text(x + 14, top + h + 10, layers[i]->label, 9, "end", "#222", -50);
  }
  svg.legend(left + n * gw + 15, top + 20, {{"paper", "#3b528b"}, {"model", "#5ec962"}});
  return svg.finish();
}

// Per-layer cycles: emulated and predicted.
std::string layer_cycles_chart(const Report& r) {
  const auto& ls = r.input.layers;
  const double left = 70, top = 20, h = 220, gw = 34;
  const int n = static_cast<int>(ls.size());
  Svg svg("chart-layer-cycles", static_cast<int>(left + n * gw + 140),
          static_cast<int>(top + h + 90), "Cluster cycles per layer: emulated and predicted");
  double hi = 0;
  for (const LayerFigures& l : ls)
    hi = std::max(
        {hi, static_cast<double>(l.cluster_cycles), static_cast<double>(l.predicted_cycles)});
  Scale y{0, hi * 1.1 / 1e6, top + h, top};
  svg.axes({0, 1, left, left + n * gw}, y, "", "Mcycles", false);
  for (int i = 0; i < n; ++i) {
    const double x = left + i * gw + 3;
    const double e = ls[i].cluster_cycles / 1e6;
    svg.rect(x, y(e), 13, y(0) - y(e), "#3b528b",
             ls[i].name + ": emulated " + std::to_string(ls[i].cluster_cycles));
    if (ls[i].predicted_cycles >= 0) {
      const double p = ls[i].predicted_cycles / 1e6;
      svg.rect(x + 14, y(p), 13, y(0) - y(p), "#f58231",
               ls[i].name + ": predicted " + std::to_string(ls[i].predicted_cycles));
    }
    svg.text(x + 14, top + h + 10, ls[i].name, 9, "end", "#222", -50);
  }
  svg.legend(left + n * gw + 15, top + 20,
             {{"emulated / measured", "#3b528b"}, {"predicted (cost model)", "#f58231"}});
  return svg.finish();
}

std::string braking_chart(const Report& r) {
  const BrakingSim& s = r.brake_paper_sim;
  const double left = 60, top = 20, w = 520, h = 260;
  const double t_hi = std::max({s.result.time_s, r.brake_paper.time_s, kPaperBrakeTime}) * 1.15;
  Svg svg("chart-braking", static_cast<int>(left + w + 190), static_cast<int>(top + h + 50),
          "Braking from 4 m/s: simulated speed and distance, model and paper stop points");
  Scale x{0, t_hi, left, left + w}, y{0, kPaperBrakeSpeed * 1.1, top + h, top};
  svg.axes(x, y, "time since the stop command (s)", "speed (m/s) / distance (m)");
  Pts v, d;
  for (const SimSample& p : s.trace) {
    v.push_back({x(p.t), y(p.v)});
    d.push_back({x(p.t), y(p.x)});
  }
  svg.polyline(v, "#3b528b", 2);
  svg.polyline(d, "#21918c", 2, true);
  svg.circle(x(r.brake_paper.time_s), y(r.brake_paper.distance_m), 5, "#f58231",
             "model: " + fixed(r.brake_paper.time_s, 3) + " s, " +
                 fixed(r.brake_paper.distance_m, 3) + " m");
  svg.circle(x(kPaperBrakeTime), y(kPaperBrakeDistance), 5, "#000", "paper: 0.400 s, 0.70 m");
  svg.legend(left + w + 20, top + 20,
             {{"speed (simulation)", "#3b528b"},
              {"distance (simulation)", "#21918c"},
              {"stop point (model)", "#f58231"},
              {"stop point (paper)", "#000"}});
  return svg.finish();
}

// Highest safe speed against frame rate, with the operating points on it.
std::string safe_speed_chart(const Report& r) {
  const ClosedLoop loop = make_closed_loop(r.drone, r.filter);
  const double left = 60, top = 20, w = 520, h = 260;
  double f_hi = 1;
  for (const GridPoint& g : r.grid) f_hi = std::max(f_hi, g.eval.fps);
  f_hi = std::max(f_hi * 1.1, 22.0);
  Pts curve;
  double v_hi = 0;
  std::vector<std::pair<double, double>> raw;
  for (int i = 1; i <= 80; ++i) {
    const double f = f_hi * i / 80.0;
    const double v = loop.max_safe_speed(f, r.range_m);
    raw.push_back({f, v});
    v_hi = std::max(v_hi, v);
  }
  Svg svg(
      "chart-safe-speed", static_cast<int>(left + w + 200), static_cast<int>(top + h + 50),
      "Highest speed that still stops within " + fixed(r.range_m, 1) + " m, against frame rate");
  Scale x{0, f_hi, left, left + w}, y{0, v_hi * 1.1, top + h, top};
  svg.axes(x, y, "frames per second", "highest safe speed (m/s)");
  for (const auto& p : raw) curve.push_back({x(p.first), y(p.second)});
  svg.polyline(curve, "#3b528b", 2);
  svg.line(left, y(kPaperBrakeSpeed), left + w, y(kPaperBrakeSpeed), "#999", 1, true);
  for (const RateCheck& c : r.paper_rates) {
    svg.line(x(c.fps), top, x(c.fps), top + h, c.stops ? "#5ec962" : "#e6194b", 1, true);
    svg.text(x(c.fps) + 3, top + 12, fixed(c.fps, 0) + " Hz: " + (c.stops ? "stops" : "fails"), 10);
  }
  for (const PaperPointCompare& c : r.paper_points)
    svg.circle(x(c.model.fps), y(loop.max_safe_speed(c.model.fps, r.range_m)), 4, "#f58231",
               std::string(c.paper.label) + ": " + fixed(c.model.fps, 1) + " fps");
  if (r.choice.feasible)
    svg.circle(x(r.choice.chosen.fps), y(r.chosen_max_safe_speed), 7, "none", "chosen", "#e6194b");
  svg.legend(left + w + 20, top + 20,
             {{"safe-speed limit", "#3b528b"}, {"paper's operating points", "#f58231"}});
  svg.text(left + w + 20, top + 60, "dashed grey: 4 m/s", 10);
  return svg.finish();
}

std::string l2_plan_chart(const Report& r) {
  const L2Plan& p = r.input.l2_plan;
  const double left = 70, top = 20, w = 620, h = 260;
  int last = 0;
  double hi = 0;
  for (const L2Buffer& b : p.buffers) {
    last = std::max(last, b.last);
    hi = std::max(hi, static_cast<double>(b.offset + b.bytes));
  }
  Svg svg("chart-l2-plan", static_cast<int>(left + w + 160), static_cast<int>(top + h + 50),
          "L2 allocation: buffers over layers (x) and addresses (y)");
  Scale x{0, static_cast<double>(last + 1), left, left + w}, y{0, hi / 1024 * 1.05, top + h, top};
  svg.axes(x, y, "layer", "L2 offset (KB)");
  std::vector<std::string> stacks;
  for (const L2Buffer& b : p.buffers)
    if (std::find(stacks.begin(), stacks.end(), b.stack) == stacks.end()) stacks.push_back(b.stack);
  for (const L2Buffer& b : p.buffers) {
    const int si =
        static_cast<int>(std::find(stacks.begin(), stacks.end(), b.stack) - stacks.begin());
    const double t = stacks.size() > 1 ? si / (stacks.size() - 1.0) : 0.3;
    svg.rect(x(b.first), y((b.offset + b.bytes) / 1024.0), x(b.last + 1) - x(b.first),
             y(b.offset / 1024.0) - y((b.offset + b.bytes) / 1024.0), ramp_color(0.15 + 0.6 * t),
             b.name + " (" + b.stack + "): " + std::to_string(b.bytes) + " B at " +
                 std::to_string(b.offset),
             "#fff");
  }
  std::vector<std::pair<std::string, std::string>> legend;
  for (size_t i = 0; i < stacks.size(); ++i)
    legend.push_back(
        {"stack " + stacks[i],
         ramp_color(0.15 + 0.6 * (stacks.size() > 1 ? i / (stacks.size() - 1.0) : 0.3))});
  svg.legend(left + w + 20, top + 20, legend);
  return svg.finish();
}

// A chart with its title (the svg's <title>, already escaped) as a visible caption.
std::string figure(const std::string& svg) {
  const size_t a = svg.find("<title>"), b = svg.find("</title>");
  const std::string caption = a < b && b != std::string::npos ? svg.substr(a + 7, b - a - 7) : "";
  return "<figure>\n<figcaption>" + caption + "</figcaption>\n" + svg + "</figure>\n";
}

const char kStyle[] =
    "body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;color:#222}"
    "h1{font-size:1.5em}h2{font-size:1.25em;border-bottom:1px solid #ccc;margin-top:1.6em}"
    "table{border-collapse:collapse;margin:.6em 0;font-size:.9em}"
    "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}td.n{text-align:right}"
    "th{background:#f2f2f2}.note{color:#555;font-size:.9em}svg{display:block;margin:.8em 0}"
    ".bad{color:#b00}.good{color:#070}code{background:#f4f4f4;padding:0 3px}"
    "figure{margin:1.4em 0}figcaption{font-weight:bold;font-size:.95em}";

}  // namespace

std::string report_html(const Report& r) {
  std::string h;
  auto add = [&](const std::string& s) { h += s; };
  add("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>");
  add(html_escape(r.input.graph_name) + ": GAP8 design-space exploration</title>\n<style>");
  add(kStyle);
  add("</style>\n</head>\n<body>\n<h1>" + html_escape(r.input.graph_name) +
      " on GAP8: design-space exploration</h1>\n");
  add("<p class=\"note\">Data type: " + html_escape(network_dtype(r.input.layers)) +
      ". Figures: " + html_escape(r.input.source) +
      ". Generated by <code>autotiler explore</code>; the same numbers are in report.json.</p>\n");

  // Summary.
  add("<h2>Summary</h2>\n<table><tr><th>operating point</th><th>paper fps</th><th>model fps</th>"
      "<th>error</th><th>paper mW (SoC)</th><th>model mW</th><th>error</th><th>model mJ/frame"
      "</th></tr>\n");
  for (const PaperPointCompare& c : r.paper_points) {
    add("<tr><td>" + std::string(c.paper.label) + ": " +
        op_text({c.paper.vdd, c.paper.f_fc_mhz, c.paper.f_cl_mhz}) + "</td>" +
        cell(fixed(c.paper.fps, 0)) + cell(fixed(c.model.fps, 2)) + cell(pct(c.fps_error_pct())) +
        cell(fixed(c.paper.power_mw, 0)) + cell(fixed(c.model.avg_power_mw, 1)) +
        cell(pct(c.power_error_pct())) + cell(fixed(c.model.energy_mj, 2)) + "</tr>\n");
  }
  add("</table>\n");
  add("<p>Requirements: minimum frame rate " +
      (r.options.min_fps > 0 ? fixed(r.options.min_fps, 2) + " fps" : std::string("none")) +
      (r.options.min_fps_from_closed_loop
           ? " (from the closed loop: to stop within " + fixed(r.range_m, 2) + " m at " +
                 fixed(r.options.speed_mps, 2) + " m/s)"
           : std::string()) +
      ", power budget " +
      (r.options.max_power_mw > 0 ? fixed(r.options.max_power_mw, 1) + " mW"
                                  : std::string("none")) +
      ". ");
  if (r.choice.feasible) {
    const FrameEval& f = r.choice.chosen;
    add("Chosen: <b>" + op_text(f.op) + "</b>, " + fixed(f.fps, 2) + " fps, " +
        fixed(f.avg_power_mw, 1) + " mW, " + fixed(f.energy_mj, 2) + " mJ/frame (" +
        html_escape(r.choice.how) + "); highest safe speed there " +
        fixed(r.chosen_max_safe_speed, 2) + " m/s.</p>\n");
  } else {
    add("<b class=\"bad\">No operating point meets the requirements.</b></p>\n");
  }

  // Operating points.
  add("<h2>Operating points</h2>\n<p class=\"note\">Frame time = sum over layers of "
      "cluster cycles / f<sub>CL</sub> + FC cycles / f<sub>FC</sub> + L3 cycles / "
      "f<sub>L3</sub> (f<sub>L3</sub> = f<sub>FC</sub> / 2, the HyperBus clock, unless the "
      "input gives a fixed L3 clock; L3 transfers are not overlapped with compute). Power before "
      "the DC/DC converter.</p>\n");
  add(figure(heat_map(r)));
  add(figure(fps_chart(r)));
  add(figure(power_time_chart(r)));
  add("<h3>Choice</h3>\n<table><tr><th>VDD</th><th>relaxed FC MHz</th><th>relaxed CL MHz</th>"
      "<th>mJ/frame</th><th>feasible</th><th>NLopt evaluations</th></tr>\n");
  for (const RelaxedPoint& p : r.choice.relaxed)
    add("<tr>" + cell(fixed(p.vdd, 1)) + cell(fixed(p.op.f_fc_mhz, 2)) +
        cell(fixed(p.op.f_cl_mhz, 2)) + cell(fixed(p.energy_mj, 3)) +
        cell(p.feasible ? "yes" : "no") + cell(std::to_string(p.evaluations)) + "</tr>\n");
  add("</table>\n");
  if (r.choice.grid_feasible)
    add("<p class=\"note\">Exhaustive grid search (cross-check): " +
        op_text(r.choice.grid_best.op) + ", " + fixed(r.choice.grid_best.energy_mj, 3) +
        " mJ/frame.</p>\n");
  add("<details><summary>All operating points</summary>\n<table><tr><th>VDD</th><th>FC MHz</th>"
      "<th>CL MHz</th><th>ms/frame</th><th>fps</th><th>avg mW</th><th>peak mW</th>"
      "<th>mJ/frame</th><th>safe speed m/s</th></tr>\n");
  for (const GridPoint& g : r.grid)
    add("<tr>" + cell(fixed(g.eval.op.vdd, 1)) + cell(fixed(g.eval.op.f_fc_mhz, 0)) +
        cell(fixed(g.eval.op.f_cl_mhz, 0)) + cell(fixed(g.eval.frame_s * 1e3, 2)) +
        cell(fixed(g.eval.fps, 2)) + cell(fixed(g.eval.avg_power_mw, 1)) +
        cell(fixed(g.eval.peak_power_mw, 1)) + cell(fixed(g.eval.energy_mj, 3)) +
        cell(fixed(g.max_safe_speed, 2)) + "</tr>\n");
  add("</table></details>\n");

  // Power model.
  add("<h2>Power model and its fit</h2>\n<p class=\"note\">P<sub>core</sub> = P<sub>leak</sub>(V)"
      " + (V/1 V)<sup>&beta;</sup> (c<sub>FC</sub> f<sub>FC</sub> + f<sub>CL</sub> "
      "(c<sub>CL</sub>[kind] + c<sub>MAC</sub> u)), P<sub>in</sub> = P<sub>core</sub> / &eta;; u "
      "= MACs / (cycles &times; peak), the peak 16 MAC/cycle for Fixed16 layers and 32 for "
      "8-bit ones (8 cores, one SIMD dot product each per cycle). Fitted by " +
      html_escape(r.fit.algorithm) + " to the paper's " + std::to_string(r.fit.points.size()) +
      " points (" + std::to_string(r.fit.evaluations) + " evaluations); layer RMS error " +
      fixed(r.fit.layer_rms_mw, 2) + " mW.</p>\n");
  add("<table><tr><th>parameter</th><th>value</th><th>unit</th><th></th></tr>\n");
  for (const NamedValue& v : describe_params(r.fit.params))
    add("<tr><td>" + v.name + "</td>" + cell(fixed(v.value, 4)) + "<td>" + html_escape(v.unit) +
        "</td><td>" + (v.fixed ? "fixed (assumption)" : "fitted") + "</td></tr>\n");
  add("</table>\n<table><tr><th>paper point</th><th>what</th><th>paper mW</th><th>model mW</th>"
      "<th>error</th><th>model with &beta; = 2</th><th>error</th></tr>\n");
  for (size_t i = 0; i < r.fit.points.size(); ++i) {
    const FitPoint& p = r.fit.points[i];
    const FitPoint& q = r.fit_beta2.points[i];
    add("<tr><td>" + html_escape(p.label) + "</td><td>" + p.what + "</td>" +
        cell(fixed(p.paper_mw, 1)) + cell(fixed(p.model_mw, 2)) + cell(pct(p.error_pct())) +
        cell(fixed(q.model_mw, 2)) + cell(pct(q.error_pct())) + "</tr>\n");
  }
  add("</table>\n");
  add(figure(layer_power_chart(r)));

  // Tiling.
  add("<h2>Tiling</h2>\n<table><tr><th>layer</th><th>kind</th><th>dtype</th><th>MACs</th>"
      "<th>chosen tiling"
      "</th><th>emulated cycles</th><th>predicted</th><th>cost-model error</th><th>MAC/cycle"
      "</th><th>L3 bytes</th><th>DMA stall cycles</th></tr>\n");
  for (const LayerFigures& l : r.input.layers) {
    const bool pred = l.predicted_cycles >= 0 && l.cluster_cycles > 0;
    const double err = pred ? 100.0 * (l.predicted_cycles - l.cluster_cycles) /
                                  static_cast<double>(l.cluster_cycles)
                            : 0;
    add("<tr><td>" + html_escape(l.name) + "</td><td>" + layer_kind_name(l.kind) + "</td><td>" +
        html_escape(l.dtype) + "</td>" + cell(std::to_string(l.macs)) +
        cell(l.tiling.empty() ? "-" : html_escape(l.tiling), false) +
        cell(std::to_string(l.cluster_cycles)) +
        cell(pred ? std::to_string(l.predicted_cycles) : "-") + cell(pred ? pct(err) : "-") +
        cell(fixed(l.cluster_cycles ? static_cast<double>(l.macs) / l.cluster_cycles : 0, 2)) +
        cell(std::to_string(l.l3_bytes)) + cell(std::to_string(l.dma_stall_cycles)) + "</tr>\n");
  }
  add("</table>\n");
  bool any_candidates = false;
  for (const LayerFigures& l : r.input.layers) {
    if (l.candidates.empty()) continue;
    any_candidates = true;
    add("<details><summary>" + html_escape(l.name) + ": " + std::to_string(l.candidates.size()) +
        " candidates</summary>\n<table><tr><th>scheme</th><th>tiles</th><th>L1 bytes</th>"
        "<th>predicted cycles</th><th>emulated cycles</th><th></th></tr>\n");
    // Only the chosen tiling runs, so only it has emulated cycles.
    for (const TilingCandidate& c : l.candidates)
      add("<tr><td>" + html_escape(c.scheme) + "</td><td>" + html_escape(c.tiles) + "</td>" +
          cell(std::to_string(c.l1_bytes)) + cell(std::to_string(c.predicted_cycles)) +
          cell(c.chosen ? std::to_string(l.cluster_cycles) : "-") + "<td>" +
          (c.chosen ? "chosen" : "") + "</td></tr>\n");
    add("</table></details>\n");
  }
  if (!any_candidates) add("<p class=\"note\">The input lists no tiling candidates.</p>\n");
  add(figure(layer_cycles_chart(r)));

  if (r.input.has_l2_plan) {
    add("<h2>L2 plan</h2>\n<p>Strategy: " + html_escape(r.input.l2_plan.strategy) + ". ");
    int64_t total = 0;
    for (const L2Plan::Stack& s : r.input.l2_plan.stacks) {
      add("Stack " + html_escape(s.name) + ": peak " + std::to_string(s.peak_bytes) + " B. ");
      total += s.peak_bytes;
    }
    add("In all " + std::to_string(total) + " B.</p>\n");
    add(figure(l2_plan_chart(r)));
  }

  // Closed loop.
  const QuadrotorParams& q = r.drone;
  add("<h2>Closed loop: does the drone stop in time?</h2>\n");
  add("<p>Drone (" + html_escape(r.options.urdf_name) +
      ", read with urdfdom): " + html_escape(q.name) + ", " + fixed(q.mass_kg * 1e3, 1) +
      " g, I<sub>yy</sub> " + fixed(q.iyy * 1e6, 2) +
      "&times;10<sup>-6</sup> kg&middot;m&sup2;, arm " + fixed(q.arm_m * 1e3, 1) + " mm, " +
      std::to_string(q.rotors) + " rotors of at most " + fixed(q.rotor_thrust_max_n, 4) +
      " N (thrust/weight " + fixed(q.rotors * q.rotor_thrust_max_n / (q.mass_kg * kGravity), 2) +
      "), rotor time constant " + fixed(q.motor_tau_s * 1e3, 0) + " ms (assumed).</p>\n");
  const BrakingResult& b = r.brake_paper;
  const BrakingResult& s = r.brake_paper_sim.result;
  add("<table><tr><th>braking from " + fixed(kPaperBrakeSpeed, 0) +
      " m/s</th><th>time s</th><th>distance m</th></tr>\n<tr><td>paper (Foerster parameters, "
      "Mahony model)</td>" +
      cell(fixed(kPaperBrakeTime, 3)) + cell(fixed(kPaperBrakeDistance, 3)) +
      "</tr>\n<tr><td>model (closed form)</td>" + cell(fixed(b.time_s, 3)) +
      cell(fixed(b.distance_m, 3)) + "</tr>\n<tr><td>model error vs paper</td>" +
      cell(pct(100 * (b.time_s - kPaperBrakeTime) / kPaperBrakeTime)) +
      cell(pct(100 * (b.distance_m - kPaperBrakeDistance) / kPaperBrakeDistance)) +
      "</tr>\n<tr><td>simulation (time step " + fixed(r.brake_paper_sim.dt * 1e6, 0) +
      " &micro;s)</td>" + cell(fixed(s.time_s, 3)) + cell(fixed(s.distance_m, 3)) +
      "</tr>\n<tr><td>model vs simulation (tolerance " + fixed(r.sim_tolerance * 100, 0) +
      "%)</td>" + cell(pct(100 * (b.time_s - s.time_s) / s.time_s)) +
      cell(pct(100 * (b.distance_m - s.distance_m) / s.distance_m)) + "</tr>\n</table>\n");
  add("<p class=\"note\">Cruise pitch " + fixed(b.cruise_pitch_deg, 1) + "&deg;, braking pitch " +
      fixed(b.brake_pitch_deg, 1) + "&deg; (thrust-limited, " + fixed(q.attitude_margin * 100, 0) +
      "% kept for attitude), deceleration " + fixed(b.decel_mps2, 2) + " m/s&sup2; + drag " +
      fixed(b.drag_per_s, 3) + "/s &times; v, attitude manoeuvre " +
      fixed(b.attitude_time_s * 1e3, 0) + " ms; simulated altitude change " +
      fixed(s.altitude_change_m * 100, 1) + " cm.</p>\n");
  add(figure(braking_chart(r)));
  add("<p>Detection: p<sub>k</sub> = (1 - a) p<sub>k-1</sub> + a c<sub>k</sub>, a = " +
      fixed(r.filter.alpha, 2) + ", stop when p<sub>k</sub> &gt; " + fixed(r.filter.threshold, 2) +
      "; with c<sub>k</sub> = " + fixed(r.filter.c_obstacle, 2) +
      " on obstacle frames it takes N = " + std::to_string(r.detect_frames) +
      " frames. Worst-case latency (N + 1)/f: up to one frame until the first capture, N - 1 "
      "more frames, and one frame of inference.</p>\n");
  add("<table><tr><th>at 4 m/s, 4 m free</th><th>distance used m</th><th>model</th>"
      "<th>paper</th></tr>\n");
  for (const RateCheck& c : r.paper_rates) {
    const bool paper_stops = c.fps >= kPaperRateOk;
    add("<tr><td>" + fixed(c.fps, 0) + " Hz</td>" + cell(fixed(c.stop_distance_m, 2)) +
        "<td class=\"" + (c.stops == paper_stops ? "good" : "bad") + "\">" +
        (c.stops ? "stops" : "collides") + "</td><td>" + (paper_stops ? "stops" : "collides") +
        "</td></tr>\n");
  }
  add("</table>\n<p>Minimum frame rate to stop within " + fixed(r.range_m, 2) + " m at " +
      fixed(r.options.speed_mps, 2) + " m/s: <b>" + fixed(r.min_fps, 2) +
      " fps</b>. The paper's verdict (10 Hz stops, 5 Hz does not) follows from this model if "
      "the network first reports the obstacle between " +
      fixed(r.paper_range_lo, 2) + " m and " + fixed(r.paper_range_hi, 2) +
      " m away (option <code>--detect-range</code>)" +
      (r.paper_rates.front().stops
           ? "; if it saw the obstacle at the full " + fixed(kPaperFreeDistance, 0) +
                 " m, 5 Hz would suffice as well.</p>\n"
           : std::string(".</p>\n")));
  add(figure(safe_speed_chart(r)));
  add("</body>\n</html>\n");
  return h;
}

}  // namespace at::explore
