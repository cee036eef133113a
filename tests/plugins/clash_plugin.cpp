// A test plugin that registers a block of its own, `test_clash_first`, and then `gain`, which is
// built into tandem: loading it must fail and leave `test_clash_first` unregistered.

#include "tandem/plugin.hpp"

namespace {

/// y = u. Ports: input `u` (n), output `y` (n). No parameters.
template <int kTag>
class PassThrough final : public tandem::Block {
 public:
  explicit PassThrough(const tandem::Parameters&) {
    declare_input("u");
    declare_output("y");
  }

  static tandem::BlockInfo info() {
    return {kTag == 0 ? "test_clash_first" : "gain",
            "y = u (a test plugin's block)",
            {{"u", "n", "input"}},
            {{"y", "n", "u"}},
            {}};
  }

  void output(const tandem::Context& c) const override { c.output(0) = c.input(0); }
};

void register_blocks(tandem::BlockRegistry& registry) {
  tandem::register_block<PassThrough<0>>(registry);
  tandem::register_block<PassThrough<1>>(registry);
}

}  // namespace

TANDEM_PLUGIN(register_blocks)
