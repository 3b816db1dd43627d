// Braking of a quadrotor flying level at speed v0 when the stop command arrives, in the
// longitudinal plane (Mahony, Kumar, Corke, IEEE RAM 2012: thrust along the body axis,
// gravity, rigid-body pitch dynamics; plus Foerster 2015's linear rotor drag).
//
// Analytic model, two phases:
//  A. attitude: from the cruise pitch theta_c (thrust balancing drag at v0) to the braking
//     pitch theta_b, with the largest pitch acceleration the rotors allow (bang-bang),
//     t_A = 2 sqrt((theta_c + theta_b) / alpha_max) + tau_motor; the deceleration is taken
//     to grow linearly from 0 to a_b + k v0 over t_A.
//  B. braking at theta_b, thrust holding altitude: dv/dt = -(a_b + k v),
//     a_b = g tan(theta_b), theta_b = min(max tilt, acos(m g / usable thrust)),
//     k = drag_xy * (sum of rotor speeds) / m; closed form t_B = ln(1 + k v_A / a_b) / k,
//     d_B = (v_A - a_b t_B) / k.
// The simulation integrates the same plant with rotor lag, per-rotor thrust saturation and
// a saturated attitude controller, as an independent check of the closed forms.
#pragma once

#include <vector>

#include "explore/quadrotor.h"

namespace at::explore {

constexpr double kGravity = 9.81;

struct BrakingResult {
  double v0 = 0;
  double time_s = 0;
  double distance_m = 0;
  double cruise_pitch_deg = 0;
  double brake_pitch_deg = 0;
  double decel_mps2 = 0;         // a_b, thrust part only
  double drag_per_s = 0;         // k during phase B
  double attitude_time_s = 0;    // t_A
  double alpha_max = 0;          // rad/s^2
  double altitude_change_m = 0;  // simulation only
};

BrakingResult brake_analytic(const QuadrotorParams& q, double v0);

struct SimSample {
  double t, x, v, pitch_deg;
};
struct BrakingSim {
  BrakingResult result;
  std::vector<SimSample> trace;  // every 5 ms
  double dt = 0;
};
BrakingSim brake_simulate(const QuadrotorParams& q, double v0);

}  // namespace at::explore
