#pragma once
/// Running statistics of a signal over a window, accumulated one segment of its
/// piecewise-linear interpolant at a time (sample_window.hpp): first and last value, extremes,
/// the time of the maximum, and trapezoidal integrals (integral, IAE, ISE, ITAE, from which the
/// mean and the RMS follow). Second order in the sample spacing h for smooth signals.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "sample_window.hpp"

namespace tandem::blocks::metrics {

/// The trapezoid rule for the integral over [a.t, b.t] of w(t) |u(t)|, u linear from a.u to
/// b.u, w(a.t) = wa, w(b.t) = wb. If u changes sign, the segment is split at its zero (where
/// the integrand is 0) and each side is a trapezoid, so that the kink of |u| costs no order:
/// exact for w constant (IAE), second order for w linear (ITAE).
inline double trapezoid_abs(Sample a, Sample b, double wa, double wb) {
  const double fa = wa * std::abs(a.u);
  const double fb = wb * std::abs(b.u);
  if ((a.u < 0.0 && b.u > 0.0) || (a.u > 0.0 && b.u < 0.0)) {
    const double zero = a.t + (b.t - a.t) * (a.u / (a.u - b.u));
    return 0.5 * ((zero - a.t) * fa + (b.t - zero) * fb);
  }
  return 0.5 * (b.t - a.t) * (fa + fb);
}

/// The time of the vertex of the parabola through p0, p1, p2 (p0.t < p1.t < p2.t) when p1 is a
/// strict maximum on the left and a maximum on the right (p1.u > p0.u, p1.u >= p2.u), so that
/// the parabola opens downward; clamped to [p0.t, p2.t].
inline double parabola_vertex(Sample p0, Sample p1, Sample p2) {
  // u = p1.u + b x + c x^2 with x = t - p1.t.
  const double d0 = p0.t - p1.t;
  const double d2 = p2.t - p1.t;
  const double slope0 = (p0.u - p1.u) / d0;
  const double slope2 = (p2.u - p1.u) / d2;
  const double c = (slope2 - slope0) / (d2 - d0);  // < 0
  const double b = slope2 - c * d2;
  return p1.t + std::clamp(-b / (2.0 * c), d0, d2);
}

/// Statistics of the polyline fed to it (start() with its first point, then add() with each
/// segment). Its state is kSize doubles of the caller's storage. With t0 the first point's
/// time, t1 the last one's and L = t1 - t0:
/// - initial(), last(): the first and last values; min(), max(), max_abs(): extremes of the
///   points (so of the polyline);
/// - integral() = trapezoid rule of u, integral_abs() of |u| (split at sign changes),
///   integral_square() of u^2, itae() of (t - t0) |u| (split at sign changes);
/// - mean() = integral / L and rms() = sqrt(integral_square / L), NaN when L = 0;
/// - time_of_max(): the vertex of the parabola through the first largest point and its two
///   neighbours, or that point's time if it is the first or the last point.
class RunningStatistics {
  enum Slot : std::size_t {
    kStartT,          ///< t0, s
    kLastT,           ///< t1, s
    kInitial,         ///< u(t0)
    kLast,            ///< u(t1)
    kMin,             ///< smallest value
    kMax,             ///< largest value (its first point)
    kMaxT,            ///< time of the largest point, s
    kBeforeT,         ///< the point before the largest one, if kHasBefore
    kBeforeU,         ///<
    kHasBefore,       ///< 1 if the largest point has a predecessor
    kAfterT,          ///< the point after the largest one, if kHasAfter
    kAfterU,          ///<
    kHasAfter,        ///< 1 if the largest point has a successor
    kIntegral,        ///< (units of u) s
    kIntegralAbs,     ///< (units of u) s
    kIntegralSquare,  ///< (units of u)^2 s
    kItae,            ///< (units of u) s^2
    kSlots
  };

 public:
  static constexpr std::size_t kSize = kSlots;
  using State = std::span<double, kSize>;

  /// What add() accumulates besides the first and last points, for a user that reads only
  /// some of the statistics (a metric of one kind): the others are left at their start.
  enum Keep : unsigned {
    kKeepIntegral = 1u << 0,        ///< integral(), mean()
    kKeepIntegralAbs = 1u << 1,     ///< integral_abs()
    kKeepIntegralSquare = 1u << 2,  ///< integral_square(), rms()
    kKeepItae = 1u << 3,            ///< itae()
    kKeepExtremes = 1u << 4,        ///< min(), max(), max_abs(), time_of_max()
    kKeepAll = (1u << 5) - 1u,
  };

  explicit RunningStatistics(State state) : s_(state) {}

  void start(Sample p) {
    std::fill(s_.begin(), s_.end(), 0.0);
    s_[kStartT] = s_[kLastT] = s_[kMaxT] = p.t;
    s_[kInitial] = s_[kLast] = s_[kMin] = s_[kMax] = p.u;
  }

  /// Adds the segment from a (the previous point) to b, accumulating what `keep` asks for
  /// (the same values as with every statistic kept).
  void add(Sample a, Sample b, unsigned keep = kKeepAll) {
    const double h = b.t - a.t;
    const double t0 = s_[kStartT];
    if (keep & kKeepIntegral) s_[kIntegral] += 0.5 * h * (a.u + b.u);
    if (keep & kKeepIntegralAbs) s_[kIntegralAbs] += trapezoid_abs(a, b, 1.0, 1.0);
    if (keep & kKeepIntegralSquare) s_[kIntegralSquare] += 0.5 * h * (a.u * a.u + b.u * b.u);
    if (keep & kKeepItae) s_[kItae] += trapezoid_abs(a, b, a.t - t0, b.t - t0);
    s_[kLastT] = b.t;
    s_[kLast] = b.u;
    if (!(keep & kKeepExtremes)) return;
    s_[kMin] = std::min(s_[kMin], b.u);
    if (b.u > s_[kMax]) {
      s_[kMax] = b.u;
      s_[kMaxT] = b.t;
      s_[kBeforeT] = a.t;
      s_[kBeforeU] = a.u;
      s_[kHasBefore] = 1.0;
      s_[kHasAfter] = 0.0;
    } else if (s_[kHasAfter] == 0.0 && a.t == s_[kMaxT]) {
      s_[kAfterT] = b.t;
      s_[kAfterU] = b.u;
      s_[kHasAfter] = 1.0;
    }
  }

  double initial() const { return s_[kInitial]; }
  double last() const { return s_[kLast]; }
  double min() const { return s_[kMin]; }
  double max() const { return s_[kMax]; }
  double max_abs() const { return std::max(std::abs(s_[kMin]), std::abs(s_[kMax])); }
  /// t1 - t0, s.
  double length() const { return s_[kLastT] - s_[kStartT]; }
  double integral() const { return s_[kIntegral]; }
  double integral_abs() const { return s_[kIntegralAbs]; }
  double integral_square() const { return s_[kIntegralSquare]; }
  double itae() const { return s_[kItae]; }
  double mean() const { return length() > 0.0 ? integral() / length() : kNaN; }
  double rms() const { return length() > 0.0 ? std::sqrt(integral_square() / length()) : kNaN; }
  double time_of_max() const {
    if (s_[kHasBefore] == 0.0 || s_[kHasAfter] == 0.0) return s_[kMaxT];
    return parabola_vertex({s_[kBeforeT], s_[kBeforeU]}, {s_[kMaxT], s_[kMax]},
                           {s_[kAfterT], s_[kAfterU]});
  }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  State s_;
};

}  // namespace tandem::blocks::metrics
