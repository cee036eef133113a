/// zero_order_hold: samples its input at its rate and holds it until the next hit.

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Samples its input at its period (the base step unless `period:` is given). The simulator
/// holds a discrete block's outputs between its hits, so y = u at each hit is all it does.
/// Ports: input `u` (w), output `y` (w).
/// Parameters: none besides the common `period` (s).
class ZeroOrderHold final : public Block {
 public:
  explicit ZeroOrderHold(const Parameters& p) {
    (void)p;
    declare_input("u");
    declare_output("y");
    set_sample_time(SampleTime::discrete());
  }

  static BlockInfo info() {
    return {"zero_order_hold",
            "y = u sampled at the block's period and held between samples",
            {{"u", "w", "input"}},
            {{"y", "w", "input at the latest hit"}},
            {}};
  }

  void output(const Context& c) const override { c.output(0) = c.input(0); }
};

TANDEM_REGISTER_BLOCK(ZeroOrderHold)

}  // namespace tandem::blocks
