// The drone as the braking analysis needs it, read from a URDF file with urdfdom: mass and
// pitch inertia from the links' <inertial>, rotor positions from the rotor joints, thrust
// limits from the rotor joints' <limit effort= (N) velocity= (rad/s)>, and the documented
// extra parameters from an <explore_quadrotor> element (see crazyflie2.urdf).
#pragma once

#include <string>

namespace at::explore {

struct QuadrotorParams {
  std::string name;
  double mass_kg = 0;
  double iyy = 0;  // pitch inertia about the centre, kg m^2
  int rotors = 0;
  double arm_m = 0;        // centre to rotor axis
  double pitch_arm_m = 0;  // lever of a rotor's thrust about the pitch axis
  double rotor_thrust_max_n = 0;
  double rotor_speed_max = 0;  // rad/s
  double drag_xy = 0;          // kg/rad: F = -drag_xy * (sum of rotor speeds) * v
  double thrust_a2 = 0, thrust_a1 = 0, thrust_a0 = 0;  // thrust(PWM) per rotor, N
  double speed_b1 = 0, speed_b0 = 0;                   // rotor speed(PWM), rad/s
  double motor_tau_s = 0;
  double attitude_margin = 0;
  double max_tilt_rad = 0;

  // Rotor speed (rad/s) that gives a rotor thrust (N), through the PWM maps.
  double rotor_speed(double thrust_n) const;
};

// The built-in Crazyflie 2.0 + PULP-Shield description (autotiler/explore/crazyflie2.urdf).
const char* default_urdf();
constexpr const char kDefaultUrdfName[] = "crazyflie2.urdf";

// text: the URDF document; name: for messages ("name: error: ...").
bool parse_quadrotor_urdf(const std::string& text, const std::string& name, QuadrotorParams* out,
                          std::string* err);

}  // namespace at::explore
