#pragma once
/// Effort sharing by input decomposition (paper section 3.2-3.3, eq. 3, 9, 11, 12, 15, 17) and
/// the agreement indicator of the role allocation (eq. 19).
///
/// Two parts:
/// - the general N-agent math, for construction and tests: the complete grasp matrix G of N
///   planar-force grasps, its Moore-Penrose pseudo-inverse G+ and a basis of Ker(G). These use
///   dynamic sizes and allocate; never call them in output() or update().
/// - the dyad fast path (human i = 1, robot i = 2) with fixed-size types, used in the step loop:
///   it does not allocate.
///
/// Conventions as in planar_kinematics.hpp: a wrench is (torque N m, fx N, fy N) in the inertial
/// frame I; agent i applies a planar force u~_i (fx, fy, N, frame I) at its grasp point; r_ic is
/// the vector from the grasp point to the object's origin in the object frame C (m).
///
/// The paper writes G = diag{G_1, ..., G_N}, but with eq. 3 (u_c = sum G_i u~_i) and eq. 11
/// (G^T is 4 x 3) G is the horizontal concatenation [G_1 ... G_N], 3 x 2N; that is what is
/// built here.

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "planar_kinematics.hpp"

namespace tandem::phri {

using Vector4 = Eigen::Vector4d;
using Matrix4 = Eigen::Matrix4d;
using Matrix34 = Eigen::Matrix<double, 3, 4>;
using Matrix43 = Eigen::Matrix<double, 4, 3>;

// ---------------------------------------------------------------------------------------------
// General N-agent form (allocates)

/// The complete grasp matrix G = [G_1 ... G_N] (3 x 2N) of N planar-force grasps `grasps`
/// (r_ic, m) of an object at heading phi (rad): u_c = G u~ (eq. 3, 6).
inline Eigen::MatrixXd grasp_matrix(double phi, std::span<const Vector2> grasps) {
  Eigen::MatrixXd g(3, 2 * static_cast<Eigen::Index>(grasps.size()));
  for (std::size_t i = 0; i < grasps.size(); ++i)
    g.block<3, 2>(0, 2 * static_cast<Eigen::Index>(i)) = partial_grasp_matrix(phi, grasps[i]);
  return g;
}

/// diag(R, ..., R) (2N x 2N) for N agents: maps the stacked applied forces from the object
/// frame C to the inertial frame I (eq. 12, 15).
inline Eigen::MatrixXd block_rotation(double phi, int agents) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(2 * agents, 2 * agents);
  const Matrix2 r = rotation(phi);
  for (int i = 0; i < agents; ++i) d.block<2, 2>(2 * i, 2 * i) = r;
  return d;
}

/// Singular values of `m` below this are taken as zero when `tolerance` is negative:
/// max(rows, cols) * machine epsilon * the largest singular value (the usual choice).
inline double default_rank_tolerance(const Eigen::JacobiSVD<Eigen::MatrixXd>& svd,
                                     Eigen::Index rows, Eigen::Index cols) {
  const double largest = svd.singularValues().size() > 0 ? svd.singularValues()(0) : 0.0;
  return static_cast<double>(std::max(rows, cols)) * std::numeric_limits<double>::epsilon() *
         largest;
}

/// The Moore-Penrose pseudo-inverse of `m` (cols x rows) by SVD, for any rank. Applied to a
/// desired external wrench it gives the minimum-norm applied forces (eq. 9 with lambda = 0).
/// Singular values at or below `tolerance` (negative: default_rank_tolerance) count as zero.
inline Eigen::MatrixXd pseudo_inverse(const Eigen::MatrixXd& m, double tolerance = -1.0) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const double tol = tolerance < 0.0 ? default_rank_tolerance(svd, m.rows(), m.cols()) : tolerance;
  Eigen::VectorXd inverse_sigma = svd.singularValues();
  for (Eigen::Index i = 0; i < inverse_sigma.size(); ++i)
    inverse_sigma(i) = inverse_sigma(i) > tol ? 1.0 / inverse_sigma(i) : 0.0;
  return svd.matrixV() * inverse_sigma.asDiagonal() * svd.matrixU().transpose();
}

/// An orthonormal basis of Ker(m) (cols x nullity), by SVD: the right singular vectors whose
/// singular values are at or below `tolerance` (negative: default_rank_tolerance). Its columns
/// are the Ker_j(G) of eq. 9; internal (squeeze) forces that leave u_c unchanged.
inline Eigen::MatrixXd null_space_basis(const Eigen::MatrixXd& m, double tolerance = -1.0) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double tol = tolerance < 0.0 ? default_rank_tolerance(svd, m.rows(), m.cols()) : tolerance;
  Eigen::Index rank = 0;
  for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i)
    if (svd.singularValues()(i) > tol) ++rank;
  return svd.matrixV().rightCols(m.cols() - rank);
}

// ---------------------------------------------------------------------------------------------
// Dyad fast path (fixed size, no allocation)

/// The dyad's complete grasp matrix G = [G_1 G_2] (3 x 4); its transpose is eq. 11.
inline Matrix34 dyad_grasp_matrix(double phi, const Vector2& r1c, const Vector2& r2c) {
  Matrix34 g;
  g << partial_grasp_matrix(phi, r1c), partial_grasp_matrix(phi, r2c);
  return g;
}

/// G+ = G^T (G G^T)^-1 (4 x 3) of a dyad's grasp matrix of full row rank 3, which it has for
/// every phi whenever the two grasp points differ (r1c != r2c, see dyad_grasps_valid).
inline Matrix43 dyad_pseudo_inverse(const Matrix34& g) {
  const Matrix3 ggt = g * g.transpose();
  return g.transpose() * ggt.inverse();
}

/// diag(R, R) (4 x 4): the stacked applied forces from frame C to frame I.
inline Matrix4 dyad_rotation(double phi) {
  Matrix4 d = Matrix4::Zero();
  const Matrix2 r = rotation(phi);
  d.topLeftCorner<2, 2>() = r;
  d.bottomRightCorner<2, 2>() = r;
  return d;
}

/// The null-space basis of eq. 12 in frame I: diag(R, R) [0 1 0 -1]^T, the two agents pushing
/// against each other along y^C. It spans Ker(G) when both grasp points lie on one line
/// parallel to y^C (r1c_x == r2c_x), which dyad_grasps_valid checks.
inline Vector4 dyad_null_space(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {-s, c, s, -c};
}

/// Largest difference of the x^C components of r1c and r2c (m) accepted as "on one line
/// parallel to y^C".
inline constexpr double kGraspLineTolerance = 1.0e-9;

/// True if the dyad's grasps make eq. 12 the null space of G: the grasp points differ along
/// y^C and lie on one line parallel to it (the table's long axis, docs/design.md,
/// "Table geometry").
inline bool dyad_grasps_valid(const Vector2& r1c, const Vector2& r2c) {
  return std::abs(r1c.x() - r2c.x()) <= kGraspLineTolerance &&
         std::abs(r1c.y() - r2c.y()) > kGraspLineTolerance;
}

/// The result of the dyad's sharing strategy and policy for one desired wrench.
struct DyadShares {
  Vector4 applied;          ///< u~ = u~_bal + lambda Ker(G) (eq. 9): human (fx, fy), robot, N, I
  Vector4 balanced;         ///< u~_bal = G+ u^_c, the min-norm solution (eq. 9, lambda = 0), I
  Vector4 balanced_object;  ///< u~_bal^C = diag(R, R)^T u~_bal (eq. 15), frame C
  double lambda = 0.0;      ///< eq. 17, N

  /// The human's balanced share along y^C, N: the sign of the expected direction of eq. 19.
  double expected_human_y() const { return balanced_object(1); }
};

/// The dyad's effort sharing (eq. 9, 11, 12, 15, 17): desired external wrench `wrench`
/// (u^_c: N m, N, N, frame I), object heading `phi` (rad), policy parameter `alpha`
/// (-1 minimum robot effort, 0 balanced, 1 maximum robot effort), grasps r1c (human) and r2c
/// (robot), m, which must satisfy dyad_grasps_valid. G u~ = u^_c for every alpha.
inline DyadShares share_effort(const Vector3& wrench, double phi, double alpha, const Vector2& r1c,
                               const Vector2& r2c) {
  DyadShares shares;
  shares.balanced = dyad_pseudo_inverse(dyad_grasp_matrix(phi, r1c, r2c)) * wrench;
  const Matrix2 rt = rotation(phi).transpose();
  shares.balanced_object.head<2>() = rt * shares.balanced.head<2>();
  shares.balanced_object.tail<2>() = rt * shares.balanced.tail<2>();
  shares.lambda = -alpha * shares.balanced_object(1);
  shares.applied = shares.balanced + shares.lambda * dyad_null_space(phi);
  return shares;
}

// ---------------------------------------------------------------------------------------------
// Role allocation

/// The agreement indicator xi of eq. 19: 0 if the estimated human force along y^C `human` is
/// non-zero and its sign differs from the sign of the expected force `expected` (N); 1
/// otherwise (silence, or a push in the expected direction). An expected force of exactly 0
/// has sign 0, so any non-zero human force then counts as disagreement, as eq. 19 is written.
inline int agreement_indicator(double human, double expected) {
  const auto sign = [](double v) { return (v > 0.0) - (v < 0.0); };
  const int s = sign(human);
  return s != 0 && s != sign(expected) ? 0 : 1;
}

}  // namespace tandem::phri
