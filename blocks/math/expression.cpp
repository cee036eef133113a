/// expression: y = a scalar formula of the inputs u1..un and the time t, parsed with muParser.

#include <muParser.h>

#include <string>
#include <vector>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Evaluates a formula such as `14*tanh(u1/0.01)` (muParser syntax: + - * / ^, functions such
/// as sin, cos, tanh, exp, sqrt, abs, min, max, and the ternary `c ? a : b`). The formula is
/// parsed and compiled once, when the block is built. The variable `t` is the simulation time
/// in s. The sample time is inherited from the inputs, except that a formula using `t` is
/// continuous.
class Expression final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("expression").summary("y = a scalar formula of u1..un and t (muParser syntax)");
    d.inputs("u", "1", "variables u1..un of the formula");
    d.output("y", 1, "value of the formula");
    d.string("expr").doc("the formula, e.g. \"14*tanh(u1/0.01)\"; t is the time in s");
    d.parameter("inputs", &Expression::inputs_)
        .default_value(1)
        .at_least(1)
        .doc("number of inputs n");
  }

  explicit Expression(const Parameters& p) {
    p.configure(*this);
    const std::string expr = p.string("expr");
    values_.assign(static_cast<std::size_t>(inputs_), 0.0);
    bool uses_time = false;
    try {
      for (int i = 0; i < inputs_; ++i) {
        parser_.DefineVar("u" + std::to_string(i + 1), &values_[static_cast<std::size_t>(i)]);
      }
      parser_.DefineVar("t", &time_);
      parser_.SetExpr(expr);
      uses_time = parser_.GetUsedVar().count("t") > 0;
      // The first evaluation parses the string and builds the bytecode; later ones only run
      // the bytecode and do not allocate.
      parser_.Eval();
    } catch (const mu::Parser::exception_type& e) {
      p.fail("expr", syntax_error(e));
    }
    declare_input_family(inputs_, 1);
    // A formula of t changes even when its inputs do not, so it cannot inherit a constant or
    // held rate from them.
    if (uses_time) set_sample_time(SampleTime::continuous());
  }
  // The parser holds pointers to values_ and time_: the block must stay where it was built.
  Expression(const Expression&) = delete;
  Expression& operator=(const Expression&) = delete;

  void output(const Context& c) const override {
    for (int i = 0; i < inputs_; ++i) values_[static_cast<std::size_t>(i)] = c.input(i)(0);
    time_ = c.time();
    c.output(0)(0) = parser_.Eval();
  }

 private:
  /// "syntax error in expression at character N: MESSAGE", N 1-based; muParser's own
  /// "found at position P" (0-based) suffix is dropped so that only one position is given.
  static std::string syntax_error(const mu::Parser::exception_type& e) {
    std::string message = e.GetMsg();
    for (const char* suffix : {" found at position ", " at position "}) {
      const std::size_t at = message.find(suffix);
      if (at != std::string::npos) {
        message.erase(at);
        break;
      }
    }
    if (!message.empty() && message.back() == '.') message.pop_back();
    std::string text = "syntax error in expression";
    if (e.GetPos() >= 0) text += " at character " + std::to_string(e.GetPos() + 1);
    return text + ": " + message;
  }

  int inputs_ = 1;
  // muParser reads its variables through the pointers bound by DefineVar, so the values of
  // u1..un and t must be written inside the const output(): they are scratch, not state.
  mutable std::vector<double> values_;
  mutable double time_ = 0.0;
  mu::Parser parser_;
};

TANDEM_REGISTER_BLOCK(Expression)

}  // namespace tandem::blocks
