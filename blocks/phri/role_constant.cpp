/// role_constant: constant role allocation (CRA, paper section 3.4.1), alpha fixed.

#include "tandem/registry.hpp"

namespace tandem::phri {

/// Constant role allocation: the policy parameter of eq. 17 is `alpha` for the whole run
/// (the study's CRA condition uses alpha = 0, the balanced-effort policy of eq. 13).
/// It has the inputs of the other role allocation blocks (role_weighted, role_discrete) so that
/// one can replace another in a diagram; it ignores them (they are not direct feed-through).
/// Its sample time is constant. Values of alpha outside [-1, 1] are allowed but make the
/// agents counteract (see the note after eq. 17).
class RoleConstant final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("role_constant")
        .summary("constant role allocation (CRA): alpha = const (section 3.4.1)");
    d.input("human", 1, "estimated human force along y^C (N); unused").no_feedthrough();
    d.input("expected", 1, "expected human force along y^C (N); unused").no_feedthrough();
    d.output("alpha", 1, "policy parameter of eq. 17");
    d.parameter("alpha", &RoleConstant::alpha_)
        .default_value(0.0)
        .doc("policy parameter: -1 min robot effort, 0 balanced, 1 max");
  }

  explicit RoleConstant(const Parameters& p) {
    p.configure(*this);
    set_sample_time(SampleTime::constant());
  }

  void output(const Context& c) const override { c.output(0)(0) = alpha_; }

 private:
  double alpha_;
};

TANDEM_REGISTER_BLOCK(RoleConstant)

}  // namespace tandem::phri
