/// discrete_derivative: y[k] = (u[k] - u[k-1]) / T, the backward difference.

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Differentiates its input by the backward difference over its period T, element-wise, as a
/// controller differentiates a measured signal. The first output, with no previous sample, is 0.
/// Ports: input `u` (width), output `y` (width, units of u per s).
/// Parameters: `width` (integer, default 1).
class DiscreteDerivative final : public Block {
 public:
  explicit DiscreteDerivative(const Parameters& p) : width_(p.integer("width", 1)) {
    if (width_ < 1) p.fail("width", "must be at least 1");
    declare_input("u", width_);
    declare_output("y", width_);
    declare_discrete_state(width_ + 1);  // previous input, and whether there is one
    set_sample_time(SampleTime::discrete());
  }

  static BlockInfo info() {
    return {"discrete_derivative",
            "y[k] = (u[k] - u[k-1]) / T, backward difference",
            {{"u", "width", "signal"}},
            {{"y", "width", "its rate of change, units of u per s"}},
            {{"width", "integer", "1", "number of elements"}}};
  }

  void initialize(const Context& c) const override { c.discrete_state().setZero(); }

  void output(const Context& c) const override {
    const auto state = c.discrete_state();
    if (state(width_) == 0.0) {
      c.output(0).setZero();
    } else {
      c.output(0) = (c.input(0) - state.head(width_)) / c.period();
    }
  }

  void update(const Context& c) const override {
    auto state = c.discrete_state();
    state.head(width_) = c.input(0);
    state(width_) = 1.0;
  }

 private:
  int width_;
};

TANDEM_REGISTER_BLOCK(DiscreteDerivative)

}  // namespace tandem::blocks
