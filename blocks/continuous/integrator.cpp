/// integrator: x' = u, y = x, with x(0) = x0.

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Integrates its input over time, element-wise. The output is the state, so the input is not
/// direct feed-through (an integrator breaks algebraic loops).
/// Ports: input `u` (width, units of y per s), output `y` (width).
/// Parameters: `x0` (vector, initial value, default 0; one value is broadcast), `width`
/// (integer, default the size of x0).
class Integrator final : public Block {
 public:
  explicit Integrator(const Parameters& p) : x0_(initial_state(p)) {
    const int n = static_cast<int>(x0_.size());
    declare_input("u", n, /*direct_feedthrough=*/false);
    declare_output("y", n);
    declare_continuous_state(n);
    set_sample_time(SampleTime::continuous());
  }

  static BlockInfo info() {
    return {"integrator",
            "x' = u, y = x, x(0) = x0",
            {{"u", "width", "rate of change of y, units of y per s"}},
            {{"y", "width", "the integral"}},
            {{"x0", "vector", "0", "initial value; one value is broadcast to width"},
             {"width", "integer", "size of x0", "number of elements"}}};
  }

  void initialize(const Context& c) const override { c.initial_continuous_state() = x0_; }
  void output(const Context& c) const override { c.output(0) = c.continuous_state(); }
  void derivatives(const Context& c) const override { c.derivative() = c.input(0); }

 private:
  Eigen::VectorXd x0_;
};

TANDEM_REGISTER_BLOCK(Integrator)

}  // namespace tandem::blocks
