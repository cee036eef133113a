/// role_weighted: weighted proactive role allocation (WPRA, paper section 3.4.2, eq. 18, 19).

#include "tandem/registry.hpp"
#include "weighted_role_allocation.hpp"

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
class RoleWeighted final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("role_weighted")
        .summary(
            "weighted proactive role allocation (WPRA): alpha' by eq. 18, 19, "
            "saturated to [-1, 1]");
    d.input("human", 1, "estimated human force along y^C (N)").no_feedthrough();
    d.input("expected", 1, "expected human force along y^C (N); its sign is the expected direction")
        .no_feedthrough();
    d.output("alpha", 1, "policy parameter of eq. 17, in [-1, 1]");
    d.parameter("tau_plus", &RoleWeighted::tau_plus_)
        .default_value(0.02)
        .unit("1/(N s)")
        .non_negative()
        .doc("rate weight of agreement");
    d.parameter("tau_minus", &RoleWeighted::tau_minus_)
        .default_value(-0.04)
        .unit("1/(N s)")
        .non_positive()
        .doc("rate weight of disagreement");
    d.parameter("threshold", &RoleWeighted::threshold_)
        .default_value(10.0)
        .unit("N")
        .non_negative()
        .doc("force below which agreement counts as silent");
    d.parameter("alpha0", &RoleWeighted::alpha0_)
        .default_value(-1.0)
        .in(-1.0, 1.0)
        .doc("initial alpha");
  }

  explicit RoleWeighted(const Parameters& p) {
    p.configure(*this);
    law_ = {tau_plus_, tau_minus_, threshold_};
    declare_discrete_state(1);
    set_sample_time(SampleTime::discrete());
  }

  /// alpha' of eq. 18 for the human force `human` and the expected force `expected` (1/s).
  double rate(double human, double expected) const { return law_.rate(human, expected); }

  void initialize(const Context& c) const override { c.discrete_state()(0) = alpha0_; }
  void output(const Context& c) const override { c.output(0)(0) = c.discrete_state()(0); }
  void update(const Context& c) const override {
    auto alpha = c.discrete_state();
    alpha(0) = law_.next(alpha(0), c.period(), c.input(0)(0), c.input(1)(0));
  }

 private:
  double tau_plus_;
  double tau_minus_;
  double threshold_;
  double alpha0_;
  WeightedRoleAllocation law_{};  ///< from the three rate parameters above
};

TANDEM_REGISTER_BLOCK(RoleWeighted)

}  // namespace tandem::phri
