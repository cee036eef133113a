// Pass 4: a width for every port, from the declared ones, along the wires and through the
// blocks' own rules.

#include <deque>
#include <unordered_map>

#include "passes.hpp"

namespace tandem::passes {

void infer_widths(const Connections& connections, const FlatDiagram& flat, CompiledDiagram& diagram,
                  Diagnostics& diagnostics) {
  const std::vector<WireSpec>& wires = flat.wires;
  // The subsystems each block sits in, for messages (filled at the first need).
  std::unordered_map<std::string, const std::string*> trails;
  auto trail_of = [&](const std::string& block) -> std::string {
    if (trails.empty())
      for (const auto& flat_block : flat.blocks) trails[flat_block.name] = &flat_block.trail;
    const auto it = trails.find(block);
    return it == trails.end() || it->second->empty() ? "" : " (" + *it->second + ")";
  };
  auto& blocks = diagram.blocks;
  const std::size_t n = blocks.size();
  std::vector<std::vector<int>> in(n), out(n);
  // readers[b][o]: the (block, input) pairs that output o of block b drives.
  std::vector<std::vector<std::vector<PortRef>>> readers(n);
  for (std::size_t b = 0; b < n; ++b) {
    for (const auto& port : blocks[b].block->inputs()) in[b].push_back(port.width);
    for (const auto& port : blocks[b].block->outputs()) out[b].push_back(port.width);
    readers[b].resize(out[b].size());
  }
  for (std::size_t b = 0; b < n; ++b)
    for (std::size_t i = 0; i < in[b].size(); ++i) {
      const PortRef d = connections.driver[b][i];
      readers[d.block][d.port].push_back({static_cast<int>(b), static_cast<int>(i)});
    }
  // A wire found inconsistent is reported once and then left out, so that the rest of the
  // diagram is still checked.
  std::vector<std::vector<bool>> mismatched(n);
  for (std::size_t b = 0; b < n; ++b) mismatched[b].assign(in[b].size(), false);
  std::vector<bool> refused(n, false);

  // A worklist: a block is looked at again only when a width at one of its ports became known,
  // so that the pass is linear in the wires (a chain declared in reverse is not one hop per
  // sweep over the whole diagram).
  std::deque<int> work;
  std::vector<bool> queued(n, true);
  for (std::size_t b = 0; b < n; ++b) work.push_back(static_cast<int>(b));
  auto enqueue = [&](int b) {
    if (!queued[b]) {
      queued[b] = true;
      work.push_back(b);
    }
  };
  // Makes the two ends of wire (b, i) agree; the block at the other end is queued if it learnt
  // a width.
  auto settle_wire = [&](int b, int i) {
    if (mismatched[b][i]) return;
    const PortRef d = connections.driver[b][i];
    int& driven = in[b][i];
    int& driving = out[d.block][d.port];
    if (driving != kInheritedWidth && driven == kInheritedWidth) {
      driven = driving;
      enqueue(b);
    } else if (driving == kInheritedWidth && driven != kInheritedWidth) {
      driving = driven;
      enqueue(d.block);
    } else if (driving != driven) {
      // The ends as the wire writes them (`motor.load`, not the inner port it feeds).
      const WireSpec& wire = wires[connections.wire[b][i]];
      const std::string from =
          wire.written_from.empty() ? wire.from_block + "." + wire.from_port : wire.written_from;
      const std::string to =
          wire.written_to.empty() ? wire.to_block + "." + wire.to_port : wire.written_to;
      diagnostics.add(DiagramError(
          wire.location, "width mismatch: " + from + " has " + std::to_string(driving) +
                             " element(s) but " + to + " expects " + std::to_string(driven) +
                             (wire.trail.empty() ? "" : " (" + wire.trail + ")")));
      mismatched[b][i] = true;
    }
  };
  while (!work.empty()) {
    const int b = work.front();
    work.pop_front();
    queued[b] = false;
    if (refused[b]) continue;
    for (std::size_t i = 0; i < in[b].size(); ++i) settle_wire(b, static_cast<int>(i));
    if (!blocks[b].block->infer_widths(in[b], out[b])) {
      std::string widths;
      const auto& ports = blocks[b].block->inputs();
      for (std::size_t i = 0; i < ports.size(); ++i) {
        widths += (i ? ", " : "") + ports[i].name + "=" +
                  (in[b][i] == kInheritedWidth ? "?" : std::to_string(in[b][i]));
        // An input fed through a subsystem's exposed input: the name its user wires.
        const int w = connections.wire[b][i];
        if (w >= 0 && !wires[w].written_to.empty()) widths += " from " + wires[w].written_to;
      }
      const std::string why = blocks[b].block->width_error(in[b]);
      diagnostics.add(DiagramError(
          blocks[b].location(),
          "block '" + blocks[b].name + "' (" + blocks[b].type + ") " +
              (why.empty() ? "cannot take the widths of its inputs (" + widths + ")" : why) +
              trail_of(blocks[b].name)));
      refused[b] = true;
      continue;
    }
    // What the block's rule decided flows to both sides.
    for (std::size_t i = 0; i < in[b].size(); ++i) settle_wire(b, static_cast<int>(i));
    for (const auto& port_readers : readers[b])
      for (const PortRef& reader : port_readers) settle_wire(reader.block, reader.port);
  }
  // An undetermined width after a mismatch follows from it.
  if (!diagnostics.errors.empty()) return;
  for (std::size_t b = 0; b < n; ++b) {
    CompiledBlock& block = blocks[b];
    for (std::size_t o = 0; o < out[b].size(); ++o)
      if (out[b][o] == kInheritedWidth || out[b][o] <= 0)
        throw DiagramError(block.location(), "cannot determine the width of output '" + block.name +
                                                 "." + block.block->outputs()[o].name +
                                                 "'; give the block an explicit width");
  }
  place_ports(diagram, in, out);
}

}  // namespace tandem::passes
