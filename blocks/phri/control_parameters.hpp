#pragma once
/// Parameters shared by the controller and plant blocks of Figure 8 (table, inverse_dynamics,
/// human_estimator, admittance): the table's mass and friction and the rendered robot
/// admittance, with the paper's numbers (section 5.1) as defaults. Each is declared in one
/// place, `declare_xxx(d)` in the block's declare(), and read with `read_xxx(p)`. The grasps
/// are in phri_parameters.hpp.

#include <Eigen/Core>
#include <vector>

#include "phri_parameters.hpp"
#include "planar_kinematics.hpp"
#include "table_friction.hpp"
#include "tandem/block_declaration.hpp"
#include "tandem/parameters.hpp"

namespace tandem::phri {

/// Declares the table of eq. 1: `mass` (diag M_c; inertia diag(13.5 kg m^2, 44 kg, 44 kg),
/// section 5.1) and its friction f_c, `friction_force`, `friction_torque`, `friction_speed`,
/// `friction_rate` (defaults: TableFriction's).
inline void declare_table(BlockDeclaration& d) {
  const TableFriction friction;
  d.vector("mass")
      .default_value(std::vector<double>{13.5, 44.0, 44.0})
      .unit("kg m^2, kg, kg")
      .size(3)
      .positive()
      .doc("diagonal of M_c (eq. 1)");
  d.number("friction_force")
      .default_value(friction.force)
      .unit("N")
      .non_negative()
      .doc("Coulomb friction force at the feet");
  d.number("friction_torque")
      .default_value(friction.torque)
      .unit("N m")
      .non_negative()
      .doc("Coulomb friction torque about the centre");
  d.number("friction_speed")
      .default_value(friction.speed_epsilon)
      .unit("m/s")
      .positive()
      .doc("regularisation speed of the force");
  d.number("friction_rate")
      .default_value(friction.rate_epsilon)
      .unit("rad/s")
      .positive()
      .doc("regularisation rate of the torque");
}

/// diag M_c from `mass` (declare_table).
inline Vector3 read_table_mass(const Parameters& p) { return fixed_vector<3>(p, "mass"); }

/// The table's friction f_c of eq. 1 (declare_table).
inline TableFriction read_table_friction(const Parameters& p) {
  TableFriction f;
  f.force = p.number("friction_force");
  f.torque = p.number("friction_torque");
  f.speed_epsilon = p.number("friction_speed");
  f.rate_epsilon = p.number("friction_rate");
  return f;
}

/// Declares the rendered robot admittance of eq. 21: `robot_mass` (diag M_r, default
/// diag(0.4 kg m^2, 20 kg, 20 kg)) and `robot_damping` (diag D_r, default diag(10 N m s/rad,
/// 100 N s/m, 100 N s/m)), section 5.1.
inline void declare_robot_admittance(BlockDeclaration& d) {
  d.vector("robot_mass")
      .default_value(std::vector<double>{0.4, 20.0, 20.0})
      .unit("kg m^2, kg, kg")
      .size(3)
      .positive()
      .doc("diagonal of M_r (eq. 21)");
  d.vector("robot_damping")
      .default_value(std::vector<double>{10.0, 100.0, 100.0})
      .unit("N m s/rad, N s/m, N s/m")
      .size(3)
      .non_negative()
      .doc("diagonal of D_r (eq. 21)");
}

/// diag M_r from `robot_mass` and diag D_r from `robot_damping` (declare_robot_admittance).
inline Vector3 read_robot_mass(const Parameters& p) { return fixed_vector<3>(p, "robot_mass"); }
inline Vector3 read_robot_damping(const Parameters& p) {
  return fixed_vector<3>(p, "robot_damping");
}

}  // namespace tandem::phri
