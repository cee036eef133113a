/// discrete_integrator: forward Euler, y[k] = x[k], x[k+1] = x[k] + gain period u[k].

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Accumulates its input with the forward-Euler rule at its period (the base step unless
/// `period:` is given), element-wise. The output is the state, so the input is not direct
/// feed-through.
/// Ports: input `u` (width, units of y per s divided by gain), output `y` (width).
/// Parameters: `x0` (vector, initial output, default 0; one value is broadcast), `gain`
/// (number, default 1), `width` (integer, default the size of x0).
class DiscreteIntegrator final : public Block {
 public:
  explicit DiscreteIntegrator(const Parameters& p)
      : x0_(initial_state(p)), gain_(p.number("gain", 1.0)) {
    const int n = static_cast<int>(x0_.size());
    declare_input("u", n, /*direct_feedthrough=*/false);
    declare_output("y", n);
    declare_discrete_state(n);
    set_sample_time(SampleTime::discrete());
  }

  static BlockInfo info() {
    return {"discrete_integrator",
            "forward Euler: y[k] = x[k], x[k+1] = x[k] + gain period u[k]",
            {{"u", "width", "input"}},
            {{"y", "width", "accumulated input"}},
            {{"x0", "vector", "0", "initial output; one value is broadcast to width"},
             {"gain", "number", "1", "factor applied to the input"},
             {"width", "integer", "size of x0", "number of elements"}}};
  }

  void initialize(const Context& c) const override { c.discrete_state() = x0_; }
  void output(const Context& c) const override { c.output(0) = c.discrete_state(); }
  void update(const Context& c) const override {
    c.discrete_state() += (gain_ * c.period()) * c.input(0);
  }

 private:
  Eigen::VectorXd x0_;
  double gain_;
};

TANDEM_REGISTER_BLOCK(DiscreteIntegrator)

}  // namespace tandem::blocks
