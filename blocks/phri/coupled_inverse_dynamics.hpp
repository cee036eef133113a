#pragma once
/// The inverse dynamics of the table (eq. 1) together with the robot's rendered admittance
/// (eq. 21) seen through a rigid grasp: the feedforward wrench of eq. 24. Called by the
/// inverse_dynamics block and by the hand-written Figure 8 loop of tools/bench.

#include "planar_kinematics.hpp"
#include "table_friction.hpp"

namespace tandem::phri {

/// Eq. 24 for the combined robot-table system (docs/design.md, "Coupling"). With a rigid grasp the
/// robot's grasp pose follows the table, x_2' = G_2^T x_c' and x_2'' = G_2^T x_c'' + b
/// (eq. 4-5), and the admittance of eq. 21 makes the robot push on the table with
/// u_2 - M_r x_2'' - D_r x_2'. Adding that to eq. 1 gives
///   M = M_c + G_2 M_r G_2^T,   f = f_c(x_c,d') + G_2 (D_r G_2^T x_c,d' + M_r b),
///   u_c,dyn = M x_c,d'' + f,
/// G_2 the full (3 x 3) grasp matrix at the measured heading, b = phi'^2 R r_2c evaluated, like
/// f, at the desired velocity (eq. 24's M(x_c, x_c,d'), f(x_c, x_c,d')).
struct CoupledInverseDynamics {
  Vector3 mass;  ///< diagonal of M_c (kg m^2, kg, kg)
  TableFriction friction;
  Vector2 grasp_robot;    ///< r_2c, m
  Vector3 robot_mass;     ///< diagonal of M_r (kg m^2, kg, kg)
  Vector3 robot_damping;  ///< diagonal of D_r (N m s/rad, N s/m, N s/m)

  /// u_c,dyn (N m, N, N, inertial) for the measured pose x_c (rad, m, m) and the desired
  /// velocity x_c,d' (rad/s, m/s, m/s) and acceleration x_c,d'' (rad/s^2, m/s^2, m/s^2).
  Vector3 wrench(const Vector3& pose, const Vector3& velocity, const Vector3& acceleration) const {
    const Matrix3 g = full_grasp_matrix(pose(0), grasp_robot);
    const Vector3 bias = grasp_acceleration_bias(pose, velocity, grasp_robot);
    const Vector3 grasp_velocity = g.transpose() * velocity;
    const Vector3 grasp_acceleration = g.transpose() * acceleration + bias;
    // M x'' + f = M_c x'' + f_c + G_2 (M_r (G_2^T x'' + b) + D_r G_2^T x').
    const Vector3 robot =
        robot_mass.cwiseProduct(grasp_acceleration) + robot_damping.cwiseProduct(grasp_velocity);
    return mass.cwiseProduct(acceleration) + friction.wrench(velocity) + g * robot;
  }
};

}  // namespace tandem::phri
