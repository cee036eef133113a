#pragma once
/// The registered block types as text for people, as Markdown for the block reference
/// (docs/blocks.md) and as JSON for tools (`tandem blocks`), all from the block declarations.

#include <string>

#include "tandem/registry.hpp"

namespace tandem {

/// Every block type with its summary, ports and parameters, as plain text.
std::string block_catalog_text(const BlockRegistry& registry);
/// One block type as plain text (`tandem blocks TYPE`).
std::string block_type_text(const BlockDeclaration& declaration);
/// The same as a JSON array of objects {type, summary, inputs, outputs, parameters}; a
/// parameter is {name, type, required, default (a JSON value), unit, allowed, description}.
std::string block_catalog_json(const BlockRegistry& registry);
/// The same as a Markdown reference: an index, then a heading per type with its summary, a
/// table of its ports and a table of its parameters (what `tandem blocks --markdown` prints and
/// docs/blocks.md holds).
std::string block_catalog_markdown(const BlockRegistry& registry);

/// A port's width as documented ("3", "w", "widths[i]") and a family's name ("u1..un").
std::string port_width_text(const PortDeclaration& port);
/// A parameter's description for docs and editors: its doc, then unit, allowed values and
/// default, e.g. "time constant (s; > 0; default 0.1)".
std::string parameter_summary(const ParameterDeclaration& parameter);
/// The ports of `declaration` in document order with the family written `u1..un`.
std::vector<PortDeclaration> documented_inputs(const BlockDeclaration& declaration);
std::vector<PortDeclaration> documented_outputs(const BlockDeclaration& declaration);

}  // namespace tandem
