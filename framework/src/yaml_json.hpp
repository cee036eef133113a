#pragma once
/// A YAML value as JSON (internal to the framework): numbers as numbers, booleans as booleans,
/// other scalars as strings, sequences and maps as arrays and objects.

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

namespace tandem {

/// `node` as JSON; a plain scalar that reads as a finite number or a boolean becomes one.
nlohmann::ordered_json yaml_to_json(const YAML::Node& node);

}  // namespace tandem
