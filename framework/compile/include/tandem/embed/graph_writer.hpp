#pragma once
/// Graphviz DOT of a compiled diagram: one record node per block with its ports as fields,
/// one edge per wire, labelled with the width when it is not 1.

#include <string>

#include "tandem/embed/compiled_diagram.hpp"

namespace tandem {

/// The diagram as a DOT digraph (render with `dot -Tsvg`).
std::string to_dot(const CompiledDiagram& diagram);

}  // namespace tandem
