#pragma once
/// Planar rigid-body kinematics of an object grasped at points (paper section 3.1, eq. 2-5, 11).
/// A pose is (phi, x, y): heading in rad, position in m, inertial frame I. A wrench is
/// (torque N m, fx N, fy N). A grasp is described by r_ic, the vector from the grasp point to
/// the object's origin in the object frame C (m), as in eq. 11.

#include <Eigen/Core>
#include <cmath>

namespace tandem::phri {

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Matrix2 = Eigen::Matrix2d;
using Matrix3 = Eigen::Matrix3d;
using Matrix32 = Eigen::Matrix<double, 3, 2>;

/// Rotation R of frame C with respect to I by angle phi (rad).
inline Matrix2 rotation(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Matrix2 r;
  r << c, -s, s, c;
  return r;
}

/// Angle wrapped to [-pi, pi] (std::remainder: an odd multiple of pi may give either end).
/// The same bits as std::remainder(angle, 2 pi), which is slow, for the angles of a step: within
/// [-pi, pi] the angle itself, within one turn of it angle -+ 2 pi, which is exact there
/// (Sterbenz: both lie within a factor of two of each other), so equal to remainder's exact
/// result; std::remainder beyond.
inline double wrap_angle(double angle) {
  constexpr double kPi = M_PI, kTwoPi = 2.0 * M_PI;
  if (angle >= -kPi && angle <= kPi) return angle;
  if (angle > kPi && angle < 9.0) return angle - kTwoPi;  // 9 < 3 pi: remainder's quotient is 1
  if (angle < -kPi && angle > -9.0) {
    const double wrapped = angle + kTwoPi;
    return wrapped == 0.0 ? -0.0 : wrapped;  // remainder's zero has the sign of the angle
  }
  return std::remainder(angle, kTwoPi);
}

/// Position of the grasp point in I: x_i = [x_c, y_c] - R r_ic (eq. 4).
inline Vector2 grasp_position(const Vector3& pose, const Vector2& r_ic) {
  return pose.tail<2>() - rotation(pose(0)) * r_ic;
}

/// Partial grasp matrix G_i (3 x 2) for a planar force at the grasp point: the object wrench
/// it produces, u_c = G_i f (eq. 3); its transpose is agent i's block of eq. 11.
inline Matrix32 partial_grasp_matrix(double phi, const Vector2& r_ic) {
  const Vector2 rr = rotation(phi) * r_ic;
  Matrix32 g;
  g << rr(1), -rr(0), 1.0, 0.0, 0.0, 1.0;
  return g;
}

/// Grasp matrix for a full wrench (torque, fx, fy) at a rigid grasp (3 x 3): its transpose
/// maps the object's velocity to the grasp point's pose velocity (eq. 5 with the heading row).
inline Matrix3 full_grasp_matrix(double phi, const Vector2& r_ic) {
  Matrix3 g = Matrix3::Identity();
  g.block<3, 2>(0, 1) = partial_grasp_matrix(phi, r_ic);
  return g;
}

/// Pose of the grasp point (heading of the object, position of eq. 4).
inline Vector3 grasp_pose(const Vector3& pose, const Vector2& r_ic) {
  Vector3 p;
  p << pose(0), grasp_position(pose, r_ic);
  return p;
}

/// Pose velocity of the grasp point, G_i^T x_c' (eq. 5, full pose).
inline Vector3 grasp_velocity(const Vector3& pose, const Vector3& velocity, const Vector2& r_ic) {
  return full_grasp_matrix(pose(0), r_ic).transpose() * velocity;
}

/// The velocity-product part of the grasp point's acceleration, (d/dt G_i^T) x_c' (rad/s^2,
/// m/s^2): x_i'' = G_i^T x_c'' + this. For x_i = p_c - R r_ic it is phi'^2 R r_ic.
inline Vector3 grasp_acceleration_bias(const Vector3& pose, const Vector3& velocity,
                                       const Vector2& r_ic) {
  Vector3 bias = Vector3::Zero();
  bias.tail<2>() = velocity(0) * velocity(0) * (rotation(pose(0)) * r_ic);
  return bias;
}

}  // namespace tandem::phri
