/// multiport_switch: y = u_(index+1), one of n inputs chosen by a parameter.

#include <string>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Passes one of its inputs through, chosen when the diagram is built: lets one wiring serve
/// several variants (`--set` or a diagram parameter picks the variant).
/// Ports: inputs `u1` ... `un` (same width), output `y`.
/// Parameters: `inputs` (integer n >= 2, default 2), `index` (integer, 0-based, required).
class MultiportSwitch final : public Block {
 public:
  explicit MultiportSwitch(const Parameters& p)
      : inputs_(p.integer("inputs", 2)), index_(p.integer("index")) {
    if (inputs_ < 2) p.fail("inputs", "must be at least 2");
    if (index_ < 0 || index_ >= inputs_)
      p.fail("index", "must be between 0 and " + std::to_string(inputs_ - 1) + ", got " +
                          std::to_string(index_));
    for (int i = 0; i < inputs_; ++i) declare_input("u" + std::to_string(i + 1));
    declare_output("y");
  }

  static BlockInfo info() {
    return {"multiport_switch",
            "y = u(index + 1): one of n inputs, chosen by a parameter",
            {{"u1..un", "w", "candidates"}},
            {{"y", "w", "the chosen input"}},
            {{"index", "integer", "", "0-based index of the input passed through"},
             {"inputs", "integer", "2", "number of inputs n"}}};
  }

  void output(const Context& c) const override { c.output(0) = c.input(index_); }

 private:
  int inputs_;
  int index_;
};

TANDEM_REGISTER_BLOCK(MultiportSwitch)

}  // namespace tandem::blocks
