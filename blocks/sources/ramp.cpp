/// ramp: y = initial + slope * max(0, t - start).

#include <algorithm>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A ramp that starts rising at time `start`.
class Ramp final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("ramp").summary("y = initial + slope max(0, t - start)");
    d.output("y", 1, "the ramp");
    d.parameter("slope", &Ramp::slope_).default_value(1.0).doc("rate of rise, units of y per s");
    d.parameter("start", &Ramp::start_).default_value(0.0).unit("s").doc("time the ramp starts");
    d.parameter("initial", &Ramp::initial_)
        .default_value(0.0)
        .doc("value before the start, in the units of y");
  }

  explicit Ramp(const Parameters& p) {
    p.configure(*this);
    set_sample_time(SampleTime::continuous());
  }

  void output(const Context& c) const override {
    c.output(0)(0) = initial_ + slope_ * std::max(0.0, c.time() - start_);
  }

 private:
  double slope_ = 1.0;
  double start_ = 0.0;
  double initial_ = 0.0;
};

TANDEM_REGISTER_BLOCK(Ramp)

}  // namespace tandem::blocks
