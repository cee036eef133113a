/// state_space: x' = A x + B u, y = C x + D u, with x(0) = x0.

#include <string>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A continuous linear state-space model with n states, m inputs and p outputs. Missing
/// matrices are zero; the sizes are taken from the matrices given (n from A, else B or C;
/// m from B, else D, else 1; p from C, else D, else 1). The input is direct feed-through only
/// if D has a nonzero element.
/// Ports: input `u` (m), output `y` (p).
/// Parameters: `A` (n x n), `B` (n x m), `C` (p x n), `D` (p x m) (matrices as lists of rows,
/// default zeros), `x0` (vector of n, default zeros; one value is broadcast).
class StateSpace final : public Block {
 public:
  explicit StateSpace(const Parameters& p) {
    const bool has_a = p.has("A"), has_b = p.has("B"), has_c = p.has("C"), has_d = p.has("D");
    if (has_a) a_ = p.matrix("A");
    if (has_b) b_ = p.matrix("B");
    if (has_c) c_ = p.matrix("C");
    if (has_d) d_ = p.matrix("D");
    Eigen::VectorXd x0;
    if (p.has("x0")) x0 = p.vector("x0");

    const auto n = has_a ? a_.rows() : has_b ? b_.rows() : has_c ? c_.cols() : x0.size();
    const auto m = has_b ? b_.cols() : has_d ? d_.cols() : 1;
    const auto rows = has_c ? c_.rows() : has_d ? d_.rows() : 1;
    const std::string n_text = std::to_string(n), m_text = std::to_string(m),
                      p_text = std::to_string(rows);
    const auto check = [&](const char* name, bool given, Eigen::MatrixXd& matrix, Eigen::Index r,
                           Eigen::Index k, const std::string& shape) {
      if (!given) {
        matrix = Eigen::MatrixXd::Zero(r, k);
      } else if (matrix.rows() != r || matrix.cols() != k) {
        p.fail(name, "must be " + shape + " = " + std::to_string(r) + "x" + std::to_string(k) +
                         " (n = " + n_text + " states, m = " + m_text + " inputs, p = " + p_text +
                         " outputs), got " + std::to_string(matrix.rows()) + "x" +
                         std::to_string(matrix.cols()) + "; a column is written [[1], [2]]");
      }
    };
    check("A", has_a, a_, n, n, "n x n");
    check("B", has_b, b_, n, m, "n x m");
    check("C", has_c, c_, rows, n, "p x n");
    check("D", has_d, d_, rows, m, "p x m");
    if (x0.size() == 0) {
      x0_ = Eigen::VectorXd::Zero(n);
    } else if (x0.size() == 1 && n > 0) {
      x0_ = Eigen::VectorXd::Constant(n, x0(0));
    } else if (x0.size() == n) {
      x0_ = x0;
    } else {
      p.fail("x0",
             "has " + std::to_string(x0.size()) + " elements but there are " + n_text + " states");
    }

    feedthrough_ = (d_.array() != 0.0).any();
    declare_input("u", static_cast<int>(m), feedthrough_);
    declare_output("y", static_cast<int>(rows));
    declare_continuous_state(static_cast<int>(n));
    set_sample_time(SampleTime::continuous());
  }

  static BlockInfo info() {
    return {"state_space",
            "x' = A x + B u, y = C x + D u",
            {{"u", "m", "input"}},
            {{"y", "p", "output"}},
            {{"A", "matrix", "zeros", "n x n state matrix, a list of rows"},
             {"B", "matrix", "zeros", "n x m input matrix"},
             {"C", "matrix", "zeros", "p x n output matrix"},
             {"D", "matrix", "zeros", "p x m feed-through matrix"},
             {"x0", "vector", "zeros", "initial state (n); one value is broadcast"}}};
  }

  void initialize(const Context& c) const override { c.initial_continuous_state() = x0_; }

  void output(const Context& c) const override {
    auto y = c.output(0);
    if (x0_.size() > 0) {
      y.noalias() = c_ * c.continuous_state();
    } else {
      y.setZero();
    }
    if (feedthrough_) y.noalias() += d_ * c.input(0);
  }

  void derivatives(const Context& c) const override {
    if (x0_.size() == 0) return;
    auto xdot = c.derivative();
    xdot.noalias() = a_ * c.continuous_state();
    xdot.noalias() += b_ * c.input(0);
  }

 private:
  Eigen::MatrixXd a_, b_, c_, d_;
  Eigen::VectorXd x0_;  ///< its size is the number of states n
  bool feedthrough_ = false;
};

TANDEM_REGISTER_BLOCK(StateSpace)

}  // namespace tandem::blocks
