#include "explore/braking.h"

#include <algorithm>
#include <cmath>

namespace at::explore {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

struct Derived {
  double hover_rotor;   // N per rotor to hover level
  double usable_total;  // N, all rotors, after the attitude margin
  double theta_b;       // braking pitch
  double brake_rotor;   // N per rotor while braking level at theta_b
  double k_brake;       // 1/s
};

Derived derive(const QuadrotorParams& q) {
  Derived d;
  const double w = q.mass_kg * kGravity;
  d.hover_rotor = w / q.rotors;
  d.usable_total = q.rotors * q.rotor_thrust_max_n * (1 - q.attitude_margin);
  const double theta_thrust = std::acos(std::min(1.0, w / d.usable_total));
  d.theta_b = std::min(q.max_tilt_rad, theta_thrust);
  d.brake_rotor = w / std::cos(d.theta_b) / q.rotors;
  d.k_brake = q.drag_xy * q.rotors * q.rotor_speed(d.brake_rotor) / q.mass_kg;
  return d;
}

// Largest pitch acceleration about a collective of f_rotor per rotor: half the rotors up,
// half down, by the same amount, within [0, max].
double alpha_max(const QuadrotorParams& q, double f_rotor) {
  const double df = std::min(q.rotor_thrust_max_n - f_rotor, f_rotor);
  return q.rotors * df * q.pitch_arm_m / q.iyy;
}

}  // namespace

BrakingResult brake_analytic(const QuadrotorParams& q, double v0) {
  BrakingResult r;
  r.v0 = v0;
  const Derived d = derive(q);
  const double k_cruise = q.drag_xy * q.rotors * q.rotor_speed(d.hover_rotor) / q.mass_kg;
  const double theta_c = std::atan(k_cruise * v0 / kGravity);
  r.cruise_pitch_deg = theta_c * kRadToDeg;
  r.brake_pitch_deg = d.theta_b * kRadToDeg;
  const double a_b = kGravity * std::tan(d.theta_b);
  r.decel_mps2 = a_b;
  r.drag_per_s = d.k_brake;
  // The manoeuvre starts from about hover thrust per rotor.
  r.alpha_max = alpha_max(q, d.hover_rotor);
  const double t_a = 2 * std::sqrt((theta_c + d.theta_b) / r.alpha_max) + q.motor_tau_s;
  r.attitude_time_s = t_a;
  // Phase A: for tau_motor nothing changes (cruise: net force 0); then the pitch follows
  // the bang-bang profile theta(t) and the thrust holds altitude within the usable thrust,
  // so the horizontal acceleration is known in closed form along the way; v and x are its
  // integrals (midpoint rule on a fine grid: the integrand has no elementary primitive).
  const double t_rot = t_a - q.motor_tau_s;
  double v_a = v0, d_a = v0 * q.motor_tau_s;
  const int steps = 400;
  const double h = t_rot / steps;
  for (int i = 0; i < steps && v_a > 0; ++i) {
    const double tm = (i + 0.5) * h;  // pitch, positive nose up (braking)
    const double half = t_rot / 2, swing = theta_c + d.theta_b;
    const double up = tm < half ? r.alpha_max * tm * tm / 2
                                : swing - r.alpha_max * (t_rot - tm) * (t_rot - tm) / 2;
    const double pitch = up - theta_c;
    const double thrust = std::min(q.mass_kg * kGravity / std::cos(pitch), d.usable_total);
    const double k = pitch > 0 ? d.k_brake : k_cruise;
    const double acc = -thrust * std::sin(pitch) / q.mass_kg - k * v_a;
    d_a += (v_a + 0.5 * acc * h) * h;
    v_a += acc * h;
  }
  if (v_a <= 0) {
    r.time_s = t_a;
    r.distance_m = d_a;
    return r;
  }
  // Phase B.
  double t_b, d_b;
  if (d.k_brake > 1e-12) {
    t_b = std::log(1 + d.k_brake * v_a / a_b) / d.k_brake;
    d_b = (v_a - a_b * t_b) / d.k_brake;
  } else {
    t_b = v_a / a_b;
    d_b = v_a * v_a / (2 * a_b);
  }
  r.time_s = t_a + t_b;
  r.distance_m = d_a + d_b;
  return r;
}

BrakingSim brake_simulate(const QuadrotorParams& q, double v0) {
  BrakingSim s;
  s.dt = 2e-5;
  const Derived d = derive(q);
  const double m = q.mass_kg, w = m * kGravity, lp = q.pitch_arm_m;
  const double f_max = q.rotor_thrust_max_n;
  const double target = -d.theta_b;  // nose up: thrust tilted backwards
  // Start in steady cruise: thrust tilted forward just enough to balance the drag.
  double theta = 0;
  for (int i = 0; i < 50; ++i) {  // fixed point: drag depends on the thrust it balances
    const double f = w / std::cos(theta) / q.rotors;
    const double k = q.drag_xy * q.rotors * q.rotor_speed(f) / m;
    theta = std::atan(k * v0 / kGravity);
  }
  double x = 0, z = 0, vx = v0, vz = 0, rate = 0;
  double f_front = w / std::cos(theta) / q.rotors, f_rear = f_front;
  // Attitude: the bang-bang pitch profile of the analytic model as a reference (its
  // acceleration commanded one rotor time constant early, as the thrust lags by that much),
  // tracked by a PD loop on angle and rate.
  const double alpha = alpha_max(q, d.hover_rotor);
  const double swing = theta - target;  // > 0: the nose comes up by this much
  const double t_half = std::sqrt(swing / alpha);
  auto ref_acc = [&](double tt) { return tt < t_half ? -alpha : tt < 2 * t_half ? alpha : 0.0; };
  auto ref_rate = [&](double tt) {
    return tt < t_half ? -alpha * tt : tt < 2 * t_half ? -alpha * (2 * t_half - tt) : 0.0;
  };
  auto ref_angle = [&](double tt, double theta0) {
    if (tt < t_half) return theta0 - alpha * tt * tt / 2;
    if (tt < 2 * t_half) return target + alpha * (2 * t_half - tt) * (2 * t_half - tt) / 2;
    return target;
  };
  const double theta_start = theta;
  const double wn = 1.0 / (3 * q.motor_tau_s);  // tracking loop well below the rotor lag
  double t = 0, next_sample = 0;
  const double usable_rotor = d.usable_total / q.rotors;
  while (t < 5.0) {
    if (t >= next_sample - 1e-12) {
      s.trace.push_back({t, x, vx, theta * kRadToDeg});
      next_sample += 5e-3;
    }
    const double tr = t - q.motor_tau_s;  // the reference, delayed by the rotor lag
    const double torque =
        q.iyy * (ref_acc(t) + wn * wn * (ref_angle(std::max(tr, 0.0), theta_start) - theta) +
                 2 * wn * (ref_rate(std::max(tr, 0.0)) - rate));
    // Attitude first (as flight controllers mix): the pitch differential is granted, the
    // collective gets what is left.
    const double df = std::clamp(torque / (q.rotors * lp), -f_max / 2, f_max / 2);
    const double want = (w - m * 5.0 * vz) / std::max(0.2, std::cos(theta)) / q.rotors;
    const double coll =
        std::clamp(std::min(usable_rotor, want), std::fabs(df), f_max - std::fabs(df));
    // Positive pitch (nose down) needs the rear rotors above the front ones.
    const double cmd_rear = coll + df, cmd_front = coll - df;
    f_rear += (cmd_rear - f_rear) * s.dt / q.motor_tau_s;
    f_front += (cmd_front - f_front) * s.dt / q.motor_tau_s;
    const double thrust = (q.rotors / 2) * (f_rear + f_front);
    const double sum_speed = (q.rotors / 2) * (q.rotor_speed(f_rear) + q.rotor_speed(f_front));
    const double ax = (thrust * std::sin(theta) - q.drag_xy * sum_speed * vx) / m;
    const double az = (thrust * std::cos(theta) - q.drag_xy * sum_speed * vz) / m - kGravity;
    const double acc = (q.rotors / 2) * (f_rear - f_front) * lp / q.iyy;
    // Semi-implicit Euler.
    vx += ax * s.dt;
    vz += az * s.dt;
    rate += acc * s.dt;
    x += vx * s.dt;
    z += vz * s.dt;
    theta += rate * s.dt;
    t += s.dt;
    if (vx <= 0) break;
  }
  s.trace.push_back({t, x, std::max(vx, 0.0), theta * kRadToDeg});
  s.result.v0 = v0;
  s.result.time_s = t;
  s.result.distance_m = x;
  s.result.cruise_pitch_deg = s.trace.front().pitch_deg;
  s.result.brake_pitch_deg = d.theta_b * kRadToDeg;
  s.result.altitude_change_m = z;
  return s;
}

}  // namespace at::explore
