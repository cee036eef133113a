/// zero_order_hold: samples its input at its rate and holds it until the next hit.

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Samples its input at its period (the base step unless `period:` is given). The simulator
/// holds a discrete block's outputs between its hits, so y = u at each hit is all it does.
class ZeroOrderHold final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("zero_order_hold")
        .summary("y = u sampled at the block's period and held between samples");
    d.input("u", kInheritedWidth, "input");
    d.output("y", kInheritedWidth, "input at the latest hit");
  }

  explicit ZeroOrderHold(const Parameters& p) {
    p.configure(*this);
    set_sample_time(SampleTime::discrete());
  }

  void output(const Context& c) const override { c.output(0) = c.input(0); }
  /// A one-element sample is a copy, which a kernel makes with the blocks around it.
  bool scalar_operation(ScalarOperation& operation) const override {
    operation.kind = ScalarOperation::Kind::kCopy;
    return true;
  }
};

TANDEM_REGISTER_BLOCK(ZeroOrderHold)

}  // namespace tandem::blocks
