#pragma once
/// Parameter expressions: a number written as a formula (`1/(4)`, `sqrt(2)*pi`), evaluated once
/// when a diagram is compiled, with muParser. `$name` references in a formula are replaced by
/// the value of diagram parameter `name` before it gets here (see the compiler's
/// parameter_references); what is left may use numbers, + - * / ^, parentheses, the constants
/// `pi` and `e`, and muParser's functions (sin, cos, tan, asin, acos, atan, sinh, cosh, tanh,
/// exp, ln, log10, log2, sqrt, abs, sign, rint, min, max, sum, avg) and `c ? a : b`.

#include <cstddef>
#include <optional>
#include <string>

namespace tandem {

/// Why a formula could not be evaluated, apart from the text evaluated, so that a message can
/// quote the formula as the user wrote it (with its `$name`s) rather than the text evaluated.
struct FormulaFailure {
  enum class Kind { kSyntax, kSeveralValues, kNotFinite };
  Kind kind = Kind::kSyntax;
  /// kSyntax: muParser's reason without " at position N"; kSeveralValues: how many values.
  std::string reason;
  /// Where in the text evaluated (from 0) muParser found the error; npos where it did not say.
  std::size_t position = std::string::npos;

  /// The message about formula `written`: "cannot evaluate 'WRITTEN': REASON", "'WRITTEN' has
  /// N comma-separated values ...", or "'WRITTEN' is not a finite number".
  std::string message(const std::string& written) const;
};

/// The value of `text` as a formula, or nothing with the reason in `failure`.
std::optional<double> evaluate_formula(const std::string& text, FormulaFailure& failure);

/// The value of `text` as a formula, or nothing with the reason in `error` (a syntax error, an
/// unknown name, a result that is not finite), with muParser's position in `text`.
std::optional<double> evaluate_parameter_expression(const std::string& text, std::string& error);

}  // namespace tandem
