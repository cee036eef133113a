// Pass 3: each wire connected to the ports it names; every input driven exactly once.

#include <algorithm>
#include <set>
#include <unordered_map>

#include "passes.hpp"
#include "subsystem_trail.hpp"

namespace tandem::passes {

namespace {

/// A wire's source as it is written (`motor.speed`, not the inner `motor.w.y`).
std::string written_source(const WireSpec& wire) {
  return wire.written_from.empty() ? wire.from_block + "." + wire.from_port : wire.written_from;
}

/// A wire's sink as it is written (`motor.load`, not the inner `motor.inputs_mux.u2`).
std::string written_sink(const WireSpec& wire) {
  return wire.written_to.empty() ? wire.to_block + "." + wire.to_port : wire.written_to;
}

/// " (in subsystem ...)" for a message about something inside a subsystem, "" at the top.
std::string in_trail(const std::string& trail) {
  return trail.empty() ? std::string() : " (" + trail + ")";
}

/// Where `wire` is, for a message located at another place: its line if it is in `file`,
/// else its whole location.
std::string place_of(const WireSpec& wire, const std::string& file) {
  return wire.location.file == file && wire.location.line > 0
             ? "line " + std::to_string(wire.location.line)
             : wire.location.str();
}

}  // namespace

Connections resolve_wires(const FlatDiagram& flat, const CompiledDiagram& diagram,
                          Diagnostics& diagnostics) {
  const std::vector<WireSpec>& wires = flat.wires;
  Connections c;
  c.driver.resize(diagram.blocks.size());
  c.wire.resize(diagram.blocks.size());
  for (std::size_t b = 0; b < diagram.blocks.size(); ++b) {
    c.driver[b].assign(diagram.blocks[b].block->inputs().size(), PortRef{});
    c.wire[b].assign(diagram.blocks[b].block->inputs().size(), -1);
  }
  // The subsystems each block sits in, for messages (filled at the first need).
  std::unordered_map<std::string, const std::string*> trails;
  auto trail_of = [&](const std::string& block) -> std::string {
    if (trails.empty())
      for (const auto& flat_block : flat.blocks) trails[flat_block.name] = &flat_block.trail;
    const auto it = trails.find(block);
    return it == trails.end() ? std::string() : *it->second;
  };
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
      } catch (const DiagramError& e) {
        miswired.insert(wire.to_block);
        // Named where the block is: the wire's file, or the file of the subsystem whose
        // exposed port names it.
        throw within_subsystem(e, trail_of(wire.from_block));
      }
      try {
        in_port = find_port(sink, sink.block->inputs(), wire.to_port, "input", wire.to_location);
      } catch (const DiagramError& e) {
        miswired.insert(wire.to_block);
        throw within_subsystem(e, trail_of(wire.to_block));
      }
      if (c.driver[to][in_port].block >= 0) {
        // Named as this wire writes it; the first one's name for it too if that differs (a
        // wire inside the subsystem to the port it exposes).
        const WireSpec& first = wires[c.wire[to][in_port]];
        const std::string first_sink = written_sink(first);
        throw DiagramError(
            wire.location,
            "input '" + written_sink(wire) + "' is driven twice: by " + written_source(first) +
                " (" + place_of(first, wire.location.file) +
                (first_sink != written_sink(wire) ? ", into '" + first_sink + "'" : "") +
                ") and by " + written_source(wire) + in_trail(wire.trail));
      }
      c.driver[to][in_port] = {from, out_port};
      c.wire[to][in_port] = static_cast<int>(w);
    } catch (const DiagramError& e) {
      diagnostics.add(e);
    }
  }
  // Undriven inputs, reported per block, except those a subsystem exposes: per instance, by
  // the name its user writes (`motor.load`), at the instance (`motor:` in the user's file).
  struct Undriven {
    SourceLocation where;
    std::string trail;
    std::vector<std::string> names;
  };
  std::vector<Undriven> undriven;
  std::unordered_map<std::string, std::size_t> by_owner;  // block or instance -> undriven
  for (std::size_t b = 0; b < diagram.blocks.size(); ++b) {
    if (diagnostics.wiring_incomplete || miswired.count(diagram.blocks[b].name) > 0 ||
        diagnostics.miswired_blocks.count(diagram.blocks[b].name) > 0)
      continue;
    const CompiledBlock& block = diagram.blocks[b];
    const auto& inputs = block.block->inputs();
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (c.driver[b][i].block >= 0) continue;
      const std::string name = block.name + "." + inputs[i].name;
      const auto exposed = flat.exposed_inputs.find(name);
      std::string owner = block.name;
      Undriven entry{block.location(), {}, {}};
      std::string shown = name;
      if (exposed != flat.exposed_inputs.end()) {
        owner = exposed->second.instance;
        entry = {exposed->second.location, exposed->second.trail, {}};
        shown = exposed->second.name;
      } else {
        entry.trail = trail_of(block.name);
      }
      auto [it, added] = by_owner.emplace(owner, undriven.size());
      if (added) undriven.push_back(std::move(entry));
      auto& names = undriven[it->second].names;
      const std::string quoted = "'" + shown + "'";
      if (std::find(names.begin(), names.end(), quoted) == names.end()) names.push_back(quoted);
    }
  }
  for (const auto& entry : undriven) {
    std::string names = entry.names.front();
    for (std::size_t i = 1; i < entry.names.size(); ++i)
      names += (i + 1 == entry.names.size() ? " and " : ", ") + entry.names[i];
    diagnostics.add(
        DiagramError(entry.where, (entry.names.size() == 1 ? "input " : "inputs ") + names +
                                      (entry.names.size() == 1 ? " is" : " are") +
                                      " not driven by any wire" + in_trail(entry.trail)));
  }
  return c;
}

}  // namespace tandem::passes
