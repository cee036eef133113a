/// sine: y = bias + amplitude sin(2 pi frequency t + phase).

#include <cmath>
#include <numbers>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A sine wave of time.
/// Ports: output `y` (1).
/// Parameters: `amplitude` (default 1), `frequency` (Hz, default 1), `phase` (rad, default 0),
/// `bias` (default 0).
class Sine final : public Block {
 public:
  explicit Sine(const Parameters& p)
      : amplitude_(p.number("amplitude", 1.0)),
        omega_(2.0 * std::numbers::pi * p.number("frequency", 1.0)),
        phase_(p.number("phase", 0.0)),
        bias_(p.number("bias", 0.0)) {
    declare_output("y", 1);
    set_sample_time(SampleTime::continuous());
  }

  static BlockInfo info() {
    return {"sine",
            "y = bias + amplitude sin(2 pi frequency t + phase)",
            {},
            {{"y", "1", "the sine wave"}},
            {{"amplitude", "number", "1", "peak deviation from the bias"},
             {"frequency", "number", "1", "frequency, Hz"},
             {"phase", "number", "0", "phase at t = 0, rad"},
             {"bias", "number", "0", "offset added to the wave"}}};
  }

  void output(const Context& c) const override {
    c.output(0)(0) = bias_ + amplitude_ * std::sin(omega_ * c.time() + phase_);
  }

 private:
  double amplitude_;
  double omega_;  ///< rad/s
  double phase_;
  double bias_;
};

TANDEM_REGISTER_BLOCK(Sine)

}  // namespace tandem::blocks
