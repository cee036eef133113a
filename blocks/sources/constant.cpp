/// constant: y = value, a scalar or a vector fixed for the whole run.

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Outputs a fixed value. Its sample time is constant, so it is computed once.
class Constant final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("constant").summary("y = value (scalar or vector), computed once");
    d.output("y", "size of value", "value");
    d.parameter("value", &Constant::value_)
        .min_size(1)
        .doc("the output: a number or a list of numbers, in the units of the signal");
  }

  explicit Constant(const Parameters& p) {
    p.configure(*this);
    set_output_width(0, static_cast<int>(value_.size()));
    set_sample_time(SampleTime::constant());
  }

  void output(const Context& c) const override { c.output(0) = value_; }

 private:
  Eigen::VectorXd value_;
};

TANDEM_REGISTER_BLOCK(Constant)

}  // namespace tandem::blocks
