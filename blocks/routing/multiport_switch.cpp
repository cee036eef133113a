/// multiport_switch: y = u_(index+1), one of n inputs chosen by a parameter.

#include <string>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Passes one of its inputs through, chosen when the diagram is built: lets one wiring serve
/// several variants (`--set` or a diagram parameter picks the variant).
class MultiportSwitch final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("multiport_switch").summary("y = u(index + 1): one of n inputs, chosen by a parameter");
    d.inputs("u", "w", "candidates");
    d.output("y", kInheritedWidth, "the chosen input");
    d.parameter("index", &MultiportSwitch::index_)
        .non_negative()
        .doc("0-based index of the input passed through, < inputs");
    d.parameter("inputs", &MultiportSwitch::inputs_)
        .default_value(2)
        .at_least(2)
        .doc("number of inputs n");
  }

  explicit MultiportSwitch(const Parameters& p) {
    p.configure(*this);
    if (index_ >= inputs_)
      p.fail("index", "must be between 0 and " + std::to_string(inputs_ - 1) + ", got " +
                          std::to_string(index_));
    declare_input_family(inputs_);
  }

  void output(const Context& c) const override { c.output(0) = c.input(index_); }

 private:
  int inputs_ = 2;
  int index_ = 0;
};

TANDEM_REGISTER_BLOCK(MultiportSwitch)

}  // namespace tandem::blocks
