/// dead_zone: y = 0 inside [lower, upper], u - upper above it, u - lower below it.

#include <string>
#include <tuple>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A dead zone as in Simulink: zero output inside the zone, and outside it the input shifted
/// by the nearer edge, so the output is continuous. Element-wise.
/// Ports: input `u` (w), output `y` (w).
/// Parameters: `lower`, `upper` (numbers in the units of u, required, lower <= upper).
class DeadZone final : public Block {
 public:
  explicit DeadZone(const Parameters& p) {
    std::tie(lower_, upper_) = read_interval(p);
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
  double lower_ = 0.0;
  double upper_ = 0.0;
};

TANDEM_REGISTER_BLOCK(DeadZone)

}  // namespace tandem::blocks
