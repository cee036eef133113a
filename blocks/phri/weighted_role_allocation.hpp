#pragma once
/// Weighted proactive role allocation (WPRA, paper section 3.4.2, eq. 18, 19), one step of its
/// integration. Called by the role_weighted block and by the hand-written Figure 8 loop of
/// tools/bench.

#include <algorithm>
#include <cmath>

#include "effort_sharing_strategy.hpp"

namespace tandem::phri {

/// alpha' = tau_minus |u|          if xi = 0 (disagreement),
/// alpha' = tau_plus threshold     if xi = 1 and |u| < threshold (silent agreement),
/// alpha' = tau_plus |u|           otherwise (agreement)           (eq. 18),
/// u the estimated human force along y^C and xi the agreement indicator of eq. 19; integrated
/// with forward Euler and clamped to [-1, 1] (anti-windup: alpha stays among the efficient
/// policies).
struct WeightedRoleAllocation {
  double tau_plus;   ///< 1/(N s), >= 0
  double tau_minus;  ///< 1/(N s), <= 0
  double threshold;  ///< N

  /// alpha' (1/s) for the human force `human` and the expected force `expected` (N).
  double rate(double human, double expected) const {
    const double magnitude = std::abs(human);
    if (agreement_indicator(human, expected) == 0) return tau_minus * magnitude;
    return tau_plus * std::max(magnitude, threshold);
  }

  /// alpha one period (s) later: clamp(alpha + period alpha', -1, 1).
  double next(double alpha, double period, double human, double expected) const {
    return std::clamp(alpha + period * rate(human, expected), -1.0, 1.0);
  }
};

}  // namespace tandem::phri
