#include "tandem/parameter_expression.hpp"

#include <muParser.h>

#include <cmath>
#include <numbers>

namespace tandem {

std::string FormulaFailure::message(const std::string& written) const {
  switch (kind) {
    case Kind::kSeveralValues:
      return "'" + written + "' has " + reason +
             " comma-separated values where one number belongs (a decimal point is '.'; a list "
             "is written [a, b])";
    case Kind::kNotFinite:
      return "'" + written + "' is not a finite number";
    case Kind::kSyntax:
      break;
  }
  return "cannot evaluate '" + written + "': " + reason;
}

std::optional<double> evaluate_formula(const std::string& text, FormulaFailure& failure) {
  // One parser per thread, made once: making one registers muParser's whole function table,
  // which cost more than the evaluation (a run with overrides evaluates its formulas again).
  thread_local mu::Parser parser;
  thread_local bool constants_defined = false;
  if (!constants_defined) {
    parser.DefineConst("pi", std::numbers::pi);
    parser.DefineConst("e", std::numbers::e);
    constants_defined = true;
  }
  failure = FormulaFailure();
  try {
    parser.SetExpr(text);
    const double value = parser.Eval();
    // muParser takes `1,5` as two results and returns the last: a decimal comma or a list
    // written as a formula would silently become its last element.
    if (parser.GetNumResults() != 1) {
      failure.kind = FormulaFailure::Kind::kSeveralValues;
      failure.reason = std::to_string(parser.GetNumResults());
      return std::nullopt;
    }
    if (!std::isfinite(value)) {
      failure.kind = FormulaFailure::Kind::kNotFinite;
      return std::nullopt;
    }
    return value;
  } catch (const mu::Parser::exception_type& e) {
    std::string message = e.GetMsg();
    if (!message.empty() && message.back() == '.') message.pop_back();
    // muParser's messages end with " at position N" where it knows one: kept apart, so that a
    // caller can point into the formula as written instead.
    const int position = e.GetPos();
    const std::string suffix = " at position " + std::to_string(position);
    if (position >= 0 && message.size() > suffix.size() &&
        message.compare(message.size() - suffix.size(), suffix.size(), suffix) == 0) {
      message.resize(message.size() - suffix.size());
      failure.position = static_cast<std::size_t>(position);
    }
    failure.reason = message;
    return std::nullopt;
  }
}

std::optional<double> evaluate_parameter_expression(const std::string& text, std::string& error) {
  FormulaFailure failure;
  const auto value = evaluate_formula(text, failure);
  if (!value) {
    error = failure.message(text);
    if (failure.position != std::string::npos)
      error += " at position " + std::to_string(failure.position);
  }
  return value;
}

}  // namespace tandem
