/// gain: y = k u, with k a scalar (element-wise, any width) or a matrix (y has rows(k) elements).

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Multiplies its input by a scalar (element-wise, the width comes from the wiring) or a
/// matrix (u has cols(k) elements, y has rows(k)).
class Gain final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("gain").summary("y = k u, k a scalar (element-wise) or a matrix");
    d.input("u", "n (cols of k)", "input");
    d.output("y", "n (rows of k)", "k u");
    d.parameter("k", &Gain::k_).doc("gain: a number or a matrix given as a list of rows");
  }

  explicit Gain(const Parameters& p) {
    p.configure(*this);
    scalar_ = k_.rows() == 1 && k_.cols() == 1;
    k0_ = k_(0, 0);
    if (!scalar_) {
      set_input_width(0, static_cast<int>(k_.cols()));
      set_output_width(0, static_cast<int>(k_.rows()));
    }
  }

  void output(const Context& c) const override {
    if (scalar_ && c.input_width(0) == 1) {
      c.scalar_output(0) = k0_ * c.scalar_input(0);
    } else {
      output_vector(c);
    }
  }

  bool scalar_operation(ScalarOperation& operation) const override {
    if (!scalar_) return false;
    operation.kind = ScalarOperation::Kind::kScale;
    operation.factor = k0_;
    return true;
  }

 private:
  // Out of line, so that the scalar path above needs no register saves of Eigen's loops.
  [[gnu::noinline]] void output_vector(const Context& c) const {
    if (scalar_) {
      c.output(0) = k0_ * c.input(0);
    } else {
      c.output(0).noalias() = k_ * c.input(0);
    }
  }

  // The step loop's members first, next to the vtable pointer (one cache line).
  double k0_ = 0.0;  ///< k when it is a scalar
  bool scalar_ = true;
  Eigen::MatrixXd k_;
};

TANDEM_REGISTER_BLOCK(Gain)

}  // namespace tandem::blocks
