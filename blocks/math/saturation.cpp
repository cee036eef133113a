/// saturation: y = min(max(u, lower), upper), element-wise.

#include <string>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Clamps each element of its input to [lower, upper].
/// Ports: input `u` (w), output `y` (w).
/// Parameters: `lower`, `upper` (numbers in the units of u, required, lower <= upper).
class Saturation final : public Block {
 public:
  explicit Saturation(const Parameters& p) : lower_(p.number("lower")), upper_(p.number("upper")) {
    if (lower_ > upper_) {
      p.fail("lower", "lower (" + format_number(lower_) + ") must not exceed upper (" +
                          format_number(upper_) + ")");
    }
    declare_input("u");
    declare_output("y");
  }

  static BlockInfo info() {
    return {"saturation",
            "y = u clamped element-wise to [lower, upper]",
            {{"u", "w", "input"}},
            {{"y", "w", "clamped input"}},
            {{"lower", "number", "", "lower limit"}, {"upper", "number", "", "upper limit"}}};
  }

  void output(const Context& c) const override {
    c.output(0).array() = c.input(0).array().max(lower_).min(upper_);
  }

 private:
  double lower_;
  double upper_;
};

TANDEM_REGISTER_BLOCK(Saturation)

}  // namespace tandem::blocks
