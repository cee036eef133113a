// Pass 8: the `log:` signals, which may name ports inside subsystems, as buffer slices.

#include "passes.hpp"

namespace tandem::passes {

void resolve_logged_signals(const DiagramSpec& spec, CompiledDiagram& diagram) {
  for (const auto& signal : spec.log.signals) {
    const Endpoint flat = resolve_signal_path(spec, signal.block, signal.port, signal.location);
    const int b = find_block(diagram, flat.block, signal.location);
    const CompiledBlock& block = diagram.blocks[b];
    const int port = find_port(block, block.block->outputs(), flat.port, "output", signal.location);
    diagram.logged.push_back(
        {signal.block + "." + signal.port, block.output_offsets[port], block.output_widths[port]});
  }
}

}  // namespace tandem::passes
