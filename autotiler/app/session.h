// The set-up `eval` and `stream` share, from a loaded graph to every frame's outputs: the
// graph's heads (map_outputs), the frames (a labelled dataset or a plain frame folder), the
// weights, the CSV file opened with its header, then the frames run on the target
// (run_frames) with a progress display on the diagnostics stream.
//
//   app::SessionOptions o;
//   o.label = "eval";
//   o.frames_dir = dataset;
//   o.labelled = true;
//   app::Session s;
//   if (!app::run_session(g, o, err_stream, &s, &e)) ...;   // s.frames[i], s.run.frames[i]
#pragma once

#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "app/dataset.h"
#include "app/engine.h"
#include "ir/graph.h"
#include "ref/weights.h"

namespace at::app {

struct SessionOptions {
  std::string label;  // the command's name, as the progress display shows it
  Target target = Target::kRef;
  std::string frames_dir;
  bool labelled = false;  // a labelled dataset (load_dataset), else a frame folder
  std::string csv;        // empty: no CSV file
  std::vector<std::string> csv_header;
  FramesOptions run;  // weights_dir and on_progress are set by run_session
  std::string weights_dir;
  bool progress = true;  // false: no progress display
  bool tty = false;      // the diagnostics stream is a terminal
};

struct Session {
  OutputMap heads;
  std::vector<Frame> frames;
  ref::WeightSet weights;
  std::ofstream csv;  // open when a CSV file was asked for
  FramesRun run;      // run.frames[i] is frames[i]'s
};

bool run_session(const Graph& g, const SessionOptions& opt, std::ostream& diag, Session* s,
                 std::string* err);

}  // namespace at::app
