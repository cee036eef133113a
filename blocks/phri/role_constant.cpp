/// role_constant: constant role allocation (CRA, paper section 3.4.1), alpha fixed.

#include <cmath>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Constant role allocation: the policy parameter of eq. 17 is `alpha` for the whole run
/// (the study's CRA condition uses alpha = 0, the balanced-effort policy of eq. 13).
/// It has the inputs of the other role allocation blocks (role_weighted, role_discrete) so that
/// one can replace another in a diagram; it ignores them (they are not direct feed-through).
/// Its sample time is constant.
/// Ports: inputs `human` (1: estimated human force along y^C, N; unused), `expected` (1: N;
/// unused); output `alpha` (1).
/// Parameters: `alpha` (number, default 0; -1 minimum robot effort, 1 maximum; values outside
/// [-1, 1] are allowed but make the agents counteract, see the note after eq. 17).
class RoleConstant final : public Block {
 public:
  explicit RoleConstant(const Parameters& p) : alpha_(p.number("alpha", 0.0)) {
    if (!std::isfinite(alpha_))
      p.fail("alpha", "must be finite, got " + blocks::format_number(alpha_));
    declare_input("human", 1, /*direct_feedthrough=*/false);
    declare_input("expected", 1, /*direct_feedthrough=*/false);
    declare_output("alpha", 1);
    set_sample_time(SampleTime::constant());
  }

  static BlockInfo info() {
    return {"role_constant",
            "constant role allocation (CRA): alpha = const (section 3.4.1)",
            {{"human", "1", "estimated human force along y^C (N); unused"},
             {"expected", "1", "expected human force along y^C (N); unused"}},
            {{"alpha", "1", "policy parameter of eq. 17"}},
            {{"alpha", "number", "0", "policy parameter: -1 min robot effort, 0 balanced, 1 max"}}};
  }

  void output(const Context& c) const override { c.output(0)(0) = alpha_; }

 private:
  double alpha_;
};

TANDEM_REGISTER_BLOCK(RoleConstant)

}  // namespace tandem::phri
