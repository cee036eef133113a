#pragma once
/// A value of the tree as JSON (internal to the framework): numbers as numbers, booleans as
/// booleans, other scalars as strings, lists and maps as arrays and objects.

#include <nlohmann/json.hpp>

#include "tandem/value.hpp"

namespace tandem {

/// `value` as JSON; a number written without a fraction or exponent becomes an integer.
nlohmann::ordered_json value_to_json(const Value& value);

}  // namespace tandem
