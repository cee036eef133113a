/// role_weighted: weighted proactive role allocation (WPRA, paper section 3.4.2, eq. 18, 19).

#include <algorithm>
#include <cmath>

#include "../parameter_helpers.hpp"
#include "effort_sharing_strategy.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Weighted proactive role allocation: alpha = alpha0 + integral of alpha' (eq. 18), with
///   alpha' = tau_minus |u|          if xi = 0 (disagreement),
///   alpha' = tau_plus threshold     if xi = 1 and |u| < threshold (silent agreement),
///   alpha' = tau_plus |u|           otherwise (agreement),
/// u the estimated human force along y^C and xi the agreement indicator of eq. 19 (0 iff u != 0
/// and sgn(u) != sgn(expected)). Integrated with forward Euler at the block's period T:
/// alpha[k+1] = clamp(alpha[k] + T alpha'(u[k]), -1, 1); clamping the state is the anti-windup
/// saturation that keeps alpha among the efficient policies [-1, 1].
/// A discrete block (the base step unless `period:` is given); its output is its state, so its
/// inputs are not direct feed-through.
/// Ports: inputs `human` (1: estimated human force along y^C, N), `expected` (1: N; only its
/// sign is used, the expected direction); output `alpha` (1).
/// Parameters: `tau_plus` (1/(N s), default 0.02, >= 0), `tau_minus` (1/(N s), default -0.04,
/// <= 0), `threshold` (N, default 10, >= 0), `alpha0` (default -1, in [-1, 1]).
class RoleWeighted final : public Block {
 public:
  explicit RoleWeighted(const Parameters& p)
      : tau_plus_(p.number("tau_plus", 0.02)),
        tau_minus_(p.number("tau_minus", -0.04)),
        threshold_(p.number("threshold", 10.0)),
        alpha0_(p.number("alpha0", -1.0)) {
    if (!(tau_plus_ >= 0.0) || !std::isfinite(tau_plus_))
      p.fail("tau_plus",
             "must be finite and >= 0 (1/(N s)), got " + blocks::format_number(tau_plus_));
    if (!(tau_minus_ <= 0.0) || !std::isfinite(tau_minus_))
      p.fail("tau_minus",
             "must be finite and <= 0 (1/(N s)), got " + blocks::format_number(tau_minus_));
    if (!(threshold_ >= 0.0) || !std::isfinite(threshold_))
      p.fail("threshold", "must be finite and >= 0 (N), got " + blocks::format_number(threshold_));
    if (!(alpha0_ >= -1.0 && alpha0_ <= 1.0))
      p.fail("alpha0", "must be in [-1, 1], got " + blocks::format_number(alpha0_));
    declare_input("human", 1, /*direct_feedthrough=*/false);
    declare_input("expected", 1, /*direct_feedthrough=*/false);
    declare_output("alpha", 1);
    declare_discrete_state(1);
    set_sample_time(SampleTime::discrete());
  }

  static BlockInfo info() {
    return {"role_weighted",
            "weighted proactive role allocation (WPRA): alpha' by eq. 18, 19, saturated to [-1, 1]",
            {{"human", "1", "estimated human force along y^C (N)"},
             {"expected", "1",
              "expected human force along y^C (N); its sign is the expected "
              "direction"}},
            {{"alpha", "1", "policy parameter of eq. 17, in [-1, 1]"}},
            {{"tau_plus", "number", "0.02", "rate weight of agreement, 1/(N s)"},
             {"tau_minus", "number", "-0.04", "rate weight of disagreement, 1/(N s)"},
             {"threshold", "number", "10", "force below which agreement counts as silent, N"},
             {"alpha0", "number", "-1", "initial alpha"}}};
  }

  /// alpha' of eq. 18 for the human force `human` and the expected force `expected` (1/s).
  double rate(double human, double expected) const {
    const double magnitude = std::abs(human);
    if (agreement_indicator(human, expected) == 0) return tau_minus_ * magnitude;
    return tau_plus_ * std::max(magnitude, threshold_);
  }

  void initialize(const Context& c) const override { c.discrete_state()(0) = alpha0_; }
  void output(const Context& c) const override { c.output(0)(0) = c.discrete_state()(0); }
  void update(const Context& c) const override {
    auto alpha = c.discrete_state();
    alpha(0) = std::clamp(alpha(0) + c.period() * rate(c.input(0)(0), c.input(1)(0)), -1.0, 1.0);
  }

 private:
  double tau_plus_;
  double tau_minus_;
  double threshold_;
  double alpha0_;
};

TANDEM_REGISTER_BLOCK(RoleWeighted)

}  // namespace tandem::phri
