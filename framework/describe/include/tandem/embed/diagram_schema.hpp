#pragma once
/// A JSON Schema (draft 2020-12) of diagram files, generated from the block registry, so that
/// editors with a YAML language server validate and complete diagrams (`tandem schema`).

#include <string>

#include "tandem/registry.hpp"

namespace tandem {

/// The JSON Schema of a diagram file: its sections (name, rate, duration, solver, parameters,
/// blocks, wires, log, extends, plugins, inputs, outputs) and, per registered block type, the
/// block's parameters with their types, defaults and descriptions (unknown parameters are
/// errors, required ones required), plus `period`, `type: subsystem` blocks and `$name`
/// references. Diagrams that list `plugins:` may use block types the registry does not know.
/// `closed`: the registry holds every plugin the diagrams load (`tandem schema --plugin`), so a
/// type it does not know is an error in diagrams with `plugins:` too; otherwise such diagrams
/// may use any type (their known types' parameters are still checked). Hovering a block's
/// `type:` shows that type's summary, ports and parameters. Uses only keywords that draft-07
/// language servers understand as well.
std::string diagram_schema_json(const BlockRegistry& registry, bool closed = false);

}  // namespace tandem
