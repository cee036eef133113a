#pragma once
/// The mobile base's three P-controllers of eq. 22 (paper section 4.2, Fig. 10). Called by the
/// base_follower block and by the hand-written Figure 8 loop of tools/bench.

#include <algorithm>

#include "planar_kinematics.hpp"

namespace tandem::phri {

/// x_b'^R = diag(K_hdg, K_dst, K_tng) (e_hdg, e_dst, e_tng) (eq. 22): with the gripper measured
/// at x_m^R in the robot frame R and desired at x_d^R = reach, e_dst and e_tng are the
/// components of x_m^R - x_d^R along and across the base's x axis, and e_hdg is the gripper's
/// heading relative to the base minus `heading`. The turn rate is clamped to max_rate and the
/// planar speed scaled down to max_speed (keeping its direction).
struct BaseFollowerLaw {
  Vector3 gains;     ///< K_hdg, K_dst, K_tng (1/s)
  Vector2 reach;     ///< x_d^R (m)
  double heading;    ///< desired gripper heading in R (rad)
  double max_speed;  ///< m/s
  double max_rate;   ///< rad/s

  /// The base velocity command in R (rad/s, m/s, m/s) for the base and gripper poses
  /// (rad, m, m), inertial.
  Vector3 command(const Vector3& base, const Vector3& gripper) const {
    const Vector2 measured = rotation(base(0)).transpose() * (gripper.tail<2>() - base.tail<2>());
    Vector3 error;
    error << wrap_angle(gripper(0) - base(0) - heading), measured - reach;
    Vector3 c = gains.cwiseProduct(error);
    c(0) = std::clamp(c(0), -max_rate, max_rate);
    const double speed = c.tail<2>().norm();
    if (speed > max_speed) c.tail<2>() *= max_speed / speed;
    return c;
  }
};

}  // namespace tandem::phri
