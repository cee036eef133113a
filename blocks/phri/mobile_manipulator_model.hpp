#pragma once
/// The robot plant's equations: an omnidirectional base under velocity control carrying an arm
/// that is a stiff position servo of its gripper (paper section 5.1, Fig. 9). Called by the
/// mobile_manipulator block and by the hand-written Figure 8 loop of tools/bench.

#include <algorithm>
#include <cmath>

#include "planar_kinematics.hpp"

namespace tandem::phri {

using Vector12 = Eigen::Matrix<double, 12, 1>;

/// The state is (base pose, base velocity, gripper pose, gripper velocity), each (rad, m, m)
/// or (rad/s, m/s, m/s), inertial. The base follows its velocity command (robot frame R) with a
/// first-order lag; the gripper is a mass driven by a PD servo toward the commanded pose,
/// disturbed by the reaction of the wrench it applies to the table. The commanded gripper
/// position is clamped to the arm's workspace box in the base frame, as the arm's controller
/// would.
struct MobileManipulatorModel {
  Vector3 gripper_mass;       ///< inertia and mass of the gripper (kg m^2, kg, kg)
  Vector3 servo_stiffness;    ///< per axis, N m/rad, N/m, N/m
  Vector3 servo_damping;      ///< per axis, N m s/rad, N s/m, N s/m
  double base_time_constant;  ///< s
  Eigen::Vector4d workspace;  ///< gripper box in the base frame: x_min, x_max, y_min, y_max (m)

  /// The model with servo gains from the bandwidth `servo_frequency` (Hz) and the damping ratio
  /// `servo_damping_ratio`: per axis K = m omega^2 and D = 2 zeta omega m, omega = 2 pi f.
  static MobileManipulatorModel with_servo(const Vector3& gripper_mass, double servo_frequency,
                                           double servo_damping_ratio, double base_time_constant,
                                           const Eigen::Vector4d& workspace) {
    const double omega = 2.0 * M_PI * servo_frequency;
    return {gripper_mass, gripper_mass * omega * omega,
            gripper_mass * (2.0 * servo_damping_ratio * omega), base_time_constant, workspace};
  }

  /// A position (m, inertial) in the frame of the base at pose `base`.
  static Vector2 reach(const Vector3& base, const Vector2& position) {
    return rotation(base(0)).transpose() * (position - base.tail<2>());
  }

  /// The state's time derivative under the commanded gripper pose and velocity (inertial), the
  /// base velocity command (frame R) and the wrench the gripper applies to the table (N m, N, N).
  Vector12 derivative(const Vector12& x, const Vector3& pose_command,
                      const Vector3& velocity_command, const Vector3& base_command,
                      const Vector3& wrench) const {
    const Vector3 base = x.segment<3>(0);
    const Vector3 base_velocity = x.segment<3>(3);
    const Vector3 gripper = x.segment<3>(6);
    const Vector3 gripper_velocity = x.segment<3>(9);
    // Base: the command is in the robot frame; the state is inertial.
    Vector3 commanded = base_command;
    commanded.tail<2>() = rotation(base(0)) * commanded.tail<2>();
    // Arm: clamp the commanded gripper position to the workspace box of the base frame.
    Vector3 target = pose_command;
    const Vector2 local = reach(base, target.tail<2>());
    const Vector2 clamped(std::clamp(local(0), workspace(0), workspace(1)),
                          std::clamp(local(1), workspace(2), workspace(3)));
    target.tail<2>() = base.tail<2>() + rotation(base(0)) * clamped;
    Vector3 error = target - gripper;
    error(0) = wrap_angle(error(0));
    const Vector3 force = servo_stiffness.cwiseProduct(error) +
                          servo_damping.cwiseProduct(velocity_command - gripper_velocity) - wrench;
    Vector12 xdot;
    xdot.segment<3>(0) = base_velocity;
    xdot.segment<3>(3) = (commanded - base_velocity) / base_time_constant;
    xdot.segment<3>(6) = gripper_velocity;
    xdot.segment<3>(9) = force.cwiseQuotient(gripper_mass);
    return xdot;
  }
};

}  // namespace tandem::phri
