#include "app/session.h"

#include "app/csv.h"
#include "app/progress.h"

namespace at::app {

bool set_target(const std::string& name, SessionOptions* opt, std::ostream& diag) {
  if (parse_target(name, &opt->target)) return true;
  diag << "autotiler " << opt->label << ": unknown target '" << name
       << "' (expected ref, host or emu)\n";
  return false;
}

bool run_session(const SessionOptions& opt, std::ostream& diag, Session* s) {
  const Graph& g = s->graph;
  std::string e;
  if (!map_outputs(g, &s->heads, &e, opt.steering_output, opt.collision_output) ||
      !(opt.labelled ? load_dataset(opt.frames_dir, &s->frames, &e)
                     : list_frames(opt.frames_dir, &s->frames, &e)) ||
      !ref::load_weights(g, opt.weights_dir, &s->weights, &e) ||
      !open_csv(opt.csv, opt.csv_header, &s->csv, &e)) {
    diag << e;
    return false;
  }
  std::vector<std::string> paths;
  for (const Frame& f : s->frames) paths.push_back(f.path);
  FramesOptions fo = opt.run;
  fo.weights_dir = opt.weights_dir;
  Progress progress(diag, opt.tty, opt.progress, opt.label, int64_t(s->frames.size()));
  fo.on_progress = [&](int64_t done) { progress.update(done); };
  const bool ok = run_frames(opt.target, g, s->weights, s->heads, paths, fo, &s->run, &e);
  progress.finish();
  if (!ok) diag << e;
  return ok;
}

bool close_csv(const SessionOptions& opt, Session* s, std::ostream& diag) {
  if (!s->csv.is_open() || s->csv.flush()) return true;
  diag << opt.csv << ": error: cannot write the CSV file\n";
  return false;
}

}  // namespace at::app
