// Progress of a long run, on the diagnostics stream only (never mixed into results): shown
// when that stream is a terminal (a redrawn bar) or when asked for with --progress (then a
// plain line about every 10% when it is not a terminal); --no-progress silences it. Captured
// output (a file, a pipe, a test) has none unless asked for.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

namespace at::app {

// Whether the process's stderr is a terminal.
bool stderr_is_tty();
// Whether a command shows its progress: (a terminal or --progress) and not --no-progress.
bool show_progress(bool tty, bool progress_flag, bool no_progress_flag);

class Progress {
 public:
  // enabled = false prints nothing (--no-progress, or tests).
  Progress(std::ostream& os, bool tty, bool enabled, std::string label, int64_t total,
           std::string unit = "frames");
  void update(int64_t done);  // done units out of total
  void finish();              // ends the bar's line

 private:
  std::ostream& os_;
  bool tty_, enabled_;
  std::string label_, unit_;
  int64_t total_, last_step_ = -1;
  bool drawn_ = false;
};

}  // namespace at::app
