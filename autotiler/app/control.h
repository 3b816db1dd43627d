// The DroNet command rule (DroNet, Loquercio et al., RA-L 2018; PULP-DroNet, eq. 1): the
// collision probability and the steering output are low-pass filtered,
//   p_k = (1 - a) p_(k-1) + a c_k        (c_k = sigmoid(collision logit), a = 0.7)
//   s_k = (1 - a) s_(k-1) + a clamp(q_k, -1, 1)   (q_k = steering output, real units)
// with p_0 = s_0 = 0 (start as "free way ahead, straight"), and turned into commands:
//   forward velocity v_k = v_max (1 - p_k)  [m/s], 0 when p_k > stop threshold (0.7)
//   yaw               y_k = (pi / 2) s_k     [rad], the steering angle in [-pi/2, pi/2]
// docs/app.md gives the derivation and units.
#pragma once

namespace at::app {

struct ControlParams {
  double alpha = 0.7;           // low-pass coefficient (both signals)
  double v_max = 1.0;           // forward velocity with no obstacle, m/s
  double stop_threshold = 0.7;  // stop when the filtered probability is above it
};

struct Command {
  double collision = 0;  // c_k, the raw probability
  double steering = 0;   // q_k clamped to [-1, 1]
  double p = 0;          // p_k, filtered collision probability
  double s = 0;          // s_k, filtered steering
  double velocity = 0;   // m/s
  double yaw = 0;        // rad
  bool stop = false;
};

class CommandFilter {
 public:
  explicit CommandFilter(ControlParams params = {}) : params_(params) {}
  // One frame: c = collision probability in [0, 1], q = steering output in real units.
  Command step(double c, double q);

 private:
  ControlParams params_;
  double p_ = 0, s_ = 0;
};

}  // namespace at::app
