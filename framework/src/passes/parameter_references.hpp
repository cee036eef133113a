#pragma once
/// `$name` references in parameter values, resolved against a diagram's parameters (internal).

#include <yaml-cpp/yaml.h>

#include <vector>

#include "tandem/diagram_spec.hpp"

namespace tandem::passes {

/// `node` with every `$name` replaced by the value of parameter `name` of `scope`; an unknown
/// name is a DiagramError at `where`.
YAML::Node resolve_references(const YAML::Node& node, const SourceLocation& where,
                              const std::vector<DiagramParameter>& scope, int depth = 0);

}  // namespace tandem::passes
