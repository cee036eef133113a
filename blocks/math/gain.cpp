/// gain: y = k u, with k a scalar (element-wise, any width) or a matrix (y has rows(k) elements).

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Multiplies its input by a scalar or a matrix.
/// Ports: input `u` (n, or cols(k)), output `y` (n, or rows(k)).
/// Parameters: `k` (number or matrix).
class Gain final : public Block {
 public:
  explicit Gain(const Parameters& p) : k_(p.matrix("k")) {
    scalar_ = k_.rows() == 1 && k_.cols() == 1;
    declare_input("u", scalar_ ? kInheritedWidth : static_cast<int>(k_.cols()));
    declare_output("y", scalar_ ? kInheritedWidth : static_cast<int>(k_.rows()));
  }

  static BlockInfo info() {
    return {"gain",
            "y = k u, k a scalar (element-wise) or a matrix",
            {{"u", "n (cols of k)", "input"}},
            {{"y", "n (rows of k)", "k u"}},
            {{"k", "matrix", "", "gain: a number or a matrix given as a list of rows"}}};
  }

  void output(const Context& c) const override {
    if (scalar_) {
      c.output(0) = k_(0, 0) * c.input(0);
    } else {
      c.output(0).noalias() = k_ * c.input(0);
    }
  }

 private:
  Eigen::MatrixXd k_;
  bool scalar_ = true;
};

TANDEM_REGISTER_BLOCK(Gain)

}  // namespace tandem::blocks
