// Pass 7: the contiguous signal buffer and state vectors, and each input's slice.

#include "passes.hpp"

namespace tandem::passes {

void lay_out_signals(const Connections& connections, CompiledDiagram& diagram) {
  for (auto& block : diagram.blocks) {
    for (int width : block.output_widths) {
      block.output_offsets.push_back(diagram.signal_size);
      diagram.signal_size += width;
    }
    block.state_offset = diagram.state_size;
    diagram.state_size += block.block->continuous_state_size();
    block.discrete_offset = diagram.discrete_state_size;
    diagram.discrete_state_size += block.block->discrete_state_size();
  }
  for (std::size_t b = 0; b < diagram.blocks.size(); ++b)
    for (const PortRef& d : connections.driver[b])
      diagram.blocks[b].input_offsets.push_back(diagram.blocks[d.block].output_offsets[d.port]);
}

}  // namespace tandem::passes
