/// dead_zone: y = 0 inside [lower, upper], u - upper above it, u - lower below it.

#include <string>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A dead zone as in Simulink: zero output inside the zone, and outside it the input shifted
/// by the nearer edge, so the output is continuous. Element-wise.
/// Ports: input `u` (w), output `y` (w).
/// Parameters: `lower`, `upper` (numbers in the units of u, required, lower <= upper).
class DeadZone final : public Block {
 public:
  explicit DeadZone(const Parameters& p) : lower_(p.number("lower")), upper_(p.number("upper")) {
    if (lower_ > upper_) {
      p.fail("lower", "lower (" + format_number(lower_) + ") must not exceed upper (" +
                          format_number(upper_) + ")");
    }
    declare_input("u");
    declare_output("y");
  }

  static BlockInfo info() {
    return {"dead_zone",
            "y = 0 in [lower, upper], u - upper above, u - lower below",
            {{"u", "w", "input"}},
            {{"y", "w", "input outside the dead zone, shifted to be continuous"}},
            {{"lower", "number", "", "lower edge of the zone"},
             {"upper", "number", "", "upper edge of the zone"}}};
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
  double lower_;
  double upper_;
};

TANDEM_REGISTER_BLOCK(DeadZone)

}  // namespace tandem::blocks
