/// step: y = before for t < time, y = after from then on.

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A step at time `time`. The block is discrete at the base rate, so it switches at the first
/// tick at or after `time` and a variable-step solver never straddles the jump (the value is
/// held constant over every integration step).
class Step final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("step").summary("y = before for t < time, after from the first tick at or after time");
    d.output("y", 1, "before or after");
    d.parameter("time", &Step::time_).default_value(1.0).unit("s").doc("switch time");
    d.parameter("before", &Step::before_).default_value(0.0).doc("value before the switch");
    d.parameter("after", &Step::after_).default_value(1.0).doc("value from the switch on");
  }

  explicit Step(const Parameters& p) {
    p.configure(*this);
    set_sample_time(SampleTime::discrete());
  }

  void output(const Context& c) const override {
    // A tick computed as k * step may land a rounding error below `time`; a millionth of the
    // period is far below the spacing of ticks, so no other tick is affected.
    const double tolerance = 1.0e-6 * c.period();
    c.output(0)(0) = c.time() < time_ - tolerance ? before_ : after_;
  }

 private:
  double time_ = 1.0;
  double before_ = 0.0;
  double after_ = 1.0;
};

TANDEM_REGISTER_BLOCK(Step)

}  // namespace tandem::blocks
