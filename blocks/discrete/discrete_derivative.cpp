/// discrete_derivative: y[k] = (u[k] - u[k-1]) / T, the backward difference.

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Differentiates its input by the backward difference over its period T, element-wise, as a
/// controller differentiates a measured signal. The first output, with no previous sample, is 0.
class DiscreteDerivative final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("discrete_derivative").summary("y[k] = (u[k] - u[k-1]) / T, backward difference");
    d.input("u", "width", "signal");
    d.output("y", "width", "its rate of change, units of u per s");
    d.parameter("width", &DiscreteDerivative::width_)
        .default_value(1)
        .at_least(1)
        .doc("number of elements");
  }

  explicit DiscreteDerivative(const Parameters& p) {
    p.configure(*this);
    set_input_width(0, width_);
    set_output_width(0, width_);
    declare_discrete_state(width_ + 1);  // previous input, and whether there is one
    set_sample_time(SampleTime::discrete());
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
  int width_ = 1;
};

TANDEM_REGISTER_BLOCK(DiscreteDerivative)

}  // namespace tandem::blocks
