/// clock: y = t, the simulation time.

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Outputs the simulation time.
class Clock final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("clock").summary("y = t, the simulation time in s");
    d.output("y", 1, "time, s");
  }

  explicit Clock(const Parameters& p) {
    p.configure(*this);
    set_sample_time(SampleTime::continuous());
  }

  void output(const Context& c) const override { c.output(0)(0) = c.time(); }
};

TANDEM_REGISTER_BLOCK(Clock)

}  // namespace tandem::blocks
