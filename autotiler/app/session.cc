#include "app/session.h"

#include "app/csv.h"
#include "app/progress.h"

namespace at::app {

bool run_session(const Graph& g, const SessionOptions& opt, std::ostream& diag, Session* s,
                 std::string* err) {
  if (!map_outputs(g, &s->heads, err) ||
      !(opt.labelled ? load_dataset(opt.frames_dir, &s->frames, err)
                     : list_frames(opt.frames_dir, &s->frames, err)) ||
      !ref::load_weights(g, opt.weights_dir, &s->weights, err) ||
      !open_csv(opt.csv, opt.csv_header, &s->csv, err))
    return false;
  std::vector<std::string> paths;
  for (const Frame& f : s->frames) paths.push_back(f.path);
  FramesOptions fo = opt.run;
  fo.weights_dir = opt.weights_dir;
  Progress progress(diag, opt.tty, opt.progress, opt.label, int64_t(s->frames.size()));
  fo.on_progress = [&](int64_t done) { progress.update(done); };
  const bool ok = run_frames(opt.target, g, s->weights, s->heads, paths, fo, &s->run, err);
  progress.finish();
  return ok;
}

}  // namespace at::app
