/// transfer_function: a SISO rational transfer function num(s) / den(s).

#include <string>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// A proper SISO transfer function, coefficients highest power of s first, realised in
/// controllable canonical form with zero initial state. The coefficients are normalised by
/// den[0] (which must not be zero); leading zeros of num are dropped, after which
/// len(num) <= len(den). The input is direct feed-through only if num and den then have the
/// same degree.
class TransferFunction final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("transfer_function").summary("y = num(s) / den(s) u, SISO, proper");
    d.input("u", 1, "input; direct feed-through only if num and den have the same degree");
    d.output("y", 1, "output");
    d.vector("num").min_size(1).doc("numerator coefficients, highest power of s first");
    d.vector("den").min_size(1).doc(
        "denominator coefficients, highest power of s first; den[0] != 0");
  }

  explicit TransferFunction(const Parameters& p) {
    p.configure(*this);
    Eigen::VectorXd num = p.vector("num");
    const Eigen::VectorXd den = p.vector("den");
    if (den(0) == 0.0) p.fail("den", "the leading coefficient den[0] must not be zero");
    Eigen::Index first = 0;
    while (first + 1 < num.size() && num(first) == 0.0) ++first;
    num = num.tail(num.size() - first).eval();
    if (num.size() > den.size()) {
      p.fail("num", "transfer function is not proper: numerator degree " +
                        std::to_string(num.size() - 1) + " exceeds denominator degree " +
                        std::to_string(den.size() - 1));
    }

    // den = s^n + a1 s^(n-1) + ... + an and num = b0 s^n + ... + bn after normalisation.
    // States: x1 = s^(n-1) X, ..., xn = X with X = U / den, so
    // x1' = u - a1 x1 - ... - an xn, x(i+1)' = xi, y = sum (bi - ai b0) xi + b0 u.
    n_ = static_cast<int>(den.size()) - 1;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n_ + 1);
    b.tail(num.size()) = num / den(0);
    a_ = den.tail(n_) / den(0);
    d_ = b(0);
    c_ = b.tail(n_) - a_ * d_;
    feedthrough_ = num.size() == den.size();

    set_input_feedthrough(0, feedthrough_);
    declare_continuous_state(n_);
    set_sample_time(SampleTime::continuous());
  }

  void initialize(const Context& c) const override { c.initial_continuous_state().setZero(); }

  void output(const Context& c) const override {
    double y = n_ > 0 ? c_.dot(c.continuous_state()) : 0.0;
    if (feedthrough_) y += d_ * c.input(0)(0);
    c.output(0)(0) = y;
  }

  void derivatives(const Context& c) const override {
    if (n_ == 0) return;
    const auto x = c.continuous_state();
    auto xdot = c.derivative();
    xdot(0) = c.input(0)(0) - a_.dot(x);
    if (n_ > 1) xdot.tail(n_ - 1) = x.head(n_ - 1);
  }

 private:
  int n_ = 0;          ///< order (number of states)
  Eigen::VectorXd a_;  ///< a1..an
  Eigen::VectorXd c_;  ///< bi - ai b0
  double d_ = 0.0;     ///< b0
  bool feedthrough_ = false;
};

TANDEM_REGISTER_BLOCK(TransferFunction)

}  // namespace tandem::blocks
