/// stop: ends the run when its input becomes nonzero (Simulink's Stop Simulation).

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Ends the run after the major step in which its input is nonzero, so that a diagram can
/// finish when its task is done rather than at a fixed duration.
/// Ports: input `u` (1). No parameters.
class Stop final : public Block {
 public:
  explicit Stop(const Parameters&) { declare_input("u", 1); }

  static BlockInfo info() {
    return {"stop", "ends the run when u is nonzero", {{"u", "1", "stop condition"}}, {}, {}};
  }

  void output(const Context& c) const override {
    if (c.input(0)(0) != 0.0) c.request_stop();
  }
};

TANDEM_REGISTER_BLOCK(Stop)

}  // namespace tandem::blocks
