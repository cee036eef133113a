// A test plugin that registers a block of its own, `test_clash_first`, and then `gain`, which is
// built into tandem: loading it must fail and leave `test_clash_first` unregistered.

#include "tandem/plugin.hpp"

namespace {

/// y = u, under the type name `test_clash_first` (kTag 0) or `gain` (kTag 1), which clashes
/// with the built-in block.
template <int kTag>
class PassThrough final : public tandem::Block {
 public:
  static void declare(tandem::BlockDeclaration& d) {
    d.type(kTag == 0 ? "test_clash_first" : "gain").summary("y = u (a test plugin's block)");
    d.input("u", tandem::kInheritedWidth, "input");
    d.output("y", tandem::kInheritedWidth, "u");
  }

  explicit PassThrough(const tandem::Parameters& p) { p.configure(*this); }

  void output(const tandem::Context& c) const override { c.output(0) = c.input(0); }
};

void register_blocks(tandem::BlockRegistry& registry) {
  tandem::register_block<PassThrough<0>>(registry);
  tandem::register_block<PassThrough<1>>(registry);
}

}  // namespace

TANDEM_PLUGIN(register_blocks)
