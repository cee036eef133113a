#pragma once
/// The robot's admittance-type force control (eq. 21), one step of its integration. Called by
/// the admittance block and by the hand-written Figure 8 loop of tools/bench.

#include "planar_kinematics.hpp"

namespace tandem::phri {

/// M_r x_2'' + D_r x_2' = u_2 - u_2,m with u_2 = (0, command) (eq. 21), M_r, D_r diagonal, in
/// the full grasp pose x_2 = (phi, x, y), inertial. Integrated with semi-implicit (symplectic)
/// Euler at period h:
///   v[k+1] = v[k] + h M_r^-1 (u_2[k] - u_2,m[k] - D_r v[k]),   x[k+1] = x[k] + h v[k+1],
/// stable for h < 2 min(M_r / D_r).
struct AdmittanceControl {
  Vector3 mass;     ///< diagonal of M_r (kg m^2, kg, kg)
  Vector3 damping;  ///< diagonal of D_r (N m s/rad, N s/m, N s/m)

  /// Advances the commanded grasp pose (rad, m, m) and velocity (rad/s, m/s, m/s) by h (s)
  /// under the commanded force `command` (N) and the measured wrench `measured` (N m, N, N).
  void step(double h, const Vector2& command, const Vector3& measured, Vector3& pose,
            Vector3& velocity) const {
    Vector3 force = -measured;
    force.tail<2>() += command;
    velocity = velocity + h * (force - damping.cwiseProduct(velocity)).cwiseQuotient(mass);
    pose += h * velocity;
  }
};

}  // namespace tandem::phri
