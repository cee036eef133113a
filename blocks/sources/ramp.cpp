/// ramp: y = initial + slope * max(0, t - start).

#include <algorithm>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A ramp that starts rising at time `start`.
/// Ports: output `y` (1).
/// Parameters: `slope` (units of y per s, default 1), `start` (s, default 0), `initial` (value
/// before the start, default 0).
class Ramp final : public Block {
 public:
  explicit Ramp(const Parameters& p)
      : slope_(p.number("slope", 1.0)),
        start_(p.number("start", 0.0)),
        initial_(p.number("initial", 0.0)) {
    declare_output("y", 1);
    set_sample_time(SampleTime::continuous());
  }

  static BlockInfo info() {
    return {"ramp",
            "y = initial + slope max(0, t - start)",
            {},
            {{"y", "1", "the ramp"}},
            {{"slope", "number", "1", "rate of rise, units of y per s"},
             {"start", "number", "0", "time the ramp starts, s"},
             {"initial", "number", "0", "value before the start"}}};
  }

  void output(const Context& c) const override {
    c.output(0)(0) = initial_ + slope_ * std::max(0.0, c.time() - start_);
  }

 private:
  double slope_;
  double start_;
  double initial_;
};

TANDEM_REGISTER_BLOCK(Ramp)

}  // namespace tandem::blocks
