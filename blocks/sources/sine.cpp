/// sine: y = bias + amplitude sin(2 pi frequency t + phase).

#include <cmath>
#include <numbers>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A sine wave of time.
class Sine final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("sine").summary("y = bias + amplitude sin(2 pi frequency t + phase)");
    d.output("y", 1, "the sine wave");
    d.parameter("amplitude", &Sine::amplitude_)
        .default_value(1.0)
        .doc("peak deviation from the bias");
    d.number("frequency").default_value(1.0).unit("Hz").doc("frequency");
    d.parameter("phase", &Sine::phase_).default_value(0.0).unit("rad").doc("phase at t = 0");
    d.parameter("bias", &Sine::bias_).default_value(0.0).doc("offset added to the wave");
  }

  explicit Sine(const Parameters& p) : omega_(2.0 * std::numbers::pi * p.number("frequency")) {
    p.configure(*this);
    set_sample_time(SampleTime::continuous());
  }

  void output(const Context& c) const override {
    c.output(0)(0) = bias_ + amplitude_ * std::sin(omega_ * c.time() + phase_);
  }

 private:
  double amplitude_ = 1.0;
  double omega_;  ///< rad/s
  double phase_ = 0.0;
  double bias_ = 0.0;
};

TANDEM_REGISTER_BLOCK(Sine)

}  // namespace tandem::blocks
