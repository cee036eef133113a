// A test plugin with one block, `test_scale`: y = k u. Built twice, as two files, to check that
// two plugins registering the same type are refused.

#include "tandem/plugin.hpp"

namespace {

/// y = k u, element-wise.
class Scale final : public tandem::Block {
 public:
  static void declare(tandem::BlockDeclaration& d) {
    d.type("test_scale").summary("y = k u (a test plugin's block)");
    d.input("u", tandem::kInheritedWidth, "input");
    d.output("y", tandem::kInheritedWidth, "k u");
    d.parameter("k", &Scale::k_).default_value(2.0).doc("factor");
  }

  explicit Scale(const tandem::Parameters& p) { p.configure(*this); }

  void output(const tandem::Context& c) const override { c.output(0) = k_ * c.input(0); }

 private:
  double k_ = 2.0;
};

void register_blocks(tandem::BlockRegistry& registry) { tandem::register_block<Scale>(registry); }

}  // namespace

TANDEM_PLUGIN(register_blocks)
