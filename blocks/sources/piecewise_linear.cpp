/// piecewise_linear: y(t) interpolated linearly through the points (times[i], values[i]).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A scripted signal: linear interpolation in t through the points (times[i], values[i]),
/// held at values[0] before times[0] and at the last value after the last time. Two equal
/// times make a jump; the signal is right-continuous there (at the jump's time it already has
/// the later value). Continuous sample time: the value is exact at every tick and solver stage.
/// A jump between ticks is seen by a variable-step solver as a steep change, so put jumps that
/// drive continuous states on ticks, or drive them through a discrete block.
/// Ports: output `y` (1).
/// Parameters: `times` (vector, s, non-decreasing, required), `values` (vector, units of y,
/// same length as times, required).
class PiecewiseLinear final : public Block {
 public:
  explicit PiecewiseLinear(const Parameters& p) {
    const Eigen::VectorXd times = p.vector("times");
    const Eigen::VectorXd values = p.vector("values");
    if (times.size() == 0) p.fail("times", "must have at least one element");
    if (values.size() != times.size())
      p.fail("values", "has " + std::to_string(values.size()) + " elements but times has " +
                           std::to_string(times.size()) + "; give one value per time");
    for (Eigen::Index i = 0; i < times.size(); ++i) {
      if (!std::isfinite(times(i)))
        p.fail("times", "element " + std::to_string(i) + " is not finite");
      if (!std::isfinite(values(i)))
        p.fail("values", "element " + std::to_string(i) + " is not finite");
      if (i > 0 && times(i) < times(i - 1))
        p.fail("times", "must be non-decreasing, but element " + std::to_string(i) + " (" +
                            format_number(times(i)) + " s) is before element " +
                            std::to_string(i - 1) + " (" + format_number(times(i - 1)) + " s)");
    }
    times_.assign(times.data(), times.data() + times.size());
    values_.assign(values.data(), values.data() + values.size());
    declare_output("y", 1);
    set_sample_time(SampleTime::continuous());
  }

  static BlockInfo info() {
    return {"piecewise_linear",
            "y(t) linear between the points (times, values), held outside; equal times jump",
            {},
            {{"y", "1", "the interpolated value"}},
            {{"times", "vector", "", "breakpoint times, s, non-decreasing (equal: a jump)"},
             {"values", "vector", "", "values at the times, one per time"}}};
  }

  /// The value at time `t` (s).
  double value(double t) const {
    // First breakpoint after t: the segment is [i - 1, i]; equal times are never a segment.
    const auto after = std::upper_bound(times_.begin(), times_.end(), t);
    if (after == times_.begin()) return values_.front();
    if (after == times_.end()) return values_.back();
    const auto i = static_cast<std::size_t>(after - times_.begin());
    const double t0 = times_[i - 1], t1 = times_[i];
    const double s = (t - t0) / (t1 - t0);
    return values_[i - 1] + s * (values_[i] - values_[i - 1]);
  }

  void output(const Context& c) const override { c.output(0)(0) = value(c.time()); }

 private:
  std::vector<double> times_;
  std::vector<double> values_;
};

TANDEM_REGISTER_BLOCK(PiecewiseLinear)

}  // namespace tandem::blocks
