// Pass 7: the contiguous signal buffer and state vectors, and each input's slice.

#include "passes.hpp"

namespace tandem::passes {

void lay_out_signals(const Connections& connections, CompiledDiagram& diagram) {
  for (auto& block : diagram.blocks) {
    int* offsets = port_slots(diagram, block.output_offsets);
    for (std::size_t o = 0; o < block.output_widths.size(); ++o) {
      offsets[o] = diagram.signal_size;
      diagram.signal_size += block.output_widths[o];
    }
    block.state_offset = diagram.state_size;
    diagram.state_size += block.block->continuous_state_size();
    block.discrete_offset = diagram.discrete_state_size;
    diagram.discrete_state_size += block.block->discrete_state_size();
  }
  for (std::size_t b = 0; b < diagram.blocks.size(); ++b) {
    int* offsets = port_slots(diagram, diagram.blocks[b].input_offsets);
    for (std::size_t i = 0; i < connections.driver[b].size(); ++i) {
      const PortRef& d = connections.driver[b][i];
      offsets[i] = diagram.blocks[d.block].output_offsets[d.port];
    }
  }
}

}  // namespace tandem::passes
