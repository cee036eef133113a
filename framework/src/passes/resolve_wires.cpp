// Pass 3: each wire connected to the ports it names; every input driven exactly once.

#include "passes.hpp"

namespace tandem::passes {

Connections resolve_wires(const std::vector<WireSpec>& wires, const CompiledDiagram& diagram) {
  Connections c;
  c.driver.resize(diagram.blocks.size());
  c.wire.resize(diagram.blocks.size());
  for (std::size_t b = 0; b < diagram.blocks.size(); ++b) {
    c.driver[b].assign(diagram.blocks[b].block->inputs().size(), PortRef{});
    c.wire[b].assign(diagram.blocks[b].block->inputs().size(), -1);
  }
  for (std::size_t w = 0; w < wires.size(); ++w) {
    const WireSpec& wire = wires[w];
    const int from = find_block(diagram, wire.from_block, wire.location);
    const int to = find_block(diagram, wire.to_block, wire.location);
    const CompiledBlock& source = diagram.blocks[from];
    const CompiledBlock& sink = diagram.blocks[to];
    const int out_port =
        find_port(source, source.block->outputs(), wire.from_port, "output", wire.from_location);
    const int in_port =
        find_port(sink, sink.block->inputs(), wire.to_port, "input", wire.to_location);
    if (c.driver[to][in_port].block >= 0) {
      const WireSpec& first = wires[c.wire[to][in_port]];
      throw DiagramError(wire.location, "input '" + wire.to_block + "." + wire.to_port +
                                            "' is driven twice: by " + first.from_block + "." +
                                            first.from_port + " (line " +
                                            std::to_string(first.location.line) + ") and by " +
                                            wire.from_block + "." + wire.from_port);
    }
    c.driver[to][in_port] = {from, out_port};
    c.wire[to][in_port] = static_cast<int>(w);
  }
  for (std::size_t b = 0; b < diagram.blocks.size(); ++b) {
    const auto& inputs = diagram.blocks[b].block->inputs();
    for (std::size_t i = 0; i < inputs.size(); ++i)
      if (c.driver[b][i].block < 0)
        throw DiagramError(diagram.blocks[b].location, "input '" + diagram.blocks[b].name + "." +
                                                           inputs[i].name +
                                                           "' is not driven by any wire");
  }
  return c;
}

}  // namespace tandem::passes
