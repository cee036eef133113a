/// math_function: y = f(u) element-wise, f one of the usual functions of one variable.

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Applies one function of one variable to every element of its input, natively (Simulink's
/// Math Function and Trigonometric Function blocks): `{type: math_function, function: tanh}`.
/// An `expression` computes any formula, at the cost of an interpreter (about 50 ns a call
/// against a few here), which counts where the formula sits inside a solver's stages.
class MathFunction final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("math_function").summary("y = f(u) element-wise: tanh, sin, exp, sqrt, abs, ...");
    d.input("u", "w", "input");
    d.output("y", kInheritedWidth, "f(u)");
    std::vector<std::string> names;
    for (const auto& entry : kFunctions) names.emplace_back(entry.name);
    d.string("function")
        .one_of(names)
        .doc(
            "the function: sin cos tan asin acos atan sinh cosh tanh exp log (natural) log10 sqrt "
            "abs sign (-1, 0 or 1) square (u^2) reciprocal (1/u)");
  }

  explicit MathFunction(const Parameters& p) {
    p.configure(*this);
    const std::string name = p.string("function");
    for (const auto& entry : kFunctions)
      if (name == entry.name) function_ = entry.function;
  }

  void output(const Context& c) const override {
    if (c.input_width(0) == 1) {
      c.scalar_output(0) = function_(c.scalar_input(0));
      return;
    }
    const auto u = c.input(0);
    auto y = c.output(0);
    for (Eigen::Index i = 0; i < u.size(); ++i) y(i) = function_(u(i));
  }

  bool scalar_operation(ScalarOperation& operation) const override {
    operation.kind = ScalarOperation::Kind::kFunction;
    operation.function = function_;
    return true;
  }

 private:
  using Function = double (*)(double);
  struct Named {
    const char* name;
    Function function;
  };
  static double sign(double u) { return u > 0.0 ? 1.0 : u < 0.0 ? -1.0 : 0.0; }
  static double square(double u) { return u * u; }
  static double reciprocal(double u) { return 1.0 / u; }
  static inline const std::array<Named, 17> kFunctions = {{
      {"sin", [](double u) { return std::sin(u); }},
      {"cos", [](double u) { return std::cos(u); }},
      {"tan", [](double u) { return std::tan(u); }},
      {"asin", [](double u) { return std::asin(u); }},
      {"acos", [](double u) { return std::acos(u); }},
      {"atan", [](double u) { return std::atan(u); }},
      {"sinh", [](double u) { return std::sinh(u); }},
      {"cosh", [](double u) { return std::cosh(u); }},
      {"tanh", [](double u) { return std::tanh(u); }},
      {"exp", [](double u) { return std::exp(u); }},
      {"log", [](double u) { return std::log(u); }},
      {"log10", [](double u) { return std::log10(u); }},
      {"sqrt", [](double u) { return std::sqrt(u); }},
      {"abs", [](double u) { return std::abs(u); }},
      {"sign", &MathFunction::sign},
      {"square", &MathFunction::square},
      {"reciprocal", &MathFunction::reciprocal},
  }};

  Function function_ = nullptr;
};

TANDEM_REGISTER_BLOCK(MathFunction)

}  // namespace tandem::blocks
