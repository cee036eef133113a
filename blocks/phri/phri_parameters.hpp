#pragma once
/// Fixed-size vector parameters of the phri blocks (poses, grasps, diagonal gains), read with a
/// length check so that a wrong size is reported where it was written.

#include <stdexcept>

#include "course_path.hpp"
#include "planar_kinematics.hpp"
#include "tandem/parameters.hpp"

namespace tandem::phri {

/// A parameter of exactly N numbers, or `fallback` when absent.
template <int N>
Eigen::Matrix<double, N, 1> fixed_vector(const Parameters& p, const char* name,
                                         const Eigen::Matrix<double, N, 1>& fallback) {
  const Eigen::VectorXd v = p.vector(name, fallback);
  if (v.size() != N)
    p.fail(name, "expected " + std::to_string(N) + " numbers, got " + std::to_string(v.size()));
  return v;
}

/// A required parameter of exactly N numbers.
template <int N>
Eigen::Matrix<double, N, 1> fixed_vector(const Parameters& p, const char* name) {
  const Eigen::VectorXd v = p.vector(name);
  if (v.size() != N)
    p.fail(name, "expected " + std::to_string(N) + " numbers, got " + std::to_string(v.size()));
  return v;
}

/// A parameter of N positive numbers (masses, gains, stiffnesses).
template <int N>
Eigen::Matrix<double, N, 1> positive_vector(const Parameters& p, const char* name,
                                            const Eigen::Matrix<double, N, 1>& fallback) {
  const Eigen::Matrix<double, N, 1> v = fixed_vector<N>(p, name, fallback);
  if ((v.array() <= 0).any()) p.fail(name, "every element must be positive");
  return v;
}

/// The course of parameter `parking` (rows x m, y m, phi rad: start, parking configurations,
/// end), shared by the plan and the simulated human.
inline CoursePath read_course(const Parameters& p) {
  const Eigen::MatrixXd rows = p.matrix("parking");
  if (rows.cols() != 3 || rows.rows() < 2)
    p.fail("parking", "expected at least two rows of (x, y, phi)");
  try {
    return CoursePath(rows);
  } catch (const std::invalid_argument& e) {
    p.fail("parking", e.what());
  }
}

}  // namespace tandem::phri
