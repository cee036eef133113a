#pragma once
/// The human's applied force estimated from the table's motion and the robot's measured wrench
/// (eq. 20). Called by the human_estimator block and by the hand-written Figure 8 loop of
/// tools/bench.

#include <Eigen/Cholesky>

#include "planar_kinematics.hpp"
#include "table_friction.hpp"

namespace tandem::phri {

/// One estimate of eq. 20.
struct HumanForceEstimate {
  Vector2 force;   ///< u_1,est (N), inertial
  double along_y;  ///< its component along y^C, (R^T u_1,est)_y (N)
};

/// u_1,est = G_1^+ (u_c - G_2 u_2,m) (eq. 20). The external wrench on the table follows from
/// the inverse dynamics of eq. 1 on the measured motion, u_c = M_c x_c'' + f_c(x_c'); the
/// robot's share is its measured wrench seen through its rigid grasp, G_2 u_2,m (G_2 the full
/// 3 x 3 grasp matrix, since the wrist sensor also measures the torque the grasp transmits);
/// what is left is the human's, u_c,1 = G_1 u_1. The human applies only a planar force, so G_1
/// is 3 x 2 and eq. 20's inverse is the least-squares pseudo-inverse (G_1^T G_1)^-1 G_1^T: the
/// torque residual (model error, or a torque the human cannot apply) is distributed in the
/// least-squares sense.
struct HumanForceEstimator {
  Vector3 mass;  ///< diagonal of M_c (kg m^2, kg, kg)
  TableFriction friction;
  Vector2 grasp_human;  ///< r_1c, m
  Vector2 grasp_robot;  ///< r_2c, m

  /// The estimate for the measured pose (rad, m, m), velocity (rad/s, m/s, m/s), acceleration
  /// (rad/s^2, m/s^2, m/s^2) and robot wrench u_2,m (N m, N, N, inertial).
  HumanForceEstimate estimate(const Vector3& pose, const Vector3& velocity,
                              const Vector3& acceleration, const Vector3& robot) const {
    const double phi = pose(0);
    const Vector3 external = mass.cwiseProduct(acceleration) + friction.wrench(velocity);
    const Vector3 human_share = external - full_grasp_matrix(phi, grasp_robot) * robot;
    const Matrix32 g1 = partial_grasp_matrix(phi, grasp_human);
    // G_1^T G_1 = [1 + a^2, -ab; -ab, 1 + b^2] is positive definite for any grasp.
    const Matrix2 normal = g1.transpose() * g1;
    HumanForceEstimate e;
    e.force = normal.llt().solve(g1.transpose() * human_share);
    e.along_y = (rotation(phi).transpose() * e.force)(1);
    return e;
  }
};

}  // namespace tandem::phri
