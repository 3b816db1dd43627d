#include "explore/quadrotor.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>

namespace at::explore {

double QuadrotorParams::rotor_speed(double thrust_n) const {
  // Invert thrust = a2 c^2 + a1 c + a0 for the PWM command c, then the speed line.
  double c = 0;
  if (thrust_a2 > 0) {
    const double disc = thrust_a1 * thrust_a1 - 4 * thrust_a2 * (thrust_a0 - thrust_n);
    c = (-thrust_a1 + std::sqrt(std::max(0.0, disc))) / (2 * thrust_a2);
  }
  return speed_b1 * std::max(0.0, c) + speed_b0;
}

namespace {

struct Extra {
  const char* attr;
  double QuadrotorParams::*field;
  double scale;
};
constexpr Extra kExtras[] = {
    {"drag_xy", &QuadrotorParams::drag_xy, 1},
    {"thrust_map_a2", &QuadrotorParams::thrust_a2, 1},
    {"thrust_map_a1", &QuadrotorParams::thrust_a1, 1},
    {"thrust_map_a0", &QuadrotorParams::thrust_a0, 1},
    {"speed_map_b1", &QuadrotorParams::speed_b1, 1},
    {"speed_map_b0", &QuadrotorParams::speed_b0, 1},
    {"motor_time_constant", &QuadrotorParams::motor_tau_s, 1},
    {"attitude_margin", &QuadrotorParams::attitude_margin, 1},
    {"max_tilt_deg", &QuadrotorParams::max_tilt_rad, M_PI / 180},
};

}  // namespace

bool parse_quadrotor_urdf(const std::string& text, const std::string& name, QuadrotorParams* out,
                          std::string* err) {
  auto fail = [&](const std::string& msg) {
    *err = name + ": error: " + msg;
    return false;
  };
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  if (!model) return fail("not a valid URDF document (urdfdom could not parse it)");
  QuadrotorParams q;
  q.name = model->getName();
  // Links in name order (urdfdom keeps them in a std::map), so sums are reproducible.
  for (const auto& kv : model->links_) {
    const urdf::LinkConstSharedPtr& link = kv.second;
    if (!link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    // Position of the link's centre of mass in the root frame (fixed joints, no rotation).
    double x = in.origin.position.x, z = in.origin.position.z;
    for (urdf::LinkConstSharedPtr l = link; l->parent_joint; l = l->getParent()) {
      x += l->parent_joint->parent_to_joint_origin_transform.position.x;
      z += l->parent_joint->parent_to_joint_origin_transform.position.z;
    }
    q.mass_kg += in.mass;
    q.iyy += in.iyy + in.mass * (x * x + z * z);  // about the root origin
  }
  double arm_sum = 0, lever_sum = 0;
  for (const auto& kv : model->joints_) {
    const urdf::JointSharedPtr& j = kv.second;
    if (j->type != urdf::Joint::CONTINUOUS) continue;
    if (!j->limits || j->limits->effort <= 0)
      return fail("rotor joint \"" + j->name + "\" needs <limit effort=\"max thrust in N\">");
    const urdf::Vector3& p = j->parent_to_joint_origin_transform.position;
    arm_sum += std::hypot(p.x, p.y);
    lever_sum += std::fabs(p.x);
    q.rotor_thrust_max_n =
        q.rotors == 0 ? j->limits->effort : std::min(q.rotor_thrust_max_n, j->limits->effort);
    q.rotor_speed_max = j->limits->velocity;
    ++q.rotors;
  }
  if (q.mass_kg <= 0) return fail("no link has a mass");
  if (q.iyy <= 0) return fail("the pitch inertia is zero");
  if (q.rotors < 4) return fail("expected at least 4 continuous rotor joints");
  q.arm_m = arm_sum / q.rotors;
  q.pitch_arm_m = lever_sum / q.rotors;

  TiXmlDocument doc;
  doc.Parse(text.c_str());
  const TiXmlElement* robot = doc.RootElement();
  const TiXmlElement* ex = robot ? robot->FirstChildElement("explore_quadrotor") : nullptr;
  if (!ex) return fail("missing <explore_quadrotor> (drag, thrust map, motor time constant)");
  for (const Extra& e : kExtras) {
    double v = 0;
    if (ex->QueryDoubleAttribute(e.attr, &v) != TIXML_SUCCESS)
      return fail(std::string("<explore_quadrotor> needs a numeric attribute ") + e.attr);
    q.*(e.field) = v * e.scale;
  }
  *out = q;
  return true;
}

}  // namespace at::explore
