#include "app/control.h"

#include <algorithm>

namespace at::app {

Command CommandFilter::step(double c, double q) {
  const double a = params_.alpha;
  Command k;
  k.collision = c;
  k.steering = std::clamp(q, -1.0, 1.0);  // as DroNet's controller: the angle stays in range
  p_ = (1 - a) * p_ + a * c;
  s_ = (1 - a) * s_ + a * k.steering;
  k.p = p_;
  k.s = s_;
  k.stop = p_ > params_.stop_threshold;
  k.velocity = k.stop ? 0.0 : params_.v_max * (1 - p_);
  k.yaw = 1.5707963267948966 * s_;  // pi / 2
  return k;
}

}  // namespace at::app
