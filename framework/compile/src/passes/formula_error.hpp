#pragma once
/// The message about a formula that cannot be evaluated, as the user wrote it: it quotes the
/// formula with its `$name`s (not the text with the numbers put in, which is what was
/// evaluated) and is located at the place in the formula where the evaluation failed.
/// Internal to the compiler.

#include <cstddef>
#include <string>
#include <vector>

#include "tandem/error.hpp"
#include "tandem/parameter_expression.hpp"
#include "tandem/value.hpp"

namespace tandem::passes {

/// The error `failure` of formula `written` (a scalar of the diagram), prefixed by `what`
/// ("block 'g', parameter 'k'"). `origins[i]` is the offset in `written` of character i of
/// the text evaluated (empty when they are the same text). Located at `where` if the formula
/// was not written in a file (a `--set`), else at its line, with the column of the failure
/// where the formula is on one line.
DiagramError formula_error(const Value& written, const SourceLocation& where,
                           const std::vector<std::size_t>& origins, const FormulaFailure& failure,
                           const std::string& what);

}  // namespace tandem::passes
