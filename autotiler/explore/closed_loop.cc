#include "explore/closed_loop.h"

#include <cmath>
#include <limits>

namespace at::explore {

int frames_to_detect(const FilterSpec& f) {
  double p = f.p0;
  for (int k = 1; k <= 1000; ++k) {
    p = (1 - f.alpha) * p + f.alpha * f.c_obstacle;
    if (p > f.threshold) return k;
  }
  return 0;
}

double detection_latency(double fps, int frames) {
  return (frames + 1) / fps;
}

ClosedLoop make_closed_loop(const QuadrotorParams& q, const FilterSpec& f) {
  ClosedLoop c;
  c.drone = &q;
  c.filter = f;
  c.frames = frames_to_detect(f);
  return c;
}

double ClosedLoop::stop_distance(double speed, double fps) const {
  if (frames == 0) return std::numeric_limits<double>::infinity();
  return speed * detection_latency(fps, frames) + brake_analytic(*drone, speed).distance_m;
}

bool ClosedLoop::stops_in_time(double speed, double fps, double range) const {
  return stop_distance(speed, fps) <= range;
}

double ClosedLoop::min_fps(double speed, double range) const {
  const double slack = range - brake_analytic(*drone, speed).distance_m;
  if (frames == 0 || slack <= 0) return std::numeric_limits<double>::infinity();
  return speed * (frames + 1) / slack;
}

double ClosedLoop::max_safe_speed(double fps, double range) const {
  // stop_distance grows with the speed: bisection.
  double lo = 0, hi = 1;
  while (hi < 100 && stops_in_time(hi, fps, range)) hi *= 2;
  if (hi >= 100) return hi;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stops_in_time(mid, fps, range) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace at::explore
