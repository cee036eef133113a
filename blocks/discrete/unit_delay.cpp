/// unit_delay: y[k] = x[k], x[k+1] = u[k], with x[0] = x0 (a delay of one sample period).

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Delays its input by one sample period (the base step unless `period:` is given),
/// element-wise. The output is the state, so the input is not direct feed-through.
/// Ports: input `u` (width), output `y` (width).
/// Parameters: `x0` (vector, output before the first update, default 0; one value is
/// broadcast), `width` (integer, default the size of x0).
class UnitDelay final : public Block {
 public:
  explicit UnitDelay(const Parameters& p) : x0_(initial_state(p)) {
    const int n = static_cast<int>(x0_.size());
    declare_input("u", n, /*direct_feedthrough=*/false);
    declare_output("y", n);
    declare_discrete_state(n);
    set_sample_time(SampleTime::discrete());
  }

  static BlockInfo info() {
    return {"unit_delay",
            "y[k] = u[k-1], y[0] = x0",
            {{"u", "width", "input"}},
            {{"y", "width", "input one sample period ago"}},
            {{"x0", "vector", "0", "initial output; one value is broadcast to width"},
             {"width", "integer", "size of x0", "number of elements"}}};
  }

  void initialize(const Context& c) const override { c.discrete_state() = x0_; }
  void output(const Context& c) const override { c.output(0) = c.discrete_state(); }
  void update(const Context& c) const override { c.discrete_state() = c.input(0); }

 private:
  Eigen::VectorXd x0_;
};

TANDEM_REGISTER_BLOCK(UnitDelay)

}  // namespace tandem::blocks
