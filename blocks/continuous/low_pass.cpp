/// low_pass: first-order low-pass filter, x' = 2 pi cutoff (u - x), y = x.

#include <numbers>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A first-order low-pass filter with transfer function 1 / (s / (2 pi cutoff) + 1),
/// element-wise. The output is the state, so the input is not direct feed-through.
class LowPass final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("low_pass").summary("first-order low-pass filter, x' = 2 pi cutoff (u - x), y = x");
    d.input("u", "width", "input").no_feedthrough();
    d.output("y", "width", "filtered input");
    d.number("cutoff").unit("Hz").positive().doc("cutoff (-3 dB) frequency");
    declare_initial_state(d);
  }

  explicit LowPass(const Parameters& p)
      : x0_(initial_state(p)), omega_(2.0 * std::numbers::pi * p.number("cutoff")) {
    p.configure(*this);
    const int n = static_cast<int>(x0_.size());
    set_input_width(0, n);
    set_output_width(0, n);
    declare_continuous_state(n);
    set_sample_time(SampleTime::continuous());
  }

  void initialize(const Context& c) const override { c.initial_continuous_state() = x0_; }
  void output(const Context& c) const override { c.output(0) = c.continuous_state(); }
  void derivatives(const Context& c) const override {
    c.derivative() = omega_ * (c.input(0) - c.continuous_state());
  }

 private:
  Eigen::VectorXd x0_;
  double omega_;  ///< rad/s
};

TANDEM_REGISTER_BLOCK(LowPass)

}  // namespace tandem::blocks
