#include "explore/closed_loop.h"

#include <cmath>
#include <limits>

namespace at {
namespace explore {

int FramesToDetect(const FilterSpec& f) {
  double p = f.p0;
  for (int k = 1; k <= 1000; ++k) {
    p = (1 - f.alpha) * p + f.alpha * f.c_obstacle;
    if (p > f.threshold) return k;
  }
  return 0;
}

double DetectionLatency(double fps, int frames) {
  return (frames + 1) / fps;
}

ClosedLoop MakeClosedLoop(const QuadrotorParams& q, const FilterSpec& f) {
  ClosedLoop c;
  c.drone = &q;
  c.filter = f;
  c.frames = FramesToDetect(f);
  return c;
}

double ClosedLoop::StopDistance(double speed, double fps) const {
  if (frames == 0) return std::numeric_limits<double>::infinity();
  return speed * DetectionLatency(fps, frames) + BrakeAnalytic(*drone, speed).distance_m;
}

bool ClosedLoop::StopsInTime(double speed, double fps, double range) const {
  return StopDistance(speed, fps) <= range;
}

double ClosedLoop::MinFps(double speed, double range) const {
  const double slack = range - BrakeAnalytic(*drone, speed).distance_m;
  if (frames == 0 || slack <= 0) return std::numeric_limits<double>::infinity();
  return speed * (frames + 1) / slack;
}

double ClosedLoop::MaxSafeSpeed(double fps, double range) const {
  // StopDistance grows with the speed: bisection.
  double lo = 0, hi = 1;
  while (hi < 100 && StopsInTime(hi, fps, range)) hi *= 2;
  if (hi >= 100) return hi;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (StopsInTime(mid, fps, range) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace explore
}  // namespace at
