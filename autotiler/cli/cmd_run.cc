// autotiler run GRAPH: generate, build, run on the host or on gap8-emu, print the outputs,
// per-layer checksums (checked against the reference executor) and the cycle table.
#include <ostream>

#include "cli/args.h"
#include "cli/common.h"
#include "cli/memory_flags.h"
#include "cli/tiling_flags.h"
#include "flow/measure.h"
#include "flow/run.h"
#include "json/json.h"
#include "ref/save_outputs.h"

namespace at::cli {

namespace {

void print_json(const RunResult& r, std::ostream& out) {
  json::Value j;
  j["target"] = to_string(r.target);
  j["bit_exact"] = r.bit_exact;
  j["reference_checked"] = r.reference_checked;
  j["mismatches"] = r.mismatches;
  j["total_cycles"] = r.total_cycles;
  j["l3_cycles"] = r.l3_cycles;
  j["dma_stall_cycles"] = r.dma_stall_cycles;
  j["compute_cycles"] = r.compute_cycles;
  j["l2_peak"] = r.l2_peak;
  j["l1_peak"] = r.l1_peak;
  json::Value& layers = j["layers"] = json::Value::array();
  for (const LayerResult& l : r.layers)
    layers.push_back({{"name", l.name},
                      {"kernel", l.kind},
                      {"tiling", l.tiling},
                      {"macs", l.macs},
                      {"cycles", l.cycles},
                      {"l3_cycles", l.l3_cycles},
                      {"dma_stall", l.dma_stall},
                      {"compute", l.compute},
                      {"predicted", int64_t(l.predicted)},
                      {"checksum", l.checksum},
                      {"match", l.match}});
  json::Value& outputs = j["outputs"] = json::Value::object();
  for (const OutputValues& o : r.outputs) outputs[o.name] = o.values;
  // The document is followed by an empty line (the output format of `run --json`).
  out << json::dump(j, 9) << "\n";
}

}  // namespace

int cmd_run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("run", "generate, build and run a graph on the host or on gap8-emu");
  std::string graph, weights, input, target = "emu", keep, save_dir, api = "rt";
  bool json = false, no_check = false, in_process = false;
  int64_t seed = 1, mhz = 50;
  TilingFlags tf;
  a.positional("GRAPH", "graph file", &graph);
  a.option("--weights", "DIR", "folder of the weight files", &weights);
  a.option("--input", "FILE",
           "input: a P5 PGM frame, a .npy tensor (float32 real values or int16 raw), an ONNX "
           "TensorProto .pb (float32 real values) or a raw little-endian int16 tensor; "
           "default synthetic",
           &input);
  a.option_int("--seed", "N", "seed of the synthetic input", 0, 0xffffffffll, &seed);
  a.option("--target", "T", "emu (gap8-emu, default) or host", &target);
  a.option_choice("--api", "API",
                  "runtime API of the code: rt (the project's, default) or pmsis (GAP SDK)",
                  api_names(), &api);
  add_tiling_flags(a, &tf);
  MemoryFlags mf;
  add_memory_flags(a, &mf);
  a.option_int("--mhz", "F",
               "emulator: FC and cluster clock in MHz (default 50, the paper's; gap8-emu alone "
               "runs at 250/175)",
               1, 1000, &mhz);
  a.flag("--in-process", "emulator: run its library in this process, not the gap8-emu command",
         &in_process);
  a.option("--keep", "DIR", "build in DIR and keep it (sources, L3 image, program)", &keep);
  a.flag("--no-check", "do not compare with the reference executor", &no_check);
  a.option("--save", "DIR",
           "write each graph output to DIR/<output>.npy (float32, dequantised) and its int16 "
           "values to DIR/<output>.raw.npy",
           &save_dir);
  a.flag("--json", "JSON output", &json);
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  if (int rc = a.check_applies({{"--mhz", target == "emu", "with --target emu"},
                                {"--in-process", target == "emu", "with --target emu"},
                                {"--progress", tf.measure > 0, "with --measure"},
                                {"--no-progress", tf.measure > 0, "with --measure"}},
                               err);
      rc >= 0)
    return rc;
  RunOptions o;
  if (target == "host") {
    o.target = Target::kHost;
  } else if (target == "emu") {
    o.target = Target::kEmu;
  } else {
    err << "autotiler run: error: --target must be emu or host, not '" << target << "'\n";
    return 2;
  }
  Graph g;
  if (int rc = load_graph(graph, tf.mode, &g, err); rc >= 0) return rc;
  if (!save_dir.empty()) {
    std::vector<std::string> files;
    std::string e;  // two outputs sharing a file: refused before the build
    if (!ref::output_files(g, save_dir, &files, &e)) {
      err << e;
      return 1;
    }
  }
  o.compile.tiling = tiling_options(tf);
  apply_memory_flags(mf, &o.compile.memory);
  o.compile.source_name = source_name_for(graph);
  o.compile.api = find_api(api);
  o.weights_dir = weights;
  std::vector<int16_t> input_values;
  o.input_path = input;  // a graph the code generator refuses: its located error comes first
  if (!input.empty() && g.tensor(g.input.tensor)->dtype == DType::kFixed16) {
    std::string e;
    if (!load_fixed16_input(g, input, &input_values, &e)) {
      err << e;
      return 1;
    }
    o.input = &input_values;
  }
  o.input_seed = uint32_t(seed);
  o.check_reference = !no_check;
  o.emu_mhz = double(mhz);
  o.emu_in_process = in_process;
  if (!keep.empty()) {
    o.work_dir = keep;
    o.keep_work_dir = true;
  }
  EmuMeasurer measurer(o);
  const std::shared_ptr<app::Progress> bar = measure_with(tf, &measurer, &o.compile.tiling, err);
  RunResult r;
  std::string e;
  const bool ok = run_graph(g, o, &r, &e);
  if (bar) bar->finish();
  if (!ok) {
    err << e << "\n";
    return 1;
  }
  if (!save_dir.empty()) {
    const std::vector<OutputValues>& outs = r.outputs;
    auto value = [&](const std::string& name) {
      for (const OutputValues& v : outs)
        if (v.name == name) return ref::fixed16_output(*g.tensor(name), v.values);
      return ref::OutputData{};
    };
    if (!ref::save_outputs(g, save_dir, value, &e)) {
      err << e;
      return 1;
    }
  }
  if (json) {
    print_json(r, out);
  } else {
    for (const OutputValues& v : r.outputs) {
      out << "output " << v.name << ":";
      for (int16_t x : v.values) out << " " << x;
      out << "\n";
    }
    out << "per-layer checksums:";
    for (const LayerResult& l : r.layers) out << " " << l.checksum;
    out << "\n\n" << layer_table(r);
  }
  if (r.reference_checked && !r.bit_exact) {
    err << "error: " << r.mismatches << " layer(s)/output(s) differ from the reference executor\n";
    for (size_t i = 0; i < r.layers.size(); ++i)
      if (!r.layers[i].match)
        err << "  layer " << i << " " << r.layers[i].name << ": checksum " << r.layers[i].checksum
            << ", reference " << r.layers[i].ref_checksum << "\n";
    return 1;
  }
  if (r.reference_checked && !json) out << "bit-exact with the reference executor\n";
  return 0;
}

}  // namespace at::cli
