// A test plugin with one block, `test_scale`: y = k u. Built twice, as two files, to check that
// two plugins registering the same type are refused.

#include "tandem/plugin.hpp"

namespace {

/// y = k u, element-wise. Ports: input `u` (n), output `y` (n). Parameters: `k` (number,
/// default 2).
class Scale final : public tandem::Block {
 public:
  explicit Scale(const tandem::Parameters& p) : k_(p.number("k", 2.0)) {
    declare_input("u");
    declare_output("y");
  }

  static tandem::BlockInfo info() {
    return {"test_scale",
            "y = k u (a test plugin's block)",
            {{"u", "n", "input"}},
            {{"y", "n", "k u"}},
            {{"k", "number", "2", "factor"}}};
  }

  void output(const tandem::Context& c) const override { c.output(0) = k_ * c.input(0); }

 private:
  double k_;
};

void register_blocks(tandem::BlockRegistry& registry) { tandem::register_block<Scale>(registry); }

}  // namespace

TANDEM_PLUGIN(register_blocks)
