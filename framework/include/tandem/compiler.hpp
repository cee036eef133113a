#pragma once
/// The compiler: builds the blocks of a DiagramSpec, checks and sorts the wiring, resolves
/// widths and sample times, and lays out the buffers.

#include "tandem/compiled_diagram.hpp"
#include "tandem/diagram_spec.hpp"
#include "tandem/registry.hpp"

namespace tandem {

/// Compiles `spec` with the blocks of `registry`. Throws DiagramError on any bad input:
/// unknown type, port or parameter, an input driven twice or not at all, a width mismatch,
/// an algebraic loop, a period that is not a multiple of the base step.
CompiledDiagram compile(const DiagramSpec& spec,
                        const BlockRegistry& registry = BlockRegistry::instance());

}  // namespace tandem
