#pragma once
/// rate_limiter: limits how fast a signal may rise and fall (a slew-rate limit), element-wise.

#include <string>
#include <tandem/plugin.hpp>

namespace example {

/// Follows its input, but changes by at most `rising` × T upwards and `falling` × T downwards
/// per sample period T: y[k] = y[k-1] + clamp(u[k] - y[k-1], -falling T, rising T), with
/// y[-1] = y0. A setpoint that jumps thus becomes a ramp a slow actuator can follow. Discrete,
/// at the base step unless `period:` is given.
class RateLimiter final : public tandem::Block {
 public:
  static void declare(tandem::BlockDeclaration& d) {
    d.type("rate_limiter")
        .summary(
            "slew-rate limit: y follows u, rising at most `rising`, falling at most `falling`");
    d.input("u", "width", "the signal to follow");
    d.output("y", "width", "u with its rate of change limited");
    d.parameter("rising", &RateLimiter::rising_)
        .unit("units/s")
        .positive()
        .doc("largest rate of increase");
    d.parameter("falling", &RateLimiter::falling_)
        .optional("rising")
        .unit("units/s")
        .positive()
        .doc("largest rate of decrease");
    d.parameter("y0", &RateLimiter::y0_)
        .default_value(0.0)
        .min_size(1)
        .doc("output before the first sample; one value is broadcast");
    d.integer("width").optional("size of y0").at_least(1).doc("number of elements");
  }

  explicit RateLimiter(const tandem::Parameters& p) {
    p.configure(*this);
    if (!p.has("falling")) falling_ = rising_;
    const int width = p.has("width") ? p.integer("width") : static_cast<int>(y0_.size());
    if (y0_.size() == 1) y0_ = Eigen::VectorXd::Constant(width, y0_(0));
    if (y0_.size() != width)
      p.fail("y0", "has " + std::to_string(y0_.size()) + " elements but width is " +
                       std::to_string(width) + " (give one value to broadcast it)");
    set_input_width(0, width);
    set_output_width(0, width);
    declare_discrete_state(width);  // the previous output
    set_sample_time(tandem::SampleTime::discrete());
  }

  void initialize(const tandem::Context& c) const override { c.discrete_state() = y0_; }

  void output(const tandem::Context& c) const override {
    const auto previous = c.discrete_state();
    c.output(0) =
        previous +
        (c.input(0) - previous).cwiseMax(-falling_ * c.period()).cwiseMin(rising_ * c.period());
  }

  /// Remembers this sample's output, computed by output() earlier in the tick.
  void update(const tandem::Context& c) const override { c.discrete_state() = c.output(0); }

 private:
  double rising_ = 0.0;   ///< units/s
  double falling_ = 0.0;  ///< units/s
  Eigen::VectorXd y0_;
};

}  // namespace example
