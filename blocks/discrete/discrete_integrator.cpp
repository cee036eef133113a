/// discrete_integrator: forward Euler, y[k] = x[k], x[k+1] = x[k] + gain period u[k].

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Accumulates its input with the forward-Euler rule at its period (the base step unless
/// `period:` is given), element-wise. The output is the state, so the input is not direct
/// feed-through.
class DiscreteIntegrator final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("discrete_integrator")
        .summary("forward Euler: y[k] = x[k], x[k+1] = x[k] + gain period u[k]");
    d.input("u", "width", "input, units of y per s divided by gain").no_feedthrough();
    d.output("y", "width", "accumulated input");
    declare_initial_state(d);
    d.parameter("gain", &DiscreteIntegrator::gain_)
        .default_value(1.0)
        .doc("factor applied to the input");
  }

  explicit DiscreteIntegrator(const Parameters& p) : x0_(initial_state(p)) {
    p.configure(*this);
    const int n = static_cast<int>(x0_.size());
    set_input_width(0, n);
    set_output_width(0, n);
    declare_discrete_state(n);
    set_sample_time(SampleTime::discrete());
  }

  void initialize(const Context& c) const override { c.discrete_state() = x0_; }
  void output(const Context& c) const override { c.output(0) = c.discrete_state(); }
  void update(const Context& c) const override {
    c.discrete_state() += (gain_ * c.period()) * c.input(0);
  }

 private:
  Eigen::VectorXd x0_;
  double gain_ = 1.0;
};

TANDEM_REGISTER_BLOCK(DiscreteIntegrator)

}  // namespace tandem::blocks
