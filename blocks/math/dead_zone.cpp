/// dead_zone: y = 0 inside [lower, upper], u - upper above it, u - lower below it.

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A dead zone as in Simulink: zero output inside the zone, and outside it the input shifted
/// by the nearer edge, so the output is continuous. Element-wise, in the units of u.
class DeadZone final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("dead_zone").summary("y = 0 in [lower, upper], u - upper above, u - lower below");
    d.input("u", kInheritedWidth, "input");
    d.output("y", kInheritedWidth, "input outside the dead zone, shifted to be continuous");
    d.parameter("lower", &DeadZone::lower_).doc("lower edge of the zone, in the units of u");
    d.parameter("upper", &DeadZone::upper_).doc("upper edge of the zone, >= lower");
  }

  explicit DeadZone(const Parameters& p) {
    p.configure(*this);
    check_interval(p, lower_, upper_);
  }

  void output(const Context& c) const override {
    const auto u = c.input(0);
    auto y = c.output(0);
    for (Eigen::Index i = 0; i < u.size(); ++i) {
      const double v = u(i);
      y(i) = v > upper_ ? v - upper_ : (v < lower_ ? v - lower_ : 0.0);
    }
  }

 private:
  double lower_ = 0.0;
  double upper_ = 0.0;
};

TANDEM_REGISTER_BLOCK(DeadZone)

}  // namespace tandem::blocks
