/// integrator: x' = u, y = x, with x(0) = x0.

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Integrates its input over time, element-wise. The output is the state, so the input is not
/// direct feed-through (an integrator breaks algebraic loops).
class Integrator final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("integrator").summary("x' = u, y = x, x(0) = x0");
    d.input("u", "width", "rate of change of y, units of y per s").no_feedthrough();
    d.output("y", "width", "the integral");
    declare_initial_state(d);
  }

  explicit Integrator(const Parameters& p) : x0_(initial_state(p)) {
    p.configure(*this);
    const int n = static_cast<int>(x0_.size());
    set_input_width(0, n);
    set_output_width(0, n);
    declare_continuous_state(n);
    scalar_ = n == 1;
    set_sample_time(SampleTime::continuous());
  }

  void initialize(const Context& c) const override { c.initial_continuous_state() = x0_; }
  void output(const Context& c) const override {
    if (scalar_) {
      c.scalar_output(0) = c.continuous_state()(0);
    } else {
      c.output(0) = c.continuous_state();
    }
  }
  void derivatives(const Context& c) const override {
    if (scalar_) {
      c.derivative()(0) = c.scalar_input(0);
    } else {
      c.derivative() = c.input(0);
    }
  }

 private:
  Eigen::VectorXd x0_;
  bool scalar_ = false;  ///< one state: no maps in the step loop
};

TANDEM_REGISTER_BLOCK(Integrator)

}  // namespace tandem::blocks
