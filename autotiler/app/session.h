// The set-up `eval` and `stream` share, from a loaded graph to every frame's outputs: the
// graph's heads (map_outputs), the frames (a labelled dataset or a plain frame folder), the
// weights, the CSV file opened with its header, then the frames run on the target
// (run_frames) with a progress display on the diagnostics stream, where every error of
// theirs goes too.
//
//   app::SessionOptions o;
//   o.label = "eval";
//   o.frames_dir = dataset;
//   o.labelled = true;
//   if (!app::set_target("emu", &o, err)) return 2;
//   app::Session s;
//   ... load the graph into s.graph ...
//   if (!app::run_session(o, err, &s)) return 1;   // s.frames[i], s.run.frames[i]
//   ... app::csv_row(s.csv, ...) ...
//   if (!app::close_csv(o, &s, err)) return 1;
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
  std::string steering_output = "steering", collision_output = "collision";  // the heads
};

struct Session {
  Graph graph;  // loaded by the command
  OutputMap heads;
  std::vector<Frame> frames;
  ref::WeightSet weights;
  std::ofstream csv;  // open when a CSV file was asked for
  FramesRun run;      // run.frames[i] is frames[i]'s
};

// The target named `name` (ref, host, emu); false with the command's message on diag.
bool set_target(const std::string& name, SessionOptions* opt, std::ostream& diag);

bool run_session(const SessionOptions& opt, std::ostream& diag, Session* s);

// Flushes the CSV file, when there is one; false with the message on diag.
bool close_csv(const SessionOptions& opt, Session* s, std::ostream& diag);

}  // namespace at::app
