#include "app/acquisition.h"

#include <algorithm>

namespace at::app {

AcquisitionModel::AcquisitionModel(double camera_fps, double overhead_s)
    : fps_(camera_fps), overhead_(overhead_s), next_capture_end_(1.0 / camera_fps) {}

const FrameTiming& AcquisitionModel::add(double compute_s) {
  FrameTiming f;
  const double ready = frames_.empty() ? 0.0 : frames_.back().result;  // loop free again
  f.capture_start = frames_.empty() ? 0.0 : frames_.back().infer_start;
  f.capture_end = next_capture_end_;
  if (f.capture_end > ready && !frames_.empty()) ++camera_waits_;
  f.infer_start = std::max(ready, f.capture_end);
  // The next capture is enqueued as this inference starts; the sensor is idle by then.
  next_capture_end_ = f.infer_start + 1.0 / fps_;
  f.infer_end = f.infer_start + compute_s;
  f.result = f.infer_end + overhead_;
  frames_.push_back(f);
  return frames_.back();
}

double AcquisitionModel::achieved_fps() const {
  if (frames_.empty()) return 0.0;
  if (frames_.size() == 1) return 1.0 / frames_[0].result;
  return double(frames_.size() - 1) / (frames_.back().result - frames_.front().result);
}

}  // namespace at::app
