#pragma once
/// The robot's wrist force/torque sensor and grasp flange as a stiff spring-damper between the
/// gripper and the table's grasp point (docs/design.md, "Coupling"). Called by the wrist_sensor
/// block and by the hand-written Figure 8 loop of tools/bench.

#include "planar_kinematics.hpp"

namespace tandem::phri {

/// w = K (x_g - x_2) + D (x_g' - x_2'), with x_2, x_2' the table's grasp pose and velocity
/// (eq. 4-5) and x_g the gripper pose; the heading error is wrapped. w is both the wrench the
/// robot applies to the table and what the sensor measures (u_2,m of eq. 20, 21).
struct WristSensorModel {
  Vector3 stiffness;  ///< diagonal of K (N m/rad, N/m, N/m)
  Vector3 damping;    ///< diagonal of D (N m s/rad, N s/m, N s/m)
  Vector2 grasp;      ///< r_2c, m

  /// w (N m, N, N, inertial) for the gripper's and the table's poses (rad, m, m) and
  /// velocities (rad/s, m/s, m/s).
  Vector3 wrench(const Vector3& gripper_pose, const Vector3& gripper_velocity,
                 const Vector3& table_pose, const Vector3& table_velocity) const {
    const Vector3 x2 = grasp_pose(table_pose, grasp);
    const Vector3 x2_rate = grasp_velocity(table_pose, table_velocity, grasp);
    Vector3 stretch = gripper_pose - x2;
    stretch(0) = wrap_angle(stretch(0));
    return stiffness.cwiseProduct(stretch) + damping.cwiseProduct(gripper_velocity - x2_rate);
  }
};

}  // namespace tandem::phri
