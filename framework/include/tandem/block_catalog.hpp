#pragma once
/// The registered block types as text for people and as JSON for tools (`tandem blocks`).

#include <string>

#include "tandem/registry.hpp"

namespace tandem {

/// Every block type with its summary, ports and parameters, as plain text.
std::string block_catalog_text(const BlockRegistry& registry);
/// The same as a JSON array of objects {type, summary, inputs, outputs, parameters}.
std::string block_catalog_json(const BlockRegistry& registry);

}  // namespace tandem
