// Pass 3: each wire connected to the ports it names; every input driven exactly once.

#include <set>

#include "passes.hpp"

namespace tandem::passes {

Connections resolve_wires(const std::vector<WireSpec>& wires, const CompiledDiagram& diagram,
                          Diagnostics& diagnostics) {
  Connections c;
  c.driver.resize(diagram.blocks.size());
  c.wire.resize(diagram.blocks.size());
  for (std::size_t b = 0; b < diagram.blocks.size(); ++b) {
    c.driver[b].assign(diagram.blocks[b].block->inputs().size(), PortRef{});
    c.wire[b].assign(diagram.blocks[b].block->inputs().size(), -1);
  }
  // Blocks with a bad wire into them: their undriven inputs follow from that error.
  std::set<std::string> miswired;
  for (std::size_t w = 0; w < wires.size(); ++w) {
    const WireSpec& wire = wires[w];
    if (diagnostics.broken_blocks.count(wire.from_block) > 0 ||
        diagnostics.broken_blocks.count(wire.to_block) > 0) {
      miswired.insert(wire.to_block);
      continue;
    }
    try {
      const int from = find_block(diagram, wire.from_block, wire.location);
      int to = -1;
      try {
        to = find_block(diagram, wire.to_block, wire.location);
      } catch (const DiagramError&) {
        // Which block was meant is a guess, so no input counts as undriven because of it.
        diagnostics.wiring_incomplete = true;
        throw;
      }
      const CompiledBlock& source = diagram.blocks[from];
      const CompiledBlock& sink = diagram.blocks[to];
      int out_port = -1, in_port = -1;
      try {
        out_port = find_port(source, source.block->outputs(), wire.from_port, "output",
                             wire.from_location);
        in_port = find_port(sink, sink.block->inputs(), wire.to_port, "input", wire.to_location);
      } catch (const DiagramError&) {
        miswired.insert(wire.to_block);
        throw;
      }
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
    } catch (const DiagramError& e) {
      diagnostics.add(e);
    }
  }
  for (std::size_t b = 0; b < diagram.blocks.size(); ++b) {
    if (diagnostics.wiring_incomplete || miswired.count(diagram.blocks[b].name) > 0 ||
        diagnostics.miswired_blocks.count(diagram.blocks[b].name) > 0)
      continue;
    const auto& inputs = diagram.blocks[b].block->inputs();
    std::vector<std::string> undriven;
    for (std::size_t i = 0; i < inputs.size(); ++i)
      if (c.driver[b][i].block < 0)
        undriven.push_back("'" + diagram.blocks[b].name + "." + inputs[i].name + "'");
    if (undriven.empty()) continue;
    std::string names = undriven.front();
    for (std::size_t i = 1; i < undriven.size(); ++i)
      names += (i + 1 == undriven.size() ? " and " : ", ") + undriven[i];
    diagnostics.add(DiagramError(diagram.blocks[b].location,
                                 (undriven.size() == 1 ? "input " : "inputs ") + names +
                                     (undriven.size() == 1 ? " is" : " are") +
                                     " not driven by any wire"));
  }
  return c;
}

}  // namespace tandem::passes
