/// stop: ends the run when its input becomes nonzero (Simulink's Stop Simulation).

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Ends the run after the major step in which its input is nonzero, so that a diagram can
/// finish when its task is done rather than at a fixed duration.
class Stop final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("stop").summary("ends the run when u is nonzero");
    d.input("u", 1, "stop condition");
  }

  explicit Stop(const Parameters& p) { p.configure(*this); }

  void output(const Context& c) const override {
    if (c.input(0)(0) != 0.0) c.request_stop();
  }
};

TANDEM_REGISTER_BLOCK(Stop)

}  // namespace tandem::blocks
