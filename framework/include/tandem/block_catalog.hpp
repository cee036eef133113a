#pragma once
/// The registered block types as text for people, as Markdown for the block reference
/// (docs/blocks.md) and as JSON for tools (`tandem blocks`).

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

#include "tandem/registry.hpp"

namespace tandem {

/// Every block type with its summary, ports and parameters, as plain text.
std::string block_catalog_text(const BlockRegistry& registry);
/// The same as a JSON array of objects {type, summary, inputs, outputs, parameters}.
std::string block_catalog_json(const BlockRegistry& registry);
/// The same as a Markdown reference: an index, then a heading per type with its summary, a
/// table of its ports and a table of its parameters (what `tandem blocks --markdown` prints and
/// docs/blocks.md holds).
std::string block_catalog_markdown(const BlockRegistry& registry);

/// The documented default of `parameter` as a YAML value of the parameter's type (a number, a
/// list of numbers, a list of rows, a string or a boolean), or nothing when the parameter is
/// required or its default is prose such as "size of x0" or "zeros".
std::optional<YAML::Node> parameter_default_value(const ParameterDoc& parameter);

}  // namespace tandem
