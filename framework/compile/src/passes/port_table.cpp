// The port table of a compiled diagram: the widths and signal offsets of every block's inputs
// and outputs in one array, each block's four lists spans of it (CompiledBlock::input_widths
// ...). Four vectors a block cost four heap blocks of a few ints each (32 bytes apiece with the
// allocator's minimum), a large part of what a block keeps once compiled.

#include <algorithm>

#include "passes.hpp"

namespace tandem::passes {

void place_ports(CompiledDiagram& diagram, const std::vector<std::vector<int>>& input_widths,
                 const std::vector<std::vector<int>>& output_widths) {
  std::size_t total = 0;
  for (std::size_t b = 0; b < diagram.blocks.size(); ++b)
    total += 2 * (input_widths[b].size() + output_widths[b].size());
  // Sized once: the spans point into it (a CompiledDiagram moves, its vector's array with it).
  diagram.port_table.assign(total, 0);
  int* next = diagram.port_table.data();
  auto take = [&](std::size_t count, const int* values) {
    if (values != nullptr) std::copy(values, values + count, next);
    const std::span<const int> span(next, count);
    next += count;
    return span;
  };
  for (std::size_t b = 0; b < diagram.blocks.size(); ++b) {
    CompiledBlock& block = diagram.blocks[b];
    block.input_widths = take(input_widths[b].size(), input_widths[b].data());
    block.output_widths = take(output_widths[b].size(), output_widths[b].data());
    block.input_offsets = take(input_widths[b].size(), nullptr);  // lay_out_signals()
    block.output_offsets = take(output_widths[b].size(), nullptr);
  }
}

int* port_slots(CompiledDiagram& diagram, std::span<const int> span) {
  return diagram.port_table.data() + (span.data() - diagram.port_table.data());
}

}  // namespace tandem::passes
