// The timing of a camera-fed inference loop with double-buffered acquisition, as the
// generated main loop runs it (app_main_emit.h):
//
//   enqueue capture of frame 0
//   for k = 0, 1, ...:
//     wait until frame k is in L2
//     enqueue capture of frame k + 1                            <- overlaps the inference
//     copy frame k to the network input and infer              (T_k seconds, copy included)
//     send the results over SPI                                (T_o, not overlapped)
// (With one frame buffer the loop queues the capture after the copy: camera-bound, the
// measured period is then 1/F plus the copy, which this model leaves out.)
//
// The camera model (the emulator's HiMax device, runtime/emu/camera.h): a capture takes one
// frame period 1/F from the moment it is enqueued with the sensor idle; captures never
// overlap, so at most F frames per second arrive. Then frame k's inference starts at
//   s_0 = 1/F,  s_(k+1) = max(s_k + T_k + T_o, s_k + 1/F)
// and the steady rate is min(F, 1 / (T + T_o)): camera-bound when T + T_o < 1/F,
// compute-bound otherwise. Only the first frame's acquisition is not overlapped.
#pragma once

#include <cstdint>
#include <vector>

namespace at::app {

struct FrameTiming {
  double capture_start = 0, capture_end = 0;  // seconds from the start of the loop
  double infer_start = 0, infer_end = 0;
  double result = 0;  // results sent (after the SPI transfer)
};

class AcquisitionModel {
 public:
  // camera_fps > 0; overhead = T_o, the non-overlapped time per frame (SPI send), seconds.
  AcquisitionModel(double camera_fps, double overhead_s);
  // Adds the next frame, whose inference took compute_s seconds; returns its timing.
  const FrameTiming& add(double compute_s);

  const std::vector<FrameTiming>& frames() const { return frames_; }
  // Results per second in steady state: (n - 1) / (result_(n-1) - result_0) for n >= 2,
  // 1 / result_0 for one frame, 0 for none.
  double achieved_fps() const;
  // Whether the loop waited for the camera more often than the camera waited for it.
  bool camera_bound() const { return camera_waits_ * 2 > int64_t(frames_.size()) - 1; }
  double period() const { return 1.0 / fps_; }

 private:
  double fps_, overhead_;
  double next_capture_end_ = 0;  // when the frame being captured is in L2
  int64_t camera_waits_ = 0;
  std::vector<FrameTiming> frames_;
};

}  // namespace at::app
