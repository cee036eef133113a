/// piecewise_linear: y(t) interpolated linearly through the points (times[i], values[i]).

#include <algorithm>
#include <string>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A scripted signal: linear interpolation in t through the points (times[i], values[i]),
/// held at values[0] before times[0] and at the last value after the last time. Two equal
/// times make a jump; the signal is right-continuous there (at the jump's time it already has
/// the later value). Continuous sample time: the value is exact at every tick and solver stage.
/// A jump between ticks is seen by a variable-step solver as a steep change, so put jumps that
/// drive continuous states on ticks, or drive them through a discrete block.
class PiecewiseLinear final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("piecewise_linear")
        .summary("y(t) linear between the points (times, values), held outside; equal times jump");
    d.output("y", 1, "the interpolated value");
    d.parameter("times", &PiecewiseLinear::times_)
        .unit("s")
        .min_size(1)
        .doc("breakpoint times, non-decreasing (equal: a jump)");
    d.parameter("values", &PiecewiseLinear::values_)
        .doc("values at the times, one per time, in the units of y");
  }

  explicit PiecewiseLinear(const Parameters& p) {
    p.configure(*this);
    if (values_.size() != times_.size())
      p.fail("values", "has " + std::to_string(values_.size()) + " elements but times has " +
                           std::to_string(times_.size()) + "; give one value per time");
    for (Eigen::Index i = 1; i < times_.size(); ++i) {
      if (times_(i) < times_(i - 1))
        p.fail("times", "must be non-decreasing, but element " + std::to_string(i) + " (" +
                            format_number(times_(i)) + " s) is before element " +
                            std::to_string(i - 1) + " (" + format_number(times_(i - 1)) + " s)");
    }
    set_sample_time(SampleTime::continuous());
  }

  /// The value at time `t` (s).
  double value(double t) const {
    // First breakpoint after t: the segment is [i - 1, i]; equal times are never a segment.
    const auto after = std::upper_bound(times_.begin(), times_.end(), t);
    if (after == times_.begin()) return values_(0);
    if (after == times_.end()) return values_(values_.size() - 1);
    const Eigen::Index i = after - times_.begin();
    const double t0 = times_(i - 1), t1 = times_(i);
    const double s = (t - t0) / (t1 - t0);
    return values_(i - 1) + s * (values_(i) - values_(i - 1));
  }

  void output(const Context& c) const override { c.output(0)(0) = value(c.time()); }

 private:
  Eigen::VectorXd times_;
  Eigen::VectorXd values_;
};

TANDEM_REGISTER_BLOCK(PiecewiseLinear)

}  // namespace tandem::blocks
