/// saturation: y = min(max(u, lower), upper), element-wise.

#include <string>
#include <tuple>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Clamps each element of its input to [lower, upper].
/// Ports: input `u` (w), output `y` (w).
/// Parameters: `lower`, `upper` (numbers in the units of u, required, lower <= upper).
class Saturation final : public Block {
 public:
  explicit Saturation(const Parameters& p) {
    std::tie(lower_, upper_) = read_interval(p);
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
  double lower_ = 0.0;
  double upper_ = 0.0;
};

TANDEM_REGISTER_BLOCK(Saturation)

}  // namespace tandem::blocks
