#pragma once
/// The parameters a diagram was compiled with, evaluated: what `tandem check --parameters`
/// lists and `tandem run --summary` records, each with its formula as written where it had one
/// (`plant.k = 400  (= 4*$stiffness)`).

#include <string>
#include <vector>

#include "tandem/embed/compiled_diagram.hpp"

namespace tandem {

/// Every diagram parameter (the diagram's, then each subsystem instance's) and every block
/// parameter (blocks in the order of the file, each with the parameters given in the order
/// written, then the defaults of those not given), evaluated.
std::vector<EvaluatedParameter> evaluated_parameters(const CompiledDiagram& diagram);

/// `value` (resolved) with every formula in it evaluated: a string that is a number's formula
/// (`(400)*2`, `sqrt(2)`) becomes the number, in lists and maps too; other strings stay.
Value evaluated_value(const Value& value);

/// Whether `written` (a value as written) is a formula or names a diagram parameter: it has a
/// `$name`, or a string that is a number's formula.
bool written_as_formula(const Value& written);

/// `written` as the user wrote it, for the lists: a scalar's text (`4*$stiffness`, unquoted), a
/// list's elements in brackets (`[1, 2*$wn]`), a map in flow style.
std::string formula_text(const Value& written);

/// `name = VALUE  (= FORMULA)`, or `name = VALUE  (default)`: one line of the list.
std::string parameter_line(const EvaluatedParameter& parameter);

}  // namespace tandem
