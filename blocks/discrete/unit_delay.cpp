/// unit_delay: y[k] = x[k], x[k+1] = u[k], with x[0] = x0 (a delay of one sample period).

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Delays its input by one sample period (the base step unless `period:` is given),
/// element-wise; x0 is the output before the first update. The output is the state, so the
/// input is not direct feed-through.
class UnitDelay final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("unit_delay").summary("y[k] = u[k-1], y[0] = x0");
    d.input("u", "width", "input").no_feedthrough();
    d.output("y", "width", "input one sample period ago");
    declare_initial_state(d);
  }

  explicit UnitDelay(const Parameters& p) : x0_(initial_state(p)) {
    p.configure(*this);
    const int n = static_cast<int>(x0_.size());
    set_input_width(0, n);
    set_output_width(0, n);
    declare_discrete_state(n);
    set_sample_time(SampleTime::discrete());
  }

  void initialize(const Context& c) const override { c.discrete_state() = x0_; }
  void output(const Context& c) const override { c.output(0) = c.discrete_state(); }
  void update(const Context& c) const override { c.discrete_state() = c.input(0); }

 private:
  Eigen::VectorXd x0_;
};

TANDEM_REGISTER_BLOCK(UnitDelay)

}  // namespace tandem::blocks
