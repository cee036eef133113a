/// step: y = before for t < time, y = after from then on.

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A step at time `time`. The block is discrete at the base rate, so it switches at the first
/// tick at or after `time` and a variable-step solver never straddles the jump (the value is
/// held constant over every integration step).
/// Ports: output `y` (1).
/// Parameters: `time` (s, default 1), `before` (default 0), `after` (default 1).
class Step final : public Block {
 public:
  explicit Step(const Parameters& p)
      : time_(p.number("time", 1.0)),
        before_(p.number("before", 0.0)),
        after_(p.number("after", 1.0)) {
    declare_output("y", 1);
    set_sample_time(SampleTime::discrete());
  }

  static BlockInfo info() {
    return {"step",
            "y = before for t < time, after from the first tick at or after time",
            {},
            {{"y", "1", "before or after"}},
            {{"time", "number", "1", "switch time, s"},
             {"before", "number", "0", "value before the switch"},
             {"after", "number", "1", "value from the switch on"}}};
  }

  void output(const Context& c) const override {
    // A tick computed as k * step may land a rounding error below `time`; a millionth of the
    // period is far below the spacing of ticks, so no other tick is affected.
    const double tolerance = 1.0e-6 * c.period();
    c.output(0)(0) = c.time() < time_ - tolerance ? before_ : after_;
  }

 private:
  double time_;
  double before_;
  double after_;
};

TANDEM_REGISTER_BLOCK(Step)

}  // namespace tandem::blocks
