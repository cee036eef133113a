// What a compiled diagram keeps of its spec: the settings, the diagram parameters and metrics,
// and the subsystems, which signal paths go through (find_signal()); not the blocks' values, so
// that the document is freed once the diagram is compiled.

#include "passes.hpp"

namespace tandem::passes {

DiagramSpec outline_spec(const DiagramSpec& spec) {
  DiagramSpec outline;
  outline.file = spec.file;
  outline.name = spec.name;
  outline.rate = spec.rate;
  outline.duration = spec.duration;
  outline.duration_location = spec.duration_location;
  outline.solver = spec.solver;
  // Values share only their own elements, never the rest of the document.
  outline.parameters = spec.parameters;
  outline.metrics = spec.metrics;
  outline.log = spec.log;
  outline.plugins = spec.plugins;
  outline.inputs = spec.inputs;
  outline.outputs = spec.outputs;
  for (const auto& block : spec.blocks) {
    if (block.subsystem.empty()) continue;
    BlockSpec subsystem;
    subsystem.name = block.name;
    subsystem.type = block.type;
    subsystem.location = block.location;
    subsystem.type_location = block.type_location;
    subsystem.subsystem.push_back(outline_spec(block.subsystem.front()));
    outline.block_index.emplace(subsystem.name, outline.blocks.size());
    outline.blocks.push_back(std::move(subsystem));
  }
  return outline;
}

}  // namespace tandem::passes
