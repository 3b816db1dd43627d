// autotiler eval GRAPH --weights DIR --dataset DIR: collision accuracy and F1 over a
// labelled frame folder (HiMax layout), per-frame raw outputs on stdout and in a CSV.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <ostream>

#include "app/csv.h"
#include "app/metrics.h"
#include "app/progress.h"
#include "app/session.h"
#include "cli/args.h"
#include "cli/common.h"

namespace at::cli {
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
  bool summary = false, no_progress = false, progress = false;
  a.positional("GRAPH", "graph file (docs/graph-format.md)", &graph);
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
      "      --dataset ../shared/himax-dev --csv himax.csv\n");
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
  app::Session session;
  if (int rc = load_graph(graph, mode, &session.graph, err); rc >= 0) return rc;
  if (!app::run_session(so, err, &session)) return 1;
  const Graph& g = session.graph;
  const std::vector<app::Frame>& frames = session.frames;

  std::map<std::string, size_t> seq_index;  // sequence -> position in seqs (first-seen order)
  std::vector<std::pair<std::string, app::Confusion>> seqs;
  app::Confusion all;
  Table t({"frame", "label", "steering", "collision", "probability", "predicted"});
  for (size_t i = 0; i < frames.size(); ++i) {
    const app::Frame& f = frames[i];
    const app::Inference& r = session.run.frames[i];
    const double prob = app::collision_probability(r.out.collision, session.heads.collision_frac);
    const bool pred = prob > 0.5;
    all.add(pred, f.label == 1);
    auto it = seq_index.find(f.sequence);
    if (it == seq_index.end()) {
      it = seq_index.emplace(f.sequence, seqs.size()).first;
      seqs.push_back({f.sequence, {}});
    }
    seqs[it->second].second.add(pred, f.label == 1);
    t.row({f.name, std::to_string(f.label), std::to_string(r.out.steering),
           std::to_string(r.out.collision), fixed(prob, 6), pred ? "1" : "0"});
    if (session.csv.is_open())
      app::csv_row(
          session.csv.stream(),
          {f.sequence, f.name.substr(f.sequence.empty() ? 0 : f.sequence.size() + 1),
           std::to_string(f.label), std::to_string(r.out.steering), std::to_string(r.out.collision),
           fixed(std::ldexp(double(r.out.steering), -session.heads.steering_frac), 6),
           fixed(prob, 6), pred ? "1" : "0"});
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
      << " (collision when sigmoid(logit) > 0.5; precision " << fixed(all.precision(), 3)
      << ", recall " << fixed(all.recall(), 3) << ")\n";
  return 0;
}

}  // namespace at::cli
