#include "app/progress.h"

#include <unistd.h>

#include <cstdio>

namespace at::app {

bool stderr_is_tty() {
  return isatty(fileno(stderr)) != 0;
}

bool show_progress(bool tty, bool progress_flag, bool no_progress_flag) {
  return (tty || progress_flag) && !no_progress_flag;
}

Progress::Progress(std::ostream& os, bool tty, bool enabled, std::string label, int64_t total,
                   std::string unit)
    : os_(os),
      tty_(tty),
      enabled_(enabled && total > 0),
      label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total) {}

void Progress::update(int64_t done) {
  if (!enabled_) return;
  if (tty_) {
    constexpr int kWidth = 30;
    const int fill = int(done * kWidth / total_);
    os_ << "\r" << label_ << " [" << std::string(size_t(fill), '#')
        << std::string(size_t(kWidth - fill), ' ') << "] " << done << "/" << total_ << std::flush;
    drawn_ = true;
    return;
  }
  const int64_t step = done * 10 / total_;  // a plain line per 10%
  if (step == last_step_ || (step == 0 && done != total_)) return;
  last_step_ = step;
  os_ << label_ << ": " << done << "/" << total_ << " " << unit_ << "\n" << std::flush;
}

void Progress::finish() {
  if (enabled_ && tty_ && drawn_) os_ << "\n" << std::flush;
  drawn_ = false;
}

}  // namespace at::app
