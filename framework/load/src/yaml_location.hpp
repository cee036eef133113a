#pragma once
// Source locations of yaml-cpp nodes (yaml-cpp counts from 0, users from 1).

#include <yaml-cpp/yaml.h>

#include "tandem/error.hpp"

namespace tandem {

inline SourceLocation location_of(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

inline SourceLocation location_of(const std::string& file, const YAML::Node& node) {
  return location_of(file, node.Mark());
}

}  // namespace tandem
