// Progress of a long run, on the diagnostics stream only (never mixed into results):
// a redrawn bar when that stream is a terminal, otherwise a plain line about every 10%.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

namespace at::app {

// Whether the process's stderr is a terminal.
bool stderr_is_tty();

class Progress {
 public:
  // enabled = false prints nothing (--no-progress, or tests).
  Progress(std::ostream& os, bool tty, bool enabled, std::string label, int64_t total);
  void update(int64_t done);  // done frames out of total
  void finish();              // ends the bar's line

 private:
  std::ostream& os_;
  bool tty_, enabled_;
  std::string label_;
  int64_t total_, last_step_ = -1;
  bool drawn_ = false;
};

}  // namespace at::app
