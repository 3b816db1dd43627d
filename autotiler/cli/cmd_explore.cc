// autotiler explore: the design-space exploration report (report.html + report.json).
//
//   autotiler explore --from-json FIGURES.json -o DIR [requirements]
//   autotiler explore GRAPH [--weights DIR] [--prefetch] -o DIR [requirements]
//       (runs the compile flow; an int8 graph too, its epilogues fused as `run` fuses them)
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <sstream>

#include "cli/args.h"
#include "cli/common.h"
#include "explore/flow_input.h"
#include "explore/report.h"
#include "explore/svg.h"
#include "flow/process.h"

namespace at::cli {
namespace {

// A decimal option given as text; empty keeps *out.
bool parse_double(const std::string& name, const std::string& v, double lo, double* out,
                  std::ostream& err, const char* alternative = "") {
  if (v.empty()) return true;
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(v.c_str(), &end);
  if (*end != '\0' || errno == ERANGE || !std::isfinite(x) || x < lo) {
    err << "autotiler explore: option " << name << " needs a number >= " << lo << alternative
        << ", got '" << v << "'\n(see autotiler explore --help)\n";
    return false;
  }
  *out = x;
  return true;
}

std::string base_name(const std::string& path) {
  const size_t s = path.find_last_of('/');
  return s == std::string::npos ? path : path.substr(s + 1);
}

}  // namespace

int cmd_explore(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  bool from_json = false;
  for (const std::string& a : args)
    if (a == "--from-json" || a.rfind("--from-json=", 0) == 0) from_json = true;

  Args a("explore",
         "design-space exploration: operating points, energy per frame, power model fitted to "
         "the paper, the operating point for a frame-rate floor and a power budget, and the "
         "closed-loop braking check; writes DIR/report.html and DIR/report.json");
  std::string graph, weights, input, mode, json_path, out_dir, urdf_path;
  std::string min_fps, max_power, speed, free_dist, detect_range;
  int64_t step = 25;
  if (!from_json)
    a.positional("GRAPH", "graph file (runs the compile flow on the emulator)", &graph);
  a.option("--from-json", "FILE", "per-layer figures instead of a graph (docs/explore.md)",
           &json_path);
  a.option("--weights", "DIR", "weights directory for the flow run", &weights);
  a.option("--input", "FILE", "input frame for the flow run (default: synthetic)", &input);
  a.option("--mode", "MODE", "arithmetic mode override: per_input_channel or int32", &mode);
  bool prefetch = false;
  a.flag("--prefetch", "flow run: fetch a layer's weights from L3 while the previous layer runs",
         &prefetch);
  a.option("-o", "DIR", "output directory (created if missing)", &out_dir);
  a.option("--min-fps", "F",
           "required frame rate (default: none); 'closed-loop': the lowest rate that stops "
           "within the detection range at --speed",
           &min_fps);
  a.option("--max-power-mw", "P", "power budget, SoC average before the DC/DC (default: none)",
           &max_power);
  a.option("--speed", "V", "flight speed in m/s for the braking check (default 4)", &speed);
  a.option("--free-distance", "D", "free distance ahead in m (default 4)", &free_dist);
  a.option("--detect-range", "R",
           "distance in m at which the network first sees the obstacle (default: D)",
           &detect_range);
  a.option_int("--step", "MHZ", "frequency grid step (default 25)", 1, 200, &step);
  a.option("--urdf", "FILE", "drone description (default: the built-in Crazyflie 2.0)", &urdf_path);
  a.epilog(
      "examples:\n"
      "  autotiler explore --from-json tests/explore/dronet_paper.json -o build/report\n"
      "  autotiler explore graphs/dronet.yaml --weights ../shared/pulp-dronet-v1/weights \\\n"
      "      --min-fps closed-loop --max-power-mw 100 -o build/report\n"
      "  autotiler explore q/model_original_himax.yaml --prefetch \\\n"
      "      --input ../shared/pulp-dronet-v2/frames/frame_1.pgm -o build/report-v2\n");
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  if (int rc = a.check_applies({{"--weights", !from_json, "with GRAPH, not --from-json"},
                                {"--input", !from_json, "with GRAPH, not --from-json"},
                                {"--mode", !from_json, "with GRAPH, not --from-json"},
                                {"--prefetch", !from_json, "with GRAPH, not --from-json"}},
                               err);
      rc >= 0)
    return rc;
  if (out_dir.empty()) {
    err << "autotiler explore: missing -o DIR\n(see autotiler explore --help)\n";
    return 2;
  }

  explore::ExploreOptions opt;
  opt.min_fps_from_closed_loop = min_fps == "closed-loop";
  if (opt.min_fps_from_closed_loop) min_fps.clear();
  if (!parse_double("--min-fps", min_fps, 0, &opt.min_fps, err, " or 'closed-loop'") ||
      !parse_double("--max-power-mw", max_power, 0, &opt.max_power_mw, err) ||
      !parse_double("--speed", speed, 0.01, &opt.speed_mps, err) ||
      !parse_double("--free-distance", free_dist, 0.01, &opt.free_distance_m, err) ||
      !parse_double("--detect-range", detect_range, 0.01, &opt.detect_range_m, err))
    return 2;
  opt.freq_step_mhz = static_cast<double>(step);
  if (urdf_path.empty()) {
    opt.urdf_text = explore::default_urdf();
    opt.urdf_name = explore::kDefaultUrdfName;
  } else {
    if (!read_file(urdf_path, &opt.urdf_text)) {
      err << urdf_path << ": error: cannot read the file\n";
      return 1;
    }
    opt.urdf_name = base_name(urdf_path);
  }

  explore::ExploreInput in;
  std::string e;
  if (from_json) {
    std::string text;
    if (!read_file(json_path, &text)) {
      err << json_path << ": error: cannot read the file\n";
      return 1;
    }
    if (!explore::parse_explore_json(text, json_path, &in, &e)) {
      err << e << "\n";
      return 1;
    }
  } else {
    Graph g;
    if (int rc = load_graph(graph, mode, &g, err); rc >= 0) return rc;
    RunOptions ro;
    ro.target = Target::kEmu;
    ro.compile.source_name = source_name_for(graph);
    ro.compile.memory.prefetch_weights = prefetch;
    ro.weights_dir = weights;
    ro.input_path = input;
    err << "explore: compiling " << ro.compile.source_name << " and running it on gap8-emu\n";
    RunResult rr;
    if (!run_graph(g, ro, &rr, &e)) {
      err << e << "\n";
      return 1;
    }
    if (!explore::explore_input_from_run(g, rr, ro.emu_mhz, &in, &e)) {
      err << "autotiler explore: " << e << "\n";
      return 1;
    }
  }

  explore::Report r;
  if (!explore::build_report(in, opt, &r, &e)) {
    err << e << "\n";
    return 1;
  }
  if (::mkdir(out_dir.c_str(), 0777) != 0 && errno != EEXIST) {
    err << out_dir << ": error: cannot create the directory\n";
    return 1;
  }
  if (!explore::write_report(r, out_dir, &e)) {
    err << e << "\n";
    return 1;
  }
  for (const explore::PaperPointCompare& c : r.paper_points)
    out << "paper " << c.paper.label << ": " << c.paper.fps << " fps, " << c.paper.power_mw
        << " mW; model " << explore::fixed(c.model.fps, 2) << " fps ("
        << explore::fixed(c.fps_error_pct(), 1) << "%), " << explore::fixed(c.model.avg_power_mw, 1)
        << " mW (" << explore::fixed(c.power_error_pct(), 1) << "%)\n";
  if (r.choice.feasible)
    out << "chosen: VDD " << explore::fixed(r.choice.chosen.op.vdd, 1) << " V, FC "
        << explore::fixed(r.choice.chosen.op.f_fc_mhz, 0) << " MHz, cluster "
        << explore::fixed(r.choice.chosen.op.f_cl_mhz, 0)
        << " MHz: " << explore::fixed(r.choice.chosen.fps, 2) << " fps, "
        << explore::fixed(r.choice.chosen.avg_power_mw, 1) << " mW, "
        << explore::fixed(r.choice.chosen.energy_mj, 2) << " mJ/frame\n";
  else
    out << "chosen: none (" << r.choice.how << ")\n";
  out << "braking from 4 m/s: " << explore::fixed(r.brake_paper.time_s, 3) << " s, "
      << explore::fixed(r.brake_paper.distance_m, 3) << " m (paper 0.400 s, 0.70 m; simulation "
      << explore::fixed(r.brake_paper_sim.result.time_s, 3) << " s, "
      << explore::fixed(r.brake_paper_sim.result.distance_m, 3) << " m)\n";
  out << "minimum frame rate to stop within " << explore::fixed(r.range_m, 2) << " m at "
      << explore::fixed(opt.speed_mps, 2) << " m/s: " << explore::fixed(r.min_fps, 2) << " fps\n";
  out << "wrote " << out_dir << "/report.html and " << out_dir << "/report.json\n";
  return 0;
}

}  // namespace at::cli
