/// low_pass: first-order low-pass filter, x' = 2 pi cutoff (u - x), y = x.

#include <cmath>
#include <numbers>
#include <string>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A first-order low-pass filter with transfer function 1 / (s / (2 pi cutoff) + 1),
/// element-wise. The output is the state, so the input is not direct feed-through.
/// Ports: input `u` (width), output `y` (width).
/// Parameters: `cutoff` (Hz, > 0, required), `x0` (vector, initial output, default 0; one value
/// is broadcast), `width` (integer, default the size of x0).
class LowPass final : public Block {
 public:
  explicit LowPass(const Parameters& p) : x0_(initial_state(p)) {
    const double cutoff = p.number("cutoff");
    if (!(cutoff > 0.0) || !std::isfinite(cutoff)) {
      p.fail("cutoff", "must be a positive frequency in Hz, got " + format_number(cutoff));
    }
    omega_ = 2.0 * std::numbers::pi * cutoff;
    const int n = static_cast<int>(x0_.size());
    declare_input("u", n, /*direct_feedthrough=*/false);
    declare_output("y", n);
    declare_continuous_state(n);
    set_sample_time(SampleTime::continuous());
  }

  static BlockInfo info() {
    return {"low_pass",
            "first-order low-pass filter, x' = 2 pi cutoff (u - x), y = x",
            {{"u", "width", "input"}},
            {{"y", "width", "filtered input"}},
            {{"cutoff", "number", "", "cutoff (-3 dB) frequency, Hz"},
             {"x0", "vector", "0", "initial output; one value is broadcast to width"},
             {"width", "integer", "size of x0", "number of elements"}}};
  }

  void initialize(const Context& c) const override { c.initial_continuous_state() = x0_; }
  void output(const Context& c) const override { c.output(0) = c.continuous_state(); }
  void derivatives(const Context& c) const override {
    c.derivative() = omega_ * (c.input(0) - c.continuous_state());
  }

 private:
  Eigen::VectorXd x0_;
  double omega_ = 0.0;  ///< rad/s
};

TANDEM_REGISTER_BLOCK(LowPass)

}  // namespace tandem::blocks
