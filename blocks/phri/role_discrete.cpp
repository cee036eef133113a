/// role_discrete: discrete proactive role allocation (DPRA, paper section 3.4.3).

#include <algorithm>
#include <cmath>

#include "effort_sharing_strategy.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Discrete proactive role allocation, three stages per period T (forward Euler):
/// 1. Internal policy parameter: alpha^[k+1] = clamp(alpha^[k] + T rate, -1, 1), with rate
///    tau_plus if xi = 1 and tau_minus otherwise. xi is eq. 19 with the silent-agreement
///    threshold of section 3.4.2: a human force |u| < `threshold` is neutral, xi = 1 whatever
///    its sign; a larger one gives xi of eq. 19 from `human` and `expected`. The paper's
///    reasons: DPRA's rate is "chosen depending on the agreement indicator xi from (19)"
///    (section 3.4.3), and of (19) it says "A threshold u_thr is used to define a neutral
///    human force input which is treated as silent agreement" (section 3.4.2). WPRA writes
///    the threshold into eq. 18's agreement case only; there a small opposite force still
///    counts, but lowers alpha at tau_minus |u|, in proportion to it (at most 0.4 /s below
///    10 N). DPRA's rate is a constant, so without the neutral band any sub-newton sign flip
///    of the estimate (noise, estimator error where the expected share is near zero) would
///    drive alpha^ down at the full tau_minus. threshold = 0 gives eq. 19 without a band.
/// 2. Quantiser with hysteresis to a level zeta in {-1, 0, 1}: from level zeta it moves up
///    when alpha^ > zeta + 0.5 + h/2 and down when alpha^ < zeta - 0.5 - h/2 (repeated, so a
///    long period may cross two levels). The paper asks for a chattering-free quantisation
///    with hysteresis but gives no thresholds; this band of width h around the midpoints
///    +-0.5 is our choice (docs/design.md, "DPRA hysteresis"). With h = 0.2: -1 -> 0 above -0.4,
///    0 -> -1 below -0.6, 0 -> 1 above 0.6, 1 -> 0 below 0.4.
/// 3. Output: a bang-bang ramp toward the level, alpha' = tau_blend sgn(zeta - alpha), taken
///    as alpha[k+1] = alpha[k] + clamp(zeta - alpha[k], -tau_blend T, tau_blend T) so that it
///    stops at zeta instead of overshooting.
/// alpha0 initialises alpha^ and alpha; zeta starts at the level nearest alpha0.
/// A discrete block (the base step unless `period:` is given); its outputs are its state, so
/// its inputs are not direct feed-through. A hysteresis of 1 or more would make the outer
/// levels unreachable, hence its bound.
class RoleDiscrete final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("role_discrete")
        .summary(
            "discrete proactive role allocation (DPRA): alpha^ quantised with hysteresis to "
            "{-1, 0, 1}, alpha ramps to it (section 3.4.3)");
    d.input("human", 1, "estimated human force along y^C (N)").no_feedthrough();
    d.input("expected", 1, "expected human force along y^C (N); its sign is the expected direction")
        .no_feedthrough();
    d.output("alpha", 1, "policy parameter of eq. 17, ramping toward the level");
    d.output("level", 1, "quantised level zeta in {-1, 0, 1}");
    d.output("internal", 1, "internal continuous policy parameter alpha^ in [-1, 1]");
    d.parameter("tau_plus", &RoleDiscrete::tau_plus_)
        .default_value(0.2)
        .unit("1/s")
        .non_negative()
        .doc("rate of alpha^ in agreement or silence");
    d.parameter("tau_minus", &RoleDiscrete::tau_minus_)
        .default_value(-2.0)
        .unit("1/s")
        .non_positive()
        .doc("rate of alpha^ in disagreement");
    d.parameter("tau_blend", &RoleDiscrete::tau_blend_)
        .default_value(2.0)
        .unit("1/s")
        .positive()
        .doc("rate of the ramp of alpha toward the level");
    d.parameter("threshold", &RoleDiscrete::threshold_)
        .default_value(10.0)
        .unit("N")
        .non_negative()
        .doc("human force below which it is neutral, silent agreement (WPRA's u_thr, 10 N)");
    d.parameter("hysteresis", &RoleDiscrete::hysteresis_)
        .default_value(0.2)
        .at_least(0.0)
        .less_than(1.0)
        .doc("width h of the band around the switching points +-0.5 of the quantiser");
    d.parameter("alpha0", &RoleDiscrete::alpha0_)
        .default_value(-1.0)
        .in(-1.0, 1.0)
        .doc("initial alpha^ and alpha (the level: nearest to it)");
  }

  explicit RoleDiscrete(const Parameters& p) {
    p.configure(*this);
    declare_discrete_state(3);  // alpha^, zeta, alpha
    set_sample_time(SampleTime::discrete());
  }

  /// xi of eq. 19 with the neutral band: 1 for |human| < threshold, else eq. 19 (N, N).
  int agreement(double human, double expected) const {
    return std::abs(human) < threshold_ ? 1 : agreement_indicator(human, expected);
  }

  /// The level after `level` given the internal parameter `internal` (quantiser, stage 2).
  double quantise(double level, double internal) const {
    const double margin = 0.5 + 0.5 * hysteresis_;
    while (level < 1.0 && internal > level + margin) level += 1.0;
    while (level > -1.0 && internal < level - margin) level -= 1.0;
    return level;
  }

  void initialize(const Context& c) const override {
    auto state = c.discrete_state();
    state(0) = alpha0_;
    state(1) = std::round(alpha0_);
    state(2) = alpha0_;
  }

  void output(const Context& c) const override {
    const auto state = c.discrete_state();
    c.output(0)(0) = state(2);
    c.output(1)(0) = state(1);
    c.output(2)(0) = state(0);
  }

  void update(const Context& c) const override {
    auto state = c.discrete_state();
    const double t = c.period();
    const double rate = agreement(c.input(0)(0), c.input(1)(0)) == 1 ? tau_plus_ : tau_minus_;
    state(0) = std::clamp(state(0) + t * rate, -1.0, 1.0);
    state(1) = quantise(state(1), state(0));
    const double step = tau_blend_ * t;
    state(2) += std::clamp(state(1) - state(2), -step, step);
  }

 private:
  double tau_plus_;
  double tau_minus_;
  double tau_blend_;
  double threshold_;
  double hysteresis_;
  double alpha0_;
};

TANDEM_REGISTER_BLOCK(RoleDiscrete)

}  // namespace tandem::phri
