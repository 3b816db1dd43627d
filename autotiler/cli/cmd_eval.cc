// autotiler eval GRAPH --weights DIR --dataset DIR: collision accuracy and F1 over a
// labelled frame folder (HiMax layout), per-frame raw outputs on stdout and in a CSV.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <ostream>

#include "app/csv.h"
#include "app/dataset.h"
#include "app/metrics.h"
#include "app/progress.h"
#include "app/session.h"
#include "cli/args.h"
#include "cli/common.h"
#include "front/onnx/float_input.h"
#include "front/onnx/import.h"
#include "front/onnx/run_float.h"
#include "host_file.h"

namespace at::cli {
namespace {

// Whether tensor t is computed by a sigmoid (its node's last op): then it is a probability,
// thresholded at 0.5; otherwise a logit, thresholded at 0.
bool computed_by_sigmoid(const Graph& g, const std::string& t) {
  const int p = g.producer(t);
  return p >= 0 && !g.nodes[size_t(p)].ops.empty() &&
         std::string(to_string(g.nodes[size_t(p)].ops.back().kind)) == "sigmoid";
}

// A float value in full: the shortest form that reads back the same float.
std::string real_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

struct FloatFrame {
  double steering = 0, collision = 0;  // the outputs' values
};

// A float32 graph (an imported ONNX model) on the reference: each frame through the
// graph's preprocessing and the float reference.
bool run_float_frames(const Graph& g, const onnx_in::FloatParams& p,
                      const std::vector<app::Frame>& frames, const std::string& steering,
                      const std::string& collision, std::vector<FloatFrame>* out,
                      std::ostream& err) {
  for (const std::string& name : {steering, collision}) {
    const Tensor* t = g.tensor(name);
    if (!t || t->shape.elems() != 1 ||
        std::find(g.outputs.begin(), g.outputs.end(), name) == g.outputs.end()) {
      err << g.file << ": error: the graph needs two one-element outputs named '" << steering
          << "' and '" << collision
          << "' (the steering and collision heads: --steering-output, --collision-output)\n";
      return false;
    }
  }
  for (const app::Frame& f : frames) {
    std::vector<uint8_t> bytes;
    std::string e;
    std::vector<float> x;
    std::vector<std::vector<float>> outs;
    if (!gap8emu::read_input_file(f.path, size_t(1) << 26, &bytes, &e)) {
      err << onnx_in::file_error(f.path, e);
      return false;
    }
    if (!onnx_in::pgm_to_input(g, bytes, f.path, &x, &e) ||
        !onnx_in::run_float_graph(g, p, x, &outs, &e)) {
      err << e;
      return false;
    }
    out->push_back({onnx_in::tensor_values(g, x, outs, steering).at(0),
                    onnx_in::tensor_values(g, x, outs, collision).at(0)});
  }
  return true;
}

}  // namespace

int cmd_eval(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("eval",
         "Runs a DroNet-like graph (outputs 'steering' and 'collision') on every frame of a\n"
         "labelled dataset (ref: the reference executor; host, emu: the generated camera\n"
         "application, fed the frames by the camera, outputs read back from SPI) and prints the "
         "raw outputs per frame, then the collision accuracy\n"
         "and F1 score (collision predicted when sigmoid(logit) > 0.5) per sequence and over\n"
         "all frames. The dataset is a folder in the HiMax layout: sub-folders each with\n"
         "frame_N.pgm files and a labels.txt of one 0/1 label per frame in frame order (or\n"
         "one such folder).");
  std::string graph, weights, dataset, target_name = "ref", csv, mode, mhz_s;
  std::string steering_out = "steering", collision_out = "collision", frame, crop, pixel_scale;
  bool summary = false, no_progress = false, progress = false;
  a.positional("GRAPH", "graph file (docs/graph-format.md) or ONNX model (MODEL.onnx)", &graph);
  a.option("--steering-output", "NAME", "the steering output (default: steering)", &steering_out);
  a.option("--collision-output", "NAME",
           "the collision output (default: collision); computed by a sigmoid it is a "
           "probability (collision when > 0.5), otherwise a logit (collision when > 0)",
           &collision_out);
  a.option("--frame", "WxH", "ONNX model: the camera frame the input is cropped from", &frame);
  a.option("--crop", "X,Y", "ONNX model: where the input's crop starts in the frame", &crop);
  a.option("--pixel-scale", "S", "ONNX model: the input is pixel * S (1/255 or a decimal)",
           &pixel_scale);
  a.option("--weights", "DIR", "directory the graph's weight files are read from", &weights);
  a.option("--dataset", "DIR", "labelled frames (HiMax layout)", &dataset);
  a.option("--target", "T", "ref (reference executor, default), host or emu (generated code)",
           &target_name);
  a.option("--csv", "FILE", "also write the per-frame results to FILE (CSV)", &csv);
  a.option("--mhz", "F", "emu: FC and cluster clock in MHz (default 50, the paper's)", &mhz_s);
  a.option("--mode", "MODE", "override the arithmetic mode: per_input_channel or int32", &mode);
  a.flag("--summary", "print only the per-sequence and total metrics", &summary);
  a.flag("--progress", "progress on stderr even when it is not a terminal", &progress);
  a.flag("--no-progress", "no progress on stderr, not even on a terminal", &no_progress);
  a.epilog(
      "example:\n"
      "  autotiler eval graphs/dronet.yaml --weights ../shared/pulp-dronet-v1/weights \\\n"
      "      --dataset ../shared/himax-dev --csv himax.csv\n"
      "  autotiler eval ../shared/pulp-dronet-v2/models/model_original_himax.onnx \\\n"
      "      --frame 324x244 --crop 62,44 --pixel-scale 1/255 --dataset ../shared/himax-dev \\\n"
      "      --steering-output 86 --collision-output 89\n");
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  if (int rc = a.check_applies({{"--mhz", target_name == "emu", "with --target emu"}}, err);
      rc >= 0)
    return rc;
  if (dataset.empty()) {
    err << "autotiler eval: --dataset DIR is required\n" << a.usage();
    return 2;
  }
  app::SessionOptions so;
  if (!mhz_s.empty() && !parse_real(mhz_s, 1, 1000, &so.run.emu.mhz)) {
    err << "autotiler eval: --mhz: expected a number in [1, 1000], not '" << mhz_s << "'\n";
    return 2;
  }
  so.label = "eval";
  so.frames_dir = dataset;
  so.labelled = true;
  so.weights_dir = weights;
  so.csv = csv;
  so.csv_header = {"sequence",
                   "frame",
                   "label",
                   "steering_raw",
                   "collision_raw",
                   "steering",
                   "collision_probability",
                   "predicted"};
  so.tty = app::stderr_is_tty();
  so.progress = app::show_progress(so.tty, progress, no_progress);
  if (!app::set_target(target_name, &so, err)) return 2;
  so.steering_output = steering_out;
  so.collision_output = collision_out;
  app::Session session;
  // One row per frame, whichever engine computed it.
  struct Row {
    std::string steering_raw, collision_raw;
    double steering = 0, prob = 0;
    bool pred = false;
  };
  std::vector<Row> rows;
  bool probability = false;  // the collision output is a sigmoid's
  // A float32 graph (an ONNX model, or the graph file `import` wrote) runs on the float
  // reference; a fixed16 one through the session (the reference executor or generated code).
  ModelOptions mo{frame, crop, pixel_scale};
  ref::WeightSet fw;
  bool has_w = false;
  if (int rc = load_graph_or_model(graph, mode, mo, &session.graph, &fw, &has_w, err); rc >= 0)
    return rc;
  if (session.graph.tensor(session.graph.input.tensor)->dtype == DType::kFloat32) {
    if (so.target != app::Target::kRef) {
      err << "autotiler eval: a float32 graph runs on --target ref (the float reference); "
             "quantise it for the generated code\n";
      return 2;
    }
    std::string e;
    if (!has_w && !ref::load_weights(session.graph, weights, &fw, &e)) {
      err << e;
      return 1;
    }
    onnx_in::FloatParams p;
    for (ref::NodeParams& np : fw.nodes) {
      p.weights.push_back(std::move(np.weights_f));
      p.bias.push_back(std::move(np.bias_f));
    }
    std::vector<FloatFrame> ff;
    if (!app::load_dataset(dataset, &session.frames, &e) ||
        !app::open_csv(csv, so.csv_header, &session.csv, &e)) {
      err << e;
      return 1;
    }
    if (!run_float_frames(session.graph, p, session.frames, steering_out, collision_out, &ff, err))
      return 1;
    probability = computed_by_sigmoid(session.graph, collision_out);
    for (const FloatFrame& f : ff) {
      Row r;
      r.steering_raw = real_text(f.steering);
      r.collision_raw = real_text(f.collision);
      r.steering = f.steering;
      r.prob = probability ? f.collision : 1 / (1 + std::exp(-f.collision));
      r.pred = probability ? f.collision > 0.5 : f.collision > 0;
      rows.push_back(r);
    }
  } else {
    if (!app::run_session(so, err, &session)) return 1;
    const Graph& g = session.graph;
    probability = computed_by_sigmoid(g, collision_out);
    for (const app::Inference& r : session.run.frames) {
      Row row;
      row.steering_raw = std::to_string(r.out.steering);
      row.collision_raw = std::to_string(r.out.collision);
      row.steering = session.heads.steering_value(r.out.steering);
      const double c = session.heads.collision_value(r.out.collision);
      row.prob = probability ? c : app::sigmoid(c);
      row.pred = probability ? c > 0.5 : r.out.collision > 0;
      rows.push_back(row);
    }
  }
  const Graph& g = session.graph;
  const std::vector<app::Frame>& frames = session.frames;

  std::map<std::string, size_t> seq_index;  // sequence -> position in seqs (first-seen order)
  std::vector<std::pair<std::string, app::Confusion>> seqs;
  app::Confusion all;
  Table t({"frame", "label", "steering", "collision", "probability", "predicted"});
  for (size_t i = 0; i < frames.size(); ++i) {
    const app::Frame& f = frames[i];
    const Row& r = rows[i];
    all.add(r.pred, f.label == 1);
    auto it = seq_index.find(f.sequence);
    if (it == seq_index.end()) {
      it = seq_index.emplace(f.sequence, seqs.size()).first;
      seqs.push_back({f.sequence, {}});
    }
    seqs[it->second].second.add(r.pred, f.label == 1);
    t.row({f.name, std::to_string(f.label), r.steering_raw, r.collision_raw, fixed(r.prob, 6),
           r.pred ? "1" : "0"});
    if (session.csv.is_open())
      app::csv_row(session.csv.stream(),
                   {f.sequence, f.name.substr(f.sequence.empty() ? 0 : f.sequence.size() + 1),
                    std::to_string(f.label), r.steering_raw, r.collision_raw, fixed(r.steering, 6),
                    fixed(r.prob, 6), r.pred ? "1" : "0"});
  }
  if (!app::close_csv(so, &session, err)) return 1;

  out << "graph " << g.name << ", target " << app::to_string(so.target) << ", " << frames.size()
      << " frames in " << seqs.size() << (seqs.size() == 1 ? " sequence" : " sequences") << "\n";
  if (so.target != app::Target::kRef && !session.run.frames.empty()) {
    double secs = 0;
    for (const app::Inference& r : session.run.frames) secs += r.seconds;
    out << "the generated camera application "
        << (so.target == app::Target::kEmu ? "on gap8-emu" : "on the host")
        << " (outputs as sent over SPI): inference "
        << fixed(secs * 1e3 / double(session.run.frames.size()), 3) << " ms/frame"
        << (so.target == app::Target::kEmu ? " emulated at " + fixed(so.run.emu.mhz, 0) + " MHz"
                                           : " (host timer)")
        << "\n";
  }
  out << "\n";
  if (!summary) {
    t.print(out);
    out << "\n";
  }
  Table m({"sequence", "frames", "positives", "tp", "fp", "tn", "fn", "accuracy", "F1"});
  auto metric_row = [&](const std::string& name, const app::Confusion& c) {
    m.row({name.empty() ? "." : name, std::to_string(c.total()), std::to_string(c.tp + c.fn),
           std::to_string(c.tp), std::to_string(c.fp), std::to_string(c.tn), std::to_string(c.fn),
           fixed(c.accuracy(), 3), fixed(c.f1(), 3)});
  };
  for (const auto& s : seqs) metric_row(s.first, s.second);
  if (seqs.size() > 1) {
    m.rule();
    metric_row("all", all);
  }
  m.print(out);
  out << "\naccuracy " << fixed(all.accuracy(), 3) << ", F1 " << fixed(all.f1(), 3)
      << (probability ? " (collision when the probability > 0.5; precision "
                      : " (collision when sigmoid(logit) > 0.5; precision ")
      << fixed(all.precision(), 3) << ", recall " << fixed(all.recall(), 3) << ")\n";
  return 0;
}

}  // namespace at::cli
