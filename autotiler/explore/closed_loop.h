// From the frame rate to "does the drone stop before the obstacle".
//
// Detection latency (worst case) at frame rate f, with the network running back to back:
//   the first frame that shows the obstacle is captured up to 1/f after it appears, the
//   filtered probability p_k = (1 - a) p_(k-1) + a c_k (a = 0.7, p_0 = 0, c_k = c_obs on
//   obstacle frames) first exceeds the threshold (0.7, strict) at frame N, and each result
//   is ready one frame time 1/f after its capture:  L(f) = 1/f + (N - 1)/f + 1/f = (N+1)/f.
//   With c_obs = 1: p_1 = 0.7 is not above 0.7, p_2 = 0.91 is, so N = 2 and L = 3/f.
// The drone stops in time when v L(f) + d_brake(v) <= R, R the distance at which the
// network first sees the obstacle (the free distance unless given).
#pragma once

#include <vector>

#include "explore/braking.h"

namespace at::explore {

struct FilterSpec {
  double alpha = 0.7;
  double threshold = 0.7;
  double c_obstacle = 1.0;  // the network's raw collision probability on obstacle frames
  double p0 = 0.0;
};

// Frames until the filtered probability exceeds the threshold; 0 if it never does.
int frames_to_detect(const FilterSpec& f);
double detection_latency(double fps, int frames);

struct ClosedLoop {
  const QuadrotorParams* drone;
  FilterSpec filter;
  int frames = 2;

  double stop_distance(double speed, double fps) const;  // distance used from the obstacle's
                                                         // first sighting to standstill
  bool stops_in_time(double speed, double fps, double range) const;
  double min_fps(double speed, double range) const;  // +inf if braking alone is too long
  double max_safe_speed(double fps, double range) const;
};

ClosedLoop make_closed_loop(const QuadrotorParams& q, const FilterSpec& f);

}  // namespace at::explore
