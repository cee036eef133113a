#pragma once
/// Object-centred impedance control (paper eq. 25): the feedback wrench that pulls the table
/// toward the shared plan. Called by the impedance block and by the hand-written Figure 8 loop
/// of tools/bench (figure8_direct.hpp), so that both compute the same equation.

#include "planar_kinematics.hpp"

namespace tandem::phri {

/// u_c,imp = K_p (x_c,d - x_c) + K_d (x_c,d' - x_c') (eq. 25) with K_p = diag(stiffness)
/// (N m/rad, N/m, N/m) and K_d = diag(damping) (N m s/rad, N s/m, N s/m). Poses are (rad, m, m),
/// velocities (rad/s, m/s, m/s), the wrench (N m, N, N), inertial. The heading error is wrapped
/// to [-pi, pi] (wrap_angle), so that a heading that has turned through a full circle is not
/// pulled back.
inline Vector3 impedance_wrench(const Vector3& stiffness, const Vector3& damping,
                                const Vector3& pose_desired, const Vector3& velocity_desired,
                                const Vector3& pose, const Vector3& velocity) {
  Vector3 error = pose_desired - pose;
  error(0) = wrap_angle(error(0));
  return stiffness.cwiseProduct(error) + damping.cwiseProduct(velocity_desired - velocity);
}

}  // namespace tandem::phri
