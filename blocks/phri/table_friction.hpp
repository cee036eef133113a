#pragma once
/// Coulomb friction of a table sliding on its feet (paper section 5.1: 14 N in total).
///
/// Regularised, not switched: f = -F v / sqrt(|v|^2 + v_eps^2). An exact Coulomb law needs
/// stick/slip events with zero-crossing detection, which a fixed-tick runtime does not have;
/// the regularised law is smooth, tends to the Coulomb force for |v| >> v_eps, and makes the
/// plant stiff near rest (slope F / v_eps), which CVODE BDF handles. The rotational part is
/// the same law with the torque of the feet's friction about the centre.

#include <cmath>

#include "planar_kinematics.hpp"

namespace tandem::phri {

/// Friction parameters: force F (N), torque T (N m), regularisation speeds.
struct TableFriction {
  double force = 14.0;          ///< N, total Coulomb force at the feet
  double torque = 13.3;         ///< N m, about the centre (14 N x 0.95 m feet radius)
  double speed_epsilon = 0.01;  ///< m/s
  double rate_epsilon = 0.01;   ///< rad/s

  /// The friction wrench f_c of eq. 1 (opposes the motion: M x'' + f_c = u_c), N m and N.
  Vector3 wrench(const Vector3& velocity) const {
    Vector3 f;
    f(0) = torque * velocity(0) / std::hypot(velocity(0), rate_epsilon);
    const double speed = std::hypot(velocity(1), velocity(2), speed_epsilon);
    f.tail<2>() = force * velocity.tail<2>() / speed;
    return f;
  }
};

}  // namespace tandem::phri
