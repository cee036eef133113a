#pragma once
/// rate_limiter: limits how fast a signal may rise and fall (a slew-rate limit), element-wise.

#include <tandem/plugin.hpp>

namespace example {

/// Follows its input, but changes by at most `rising` × T upwards and `falling` × T downwards
/// per sample period T: y[k] = y[k-1] + clamp(u[k] - y[k-1], -falling T, rising T), with
/// y[-1] = y0. Discrete, at the base step unless `period:` is given.
/// Ports: input `u` (width), output `y` (width).
/// Parameters: `rising` (number, units/s, > 0), `falling` (number, units/s, > 0, default
/// `rising`), `y0` (vector, the output before the first sample, default 0; one value is
/// broadcast), `width` (integer, default the size of y0).
class RateLimiter final : public tandem::Block {
 public:
  explicit RateLimiter(const tandem::Parameters& p)
      : rising_(p.number("rising")),
        falling_(p.number("falling", rising_)),
        y0_(p.vector("y0", Eigen::VectorXd::Zero(1))) {
    if (!(rising_ > 0)) p.fail("rising", "must be a positive rate in units/s");
    if (!(falling_ > 0))
      p.fail("falling", "must be a positive rate in units/s (how fast y may decrease)");
    const int width = p.integer("width", static_cast<int>(y0_.size()));
    if (width < 1) p.fail("width", "must be at least 1");
    if (y0_.size() == 1) y0_ = Eigen::VectorXd::Constant(width, y0_(0));
    if (y0_.size() != width) p.fail("y0", "needs one value or `width` values");
    declare_input("u", width);
    declare_output("y", width);
    declare_discrete_state(width);  // the previous output
    set_sample_time(tandem::SampleTime::discrete());
  }

  static tandem::BlockInfo info() {
    return {"rate_limiter",
            "slew-rate limit: y follows u, rising at most `rising`, falling at most `falling`",
            {{"u", "width", "the signal to follow"}},
            {{"y", "width", "u with its rate of change limited"}},
            {{"rising", "number", "", "largest rate of increase, units/s (> 0)"},
             {"falling", "number", "rising", "largest rate of decrease, units/s (> 0)"},
             {"y0", "vector", "0", "output before the first sample; one value is broadcast"},
             {"width", "integer", "size of y0", "number of elements"}}};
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
  double rising_;   ///< units/s
  double falling_;  ///< units/s
  Eigen::VectorXd y0_;
};

}  // namespace example
