#pragma once
/// Parameters shared by the controller blocks of Figure 8 (inverse_dynamics, impedance,
/// human_estimator, admittance, effort_metrics): the table's mass and friction, the grasps and
/// the rendered robot admittance, with the paper's numbers (section 5.1) as defaults and their
/// documentation for `tandem blocks`. Built on phri_parameters.hpp's fixed-size readers.

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "../parameter_helpers.hpp"
#include "phri_parameters.hpp"
#include "planar_kinematics.hpp"
#include "table_friction.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// The diagonal of a diagonal gain parameter: 3 finite numbers >= 0, or `fallback` if absent.
inline Vector3 non_negative_diagonal(const Parameters& p, const char* name,
                                     const Vector3& fallback) {
  const Vector3 d = fixed_vector<3>(p, name, fallback);
  for (int i = 0; i < 3; ++i)
    if (!(d(i) >= 0.0) || !std::isfinite(d(i)))
      p.fail(name, "element " + std::to_string(i) + " must be a non-negative number, got " +
                       blocks::format_number(d(i)));
  return d;
}

/// A positive finite number, or `fallback` if absent.
inline double positive_number(const Parameters& p, const char* name, double fallback) {
  const double v = p.number(name, fallback);
  if (!(v > 0.0) || !std::isfinite(v))
    p.fail(name, "must be positive, got " + blocks::format_number(v));
  return v;
}

/// Default grasps r_ic (m, object frame, from the grasp point to the object's origin): the two
/// short ends of a 1.7 m table (DESIGN "Table geometry"); y^C points from human to robot.
inline Vector2 default_grasp_human() { return {0.0, 0.9}; }
inline Vector2 default_grasp_robot() { return {0.0, -0.9}; }
/// Table inertia diag(13.5 kg m^2, 44 kg, 44 kg) (section 5.1).
inline Vector3 default_table_mass() { return {13.5, 44.0, 44.0}; }
/// Rendered robot mass diag(0.4 kg m^2, 20 kg, 20 kg) and damping diag(10 N m s/rad, 100 N s/m,
/// 100 N s/m) of eq. 21 (section 5.1).
inline Vector3 default_robot_mass() { return {0.4, 20.0, 20.0}; }
inline Vector3 default_robot_damping() { return {10.0, 100.0, 100.0}; }

inline Vector2 read_grasp_human(const Parameters& p) {
  return fixed_vector<2>(p, "grasp_human", default_grasp_human());
}
inline Vector2 read_grasp_robot(const Parameters& p) {
  return fixed_vector<2>(p, "grasp_robot", default_grasp_robot());
}
/// diag M_c from `mass`.
inline Vector3 read_table_mass(const Parameters& p) {
  return positive_vector<3>(p, "mass", default_table_mass());
}
/// diag M_r from `robot_mass` and diag D_r from `robot_damping`.
inline Vector3 read_robot_mass(const Parameters& p) {
  return positive_vector<3>(p, "robot_mass", default_robot_mass());
}
inline Vector3 read_robot_damping(const Parameters& p) {
  return non_negative_diagonal(p, "robot_damping", default_robot_damping());
}

/// The table's friction f_c of eq. 1 from `friction_force`, `friction_torque`, `friction_speed`
/// and `friction_rate` (defaults: TableFriction's, section 5.1).
inline TableFriction read_table_friction(const Parameters& p) {
  const TableFriction d;
  TableFriction f;
  f.force = p.number("friction_force", d.force);
  if (!(f.force >= 0.0) || !std::isfinite(f.force))
    p.fail("friction_force", "must be a non-negative force in N");
  f.torque = p.number("friction_torque", d.torque);
  if (!(f.torque >= 0.0) || !std::isfinite(f.torque))
    p.fail("friction_torque", "must be a non-negative torque in N m");
  f.speed_epsilon = positive_number(p, "friction_speed", d.speed_epsilon);
  f.rate_epsilon = positive_number(p, "friction_rate", d.rate_epsilon);
  return f;
}

/// Documentation of the grasp parameters.
inline ParameterDoc grasp_human_doc() {
  return {"grasp_human", "vector", "[0, 0.9]",
          "r_1c: from the human's grasp point to the table's origin, table frame, m"};
}
inline ParameterDoc grasp_robot_doc() {
  return {"grasp_robot", "vector", "[0, -0.9]",
          "r_2c: from the robot's grasp point to the table's origin, table frame, m"};
}
/// Documentation of `mass` and the friction parameters of read_table_friction().
inline std::vector<ParameterDoc> table_parameter_docs() {
  return {{"mass", "vector", "[13.5, 44, 44]", "diagonal of M_c: kg m^2, kg, kg (eq. 1)"},
          {"friction_force", "number", "14", "Coulomb friction force at the feet, N"},
          {"friction_torque", "number", "13.3", "Coulomb friction torque about the centre, N m"},
          {"friction_speed", "number", "0.01", "regularisation speed of the force, m/s"},
          {"friction_rate", "number", "0.01", "regularisation rate of the torque, rad/s"}};
}
/// Documentation of the rendered admittance of eq. 21.
inline std::vector<ParameterDoc> robot_admittance_docs() {
  return {{"robot_mass", "vector", "[0.4, 20, 20]", "diagonal of M_r: kg m^2, kg, kg (eq. 21)"},
          {"robot_damping", "vector", "[10, 100, 100]",
           "diagonal of D_r: N m s/rad, N s/m, N s/m (eq. 21)"}};
}

}  // namespace tandem::phri
