/// constant: y = value, a scalar or a vector fixed for the whole run.

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Outputs a fixed value. Its sample time is constant, so it is computed once.
/// Ports: output `y` (size of value).
/// Parameters: `value` (vector, in the units of the signal; required).
class Constant final : public Block {
 public:
  explicit Constant(const Parameters& p) : value_(p.vector("value")) {
    if (value_.size() == 0) p.fail("value", "must have at least one element");
    declare_output("y", static_cast<int>(value_.size()));
    set_sample_time(SampleTime::constant());
  }

  static BlockInfo info() {
    return {"constant",
            "y = value (scalar or vector), computed once",
            {},
            {{"y", "size of value", "value"}},
            {{"value", "vector", "", "the output: a number or a list of numbers"}}};
  }

  void output(const Context& c) const override { c.output(0) = value_; }

 private:
  Eigen::VectorXd value_;
};

TANDEM_REGISTER_BLOCK(Constant)

}  // namespace tandem::blocks
