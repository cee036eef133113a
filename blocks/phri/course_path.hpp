#pragma once
/// The shared plan's geometry: a course through parking configurations (paper Figure 12).
///
/// Each leg joins two consecutive parking configurations (x, y, phi) by a cubic Hermite curve
/// whose end tangents lie along the table's long axis y^C (the table leaves and enters a
/// parking configuration moving along its long axis, as a dyad carrying it does); the heading
/// blends smoothly between the two. Legs are sampled by arc length when built; evaluation and
/// projection then only read the samples, so they do not allocate.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "nearest_sample_scan.hpp"
#include "planar_kinematics.hpp"

namespace tandem::phri {

/// A point of the course with its derivatives with respect to arc length s (m).
struct CoursePoint {
  Vector3 pose;  ///< (phi rad, x m, y m)
  Vector3 d_ds;  ///< d pose / ds (rad/m, 1, 1)
  Vector3 d2_ds2;
};

/// The planned speed along one leg, as a function of the arc length reached (m/s, m/s^2):
/// - kTrapezoidal: accelerate from `start_speed` at `acceleration`, cruise at `speed`,
///   decelerate to rest at the end of the leg at `acceleration`;
/// - kMinimumJerk: the minimum-jerk profile of a point-to-point movement (Flash and Hogan 1985;
///   observed in cooperative transport by Maeda et al. 2001, as cited in the paper's section
///   1.1) over the leg, s(t) = L p(t / T), p(q) = 10 q^3 - 15 q^4 + 6 q^5, with the same peak
///   speed `speed` (T = 15 L / (8 speed), the profile's peak being 15/8 of its mean), read at
///   the phase q where p(q) = s / L; below `start_speed` at the leg's start it asks for
///   `start_speed`, so that a table at rest there is asked to move. `acceleration` is unused.
struct SpeedProfile {
  enum class Shape { kTrapezoidal, kMinimumJerk };
  double speed = 0.5;
  double acceleration = 0.3;
  double start_speed = 0.05;
  Shape shape = Shape::kTrapezoidal;

  /// Planned speed at arc length s of a leg of length `length`, and its derivative d/ds.
  void at(double s, double length, double& v, double& dv_ds) const {
    s = std::clamp(s, 0.0, length);
    if (shape == Shape::kMinimumJerk) return minimum_jerk_at(s, length, v, dv_ds);
    const double rising = std::sqrt(start_speed * start_speed + 2.0 * acceleration * s);
    const double falling = std::sqrt(2.0 * acceleration * (length - s));
    if (speed <= rising && speed <= falling) {
      v = speed;
      dv_ds = 0.0;
    } else if (rising <= falling) {
      v = rising;
      dv_ds = acceleration / rising;
    } else {
      v = falling;
      dv_ds = falling > 1e-9 ? -acceleration / falling : 0.0;
    }
  }

  /// The phase q in [0, 1] of the minimum-jerk profile where p(q) = fraction. p increases
  /// monotonically on [0, 1]: Newton's steps, each kept inside a bracket that halves when a
  /// step would leave it, reach rounding in a few iterations (50 halvings did the same at ten
  /// times the cost, the largest part of a Figure 8 tick).
  static double minimum_jerk_phase(double fraction) {
    if (!(fraction > 0.0)) return 0.0;
    if (!(fraction < 1.0)) return 1.0;
    double low = 0.0, high = 1.0;
    double q = fraction;  // p(q) ~ q near the middle; the bracket corrects the ends
    for (int i = 0; i < 60; ++i) {
      const double p = q * q * q * (10.0 + q * (-15.0 + 6.0 * q)) - fraction;
      if (p == 0.0) return q;
      (p < 0.0 ? low : high) = q;
      const double slope = 30.0 * q * q * (1.0 - q) * (1.0 - q);
      double next = slope > 0.0 ? q - p / slope : 0.5 * (low + high);
      if (!(next > low && next < high)) next = 0.5 * (low + high);
      if (std::abs(next - q) <= 1e-15 || high - low <= 1e-15) return next;
      q = next;
    }
    return q;
  }

 private:
  void minimum_jerk_at(double s, double length, double& v, double& dv_ds) const {
    const double duration = 15.0 * length / (8.0 * speed);  // s
    const double q = minimum_jerk_phase(s / length);
    // ds/dt = (L/T) 30 q^2 (1-q)^2; dv/ds = (dv/dt) / v = 2 (1 - 2q) / (T q (1 - q)).
    v = length / duration * 30.0 * q * q * (1.0 - q) * (1.0 - q);
    const bool starting = q < 0.5 && v < start_speed;
    if (starting) {
      v = start_speed;
      dv_ds = 0.0;
      return;
    }
    const double q_1q = q * (1.0 - q);
    dv_ds = q_1q > 1e-12 ? 2.0 * (1.0 - 2.0 * q) / (duration * q_1q) : 0.0;
  }
};

/// A course of legs between parking configurations.
class CoursePath {
 public:
  /// `parking` rows are (x m, y m, phi rad); at least two rows. `samples` per leg.
  explicit CoursePath(const Eigen::MatrixXd& parking, int samples = 600) {
    if (parking.rows() < 2 || parking.cols() != 3)
      throw std::invalid_argument("a course needs at least two parking configurations (x, y, phi)");
    for (Eigen::Index i = 0; i + 1 < parking.rows(); ++i)
      legs_.push_back(make_leg(parking, i, samples));
  }

  int legs() const { return static_cast<int>(legs_.size()); }
  double length(int leg) const { return legs_[leg].s.back(); }
  double total_length() const {
    double total = 0;
    for (const auto& leg : legs_) total += leg.s.back();
    return total;
  }

  /// The course at arc length s of `leg` (clamped to the leg).
  CoursePoint at(int leg, double s) const {
    const Leg& l = legs_[leg];
    s = std::clamp(s, 0.0, l.s.back());
    const auto it = std::upper_bound(l.s.begin(), l.s.end(), s);
    const std::size_t k =
        std::min<std::size_t>(std::max<std::ptrdiff_t>(it - l.s.begin(), 1), l.s.size() - 1);
    const double w = (s - l.s[k - 1]) / std::max(l.s[k] - l.s[k - 1], 1e-12);
    CoursePoint p;
    p.pose = (1 - w) * l.pose[k - 1] + w * l.pose[k];
    p.d_ds = (1 - w) * l.d_ds[k - 1] + w * l.d_ds[k];
    p.d2_ds2 = (1 - w) * l.d2_ds2[k - 1] + w * l.d2_ds2[k];
    return p;
  }

  /// Arc length on `leg` of the point closest to `position`, searched near `guess` (m):
  /// progress along the course is local, so a window of samples usually suffices; the whole
  /// leg is searched when the window holds no sample within 0.25 m.
  /// The last call's answer is kept: the blocks ask the same question twice a tick (a
  /// plan's output and its update, a human's perception and its progress).
  double project(int leg, const Vector2& position, double guess) const {
    if (leg == last_.leg && position.x() == last_.x && position.y() == last_.y &&
        guess == last_.guess)
      return last_.result;
    const double s = project_anew(leg, position, guess);
    last_ = {leg, position.x(), position.y(), guess, s};
    return s;
  }

  /// What project() computes, by one scan of the samples in order and nothing kept: the
  /// plain form the fast one must equal bit for bit (tests/test_phri_fast_paths.cpp).
  double project_in_order(int leg, const Vector2& position, double guess) const {
    return project_anew(leg, position, guess, &CoursePath::closest_in_order);
  }
  /// What project() computes on a processor without AVX2, anew (for the same test).
  double project_without_avx2(int leg, const Vector2& position, double guess) const {
    return project_anew(leg, position, guess, &CoursePath::closest_without_avx2);
  }

 private:
  struct Leg {
    std::vector<double> s;
    std::vector<Vector3> pose, d_ds, d2_ds2;
    std::vector<double> x, y;  ///< the samples' positions, apart, for closest()
  };
  /// The question project() answered last and its answer (leg -1: none yet).
  struct Projection {
    int leg = -1;
    double x = 0, y = 0, guess = 0, result = 0;
  };

  using Closest = std::ptrdiff_t (*)(const Leg&, const Vector2&, std::ptrdiff_t, std::ptrdiff_t,
                                     double&);

  double project_anew(int leg, const Vector2& position, double guess,
                      Closest closest = &CoursePath::closest) const {
    const Leg& l = legs_[leg];
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(l.s.size());
    const std::ptrdiff_t centre = std::lower_bound(l.s.begin(), l.s.end(), guess) - l.s.begin();
    double best_distance = 1e300;
    std::ptrdiff_t best = closest(l, position, std::max<std::ptrdiff_t>(0, centre - 40),
                                  std::min<std::ptrdiff_t>(n - 1, centre + 80), best_distance);
    // Far from the guess (a table placed anywhere, or pushed off the course): search the leg.
    if (best_distance > 0.25 * 0.25) best = closest(l, position, 0, n - 1, best_distance);
    // Refine on the chord to the better neighbour.
    double s = l.s[best];
    for (const std::ptrdiff_t other : {best - 1, best + 1}) {
      if (other < 0 || other >= n) continue;
      const Vector2 a = l.pose[best].tail<2>(), b = l.pose[other].tail<2>();
      const Vector2 ab = b - a;
      const double t =
          std::clamp((position - a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
      if (t > 0) {
        s = l.s[best] + t * (l.s[other] - l.s[best]);
        break;
      }
    }
    return s;
  }

  /// Index of the sample in [first, last] closest to `position`, and its squared distance.
  static std::ptrdiff_t closest_in_order(const Leg& l, const Vector2& position,
                                         std::ptrdiff_t first, std::ptrdiff_t last,
                                         double& best_distance) {
    std::ptrdiff_t best = first;
    best_distance = 1e300;
    for (std::ptrdiff_t k = first; k <= last; ++k) {
      const double d = (l.pose[k].tail<2>() - position).squaredNorm();
      if (d < best_distance) {
        best_distance = d;
        best = k;
      }
    }
    return best;
  }

  /// closest_in_order()'s answer, faster.
  static std::ptrdiff_t closest(const Leg& l, const Vector2& position, std::ptrdiff_t first,
                                std::ptrdiff_t last, double& best_distance) {
    static const bool avx2 = processor_has_avx2();
    return closest_lanes(l, position, first, last, best_distance, avx2);
  }
  static std::ptrdiff_t closest_without_avx2(const Leg& l, const Vector2& position,
                                             std::ptrdiff_t first, std::ptrdiff_t last,
                                             double& best_distance) {
    return closest_lanes(l, position, first, last, best_distance, false);
  }

  /// closest() with the lanes in AVX2 when `avx2` (the processor has it), else in SSE2.
  static std::ptrdiff_t closest_lanes(const Leg& l, const Vector2& position, std::ptrdiff_t first,
                                      std::ptrdiff_t last, double& best_distance,
                                      [[maybe_unused]] bool avx2) {
    // Four running minima, each over every fourth sample, so that the comparisons do not wait
    // on each other; then the least of them, the lowest index among equals: the first sample
    // at the smallest distance, as one scan in order finds it.
    const double px = position.x(), py = position.y();
    const double* x = l.x.data();
    const double* y = l.y.data();
    double lane_distance[4] = {1e300, 1e300, 1e300, 1e300};
    std::ptrdiff_t lane_best[4] = {first, first, first, first};
    std::ptrdiff_t k = first;
#if defined(TANDEM_NEAREST_SAMPLE_AVX2)
    k = avx2 ? scan_nearest_lanes_avx2(x, y, px, py, first, last, lane_distance, lane_best)
             : scan_nearest_lanes_sse2(x, y, px, py, first, last, lane_distance, lane_best);
#elif defined(__SSE2__)
    k = scan_nearest_lanes_sse2(x, y, px, py, first, last, lane_distance, lane_best);
#else
    for (; k + 3 <= last; k += 4) {
      for (int lane = 0; lane < 4; ++lane) {
        const double dx = x[k + lane] - px, dy = y[k + lane] - py;
        const double d = dx * dx + dy * dy;
        const bool better = d < lane_distance[lane];
        lane_distance[lane] = better ? d : lane_distance[lane];
        lane_best[lane] = better ? k + lane : lane_best[lane];
      }
    }
#endif
    for (; k <= last; ++k) {
      const double dx = x[k] - px, dy = y[k] - py;
      const double d = dx * dx + dy * dy;
      if (d < lane_distance[0] || (d == lane_distance[0] && k < lane_best[0])) {
        lane_distance[0] = d;
        lane_best[0] = k;
      }
    }
    std::ptrdiff_t best = lane_best[0];
    best_distance = lane_distance[0];
    for (int lane = 1; lane < 4; ++lane)
      if (lane_distance[lane] < best_distance ||
          (lane_distance[lane] == best_distance && lane_best[lane] < best)) {
        best_distance = lane_distance[lane];
        best = lane_best[lane];
      }
    return best;
  }

  static Leg make_leg(const Eigen::MatrixXd& parking, Eigen::Index i, int samples) {
    const Vector2 p0(parking(i, 0), parking(i, 1)), p1(parking(i + 1, 0), parking(i + 1, 1));
    const double phi0 = parking(i, 2);
    const double dphi = wrap_angle(parking(i + 1, 2) - phi0);
    const double chord = (p1 - p0).norm();
    if (chord < 1e-6)
      throw std::invalid_argument("two consecutive parking configurations coincide");
    // Tangents along +-y^C, the sign chosen to point along the leg.
    auto axis = [&](double phi) {
      Vector2 y_c(-std::sin(phi), std::cos(phi));
      return y_c.dot(p1 - p0) >= 0 ? y_c : Vector2(-y_c);
    };
    const Vector2 t0 = chord * axis(phi0), t1 = chord * axis(parking(i + 1, 2));
    Leg leg;
    const int n = std::max(samples, 10);
    std::vector<Vector2> points(n + 1);
    std::vector<double> heading(n + 1);
    for (int k = 0; k <= n; ++k) {
      const double u = static_cast<double>(k) / n, u2 = u * u, u3 = u2 * u;
      points[k] = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * t0 + (-2 * u3 + 3 * u2) * p1 +
                  (u3 - u2) * t1;
      heading[k] = phi0 + dphi * (3 * u2 - 2 * u3);
    }
    leg.s.assign(n + 1, 0.0);
    for (int k = 1; k <= n; ++k) leg.s[k] = leg.s[k - 1] + (points[k] - points[k - 1]).norm();
    leg.pose.resize(n + 1);
    for (int k = 0; k <= n; ++k) leg.pose[k] << heading[k], points[k];
    leg.x.resize(n + 1);
    leg.y.resize(n + 1);
    for (int k = 0; k <= n; ++k) {
      leg.x[k] = points[k].x();
      leg.y[k] = points[k].y();
    }
    // Derivatives by central differences on the arc-length grid.
    leg.d_ds.resize(n + 1);
    leg.d2_ds2.resize(n + 1);
    for (int k = 0; k <= n; ++k) {
      const int a = std::max(k - 1, 0), b = std::min(k + 1, n);
      leg.d_ds[k] = (leg.pose[b] - leg.pose[a]) / (leg.s[b] - leg.s[a]);
    }
    for (int k = 0; k <= n; ++k) {
      const int a = std::max(k - 1, 0), b = std::min(k + 1, n);
      leg.d2_ds2[k] = (leg.d_ds[b] - leg.d_ds[a]) / (leg.s[b] - leg.s[a]);
    }
    return leg;
  }

  std::vector<Leg> legs_;
  mutable Projection last_;  ///< a cache: a CoursePath belongs to one block of one run
};

}  // namespace tandem::phri
