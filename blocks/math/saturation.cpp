/// saturation: y = min(max(u, lower), upper), element-wise.

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Clamps each element of its input to [lower, upper] (in the units of u).
class Saturation final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("saturation").summary("y = u clamped element-wise to [lower, upper]");
    d.input("u", kInheritedWidth, "input");
    d.output("y", kInheritedWidth, "clamped input");
    d.parameter("lower", &Saturation::lower_).doc("lower limit, in the units of u");
    d.parameter("upper", &Saturation::upper_).doc("upper limit, >= lower");
  }

  explicit Saturation(const Parameters& p) {
    p.configure(*this);
    check_interval(p, lower_, upper_);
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
