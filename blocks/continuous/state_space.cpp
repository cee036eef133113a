/// state_space: x' = A x + B u, y = C x + D u, with x(0) = x0.

#include <string>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A continuous linear state-space model with n states, m inputs and p outputs. Missing
/// matrices are zero; the sizes are taken from the matrices given (n from A, else B or C, else
/// x0; m from B, else D, else 1; p from C, else D, else 1). The input is direct feed-through
/// only if D has a nonzero element.
class StateSpace final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("state_space").summary("x' = A x + B u, y = C x + D u");
    d.input("u", "m", "input; direct feed-through only if D has a nonzero element");
    d.output("y", "p", "output");
    d.parameter("A", &StateSpace::a_).optional("zeros").doc("n x n state matrix, a list of rows");
    d.parameter("B", &StateSpace::b_).optional("zeros").doc("n x m input matrix");
    d.parameter("C", &StateSpace::c_).optional("zeros").doc("p x n output matrix");
    d.parameter("D", &StateSpace::d_).optional("zeros").doc("p x m feed-through matrix");
    d.vector("x0").optional("zeros").doc("initial state (n); one value is broadcast");
  }

  explicit StateSpace(const Parameters& p) {
    p.configure(*this);
    const bool has_a = p.has("A"), has_b = p.has("B"), has_c = p.has("C"), has_d = p.has("D");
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
    set_input_width(0, static_cast<int>(m));
    set_output_width(0, static_cast<int>(rows));
    set_input_feedthrough(0, feedthrough_);
    declare_continuous_state(static_cast<int>(n));
    set_sample_time(SampleTime::continuous());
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
