/// clock: y = t, the simulation time.

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Outputs the simulation time.
/// Ports: output `y` (1, s).
/// Parameters: none.
class Clock final : public Block {
 public:
  explicit Clock(const Parameters& p) {
    (void)p;
    declare_output("y", 1);
    set_sample_time(SampleTime::continuous());
  }

  static BlockInfo info() {
    return {"clock", "y = t, the simulation time in s", {}, {{"y", "1", "time, s"}}, {}};
  }

  void output(const Context& c) const override { c.output(0)(0) = c.time(); }
};

TANDEM_REGISTER_BLOCK(Clock)

}  // namespace tandem::blocks
