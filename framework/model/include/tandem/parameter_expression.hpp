#pragma once
/// Parameter expressions: a number written as a formula (`1/(4)`, `sqrt(2)*pi`), evaluated once
/// when a diagram is compiled, with muParser. `$name` references in a formula are replaced by
/// the value of diagram parameter `name` before it gets here (see the compiler's
/// parameter_references); what is left may use numbers, + - * / ^, parentheses, the constants
/// `pi` and `e`, and muParser's functions (sin, cos, tan, asin, acos, atan, sinh, cosh, tanh,
/// exp, ln, log10, log2, sqrt, abs, sign, rint, min, max, sum, avg) and `c ? a : b`.

#include <optional>
#include <string>

namespace tandem {

/// The value of `text` as a formula, or nothing with the reason in `error` (a syntax error, an
/// unknown name, a result that is not finite).
std::optional<double> evaluate_parameter_expression(const std::string& text, std::string& error);

}  // namespace tandem
