// Pass 4: a width for every port, from the declared ones, along the wires and through the
// blocks' own rules.

#include "passes.hpp"

namespace tandem::passes {

void infer_widths(const Connections& connections, const std::vector<WireSpec>& wires,
                  CompiledDiagram& diagram, Diagnostics& diagnostics) {
  auto& blocks = diagram.blocks;
  const std::size_t n = blocks.size();
  std::vector<std::vector<int>> in(n), out(n);
  for (std::size_t b = 0; b < n; ++b) {
    for (const auto& port : blocks[b].block->inputs()) in[b].push_back(port.width);
    for (const auto& port : blocks[b].block->outputs()) out[b].push_back(port.width);
  }
  // A wire found inconsistent is reported once and then left out, so that the rest of the
  // diagram is still checked.
  std::vector<std::vector<bool>> mismatched(n);
  for (std::size_t b = 0; b < n; ++b) mismatched[b].assign(in[b].size(), false);
  std::vector<bool> refused(n, false);
  auto check_wire = [&](std::size_t b, std::size_t i) {
    if (mismatched[b][i]) return false;
    const PortRef d = connections.driver[b][i];
    int& driven = in[b][i];
    int& driving = out[d.block][d.port];
    if (driving != kInheritedWidth && driven == kInheritedWidth) {
      driven = driving;
      return true;
    }
    if (driving == kInheritedWidth && driven != kInheritedWidth) {
      driving = driven;
      return true;
    }
    if (driving != driven) {
      const WireSpec& wire = wires[connections.wire[b][i]];
      diagnostics.add(DiagramError(
          wire.location, "width mismatch: " + wire.from_block + "." + wire.from_port + " has " +
                             std::to_string(driving) + " element(s) but " + wire.to_block + "." +
                             wire.to_port + " expects " + std::to_string(driven)));
      mismatched[b][i] = true;
    }
    return false;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t b = 0; b < n; ++b)
      for (std::size_t i = 0; i < in[b].size(); ++i) changed |= check_wire(b, i);
    for (std::size_t b = 0; b < n; ++b) {
      if (refused[b]) continue;
      const auto before_in = in[b];
      const auto before_out = out[b];
      if (!blocks[b].block->infer_widths(in[b], out[b])) {
        std::string widths;
        const auto& ports = blocks[b].block->inputs();
        for (std::size_t i = 0; i < ports.size(); ++i)
          widths += (i ? ", " : "") + ports[i].name + "=" +
                    (in[b][i] == kInheritedWidth ? "?" : std::to_string(in[b][i]));
        diagnostics.add(DiagramError(
            blocks[b].location, "block '" + blocks[b].name + "' (" + blocks[b].type +
                                    ") cannot take the widths of its inputs (" + widths + ")"));
        refused[b] = true;
        continue;
      }
      changed |= before_in != in[b] || before_out != out[b];
    }
  }
  // An undetermined width after a mismatch follows from it.
  if (!diagnostics.errors.empty()) return;
  for (std::size_t b = 0; b < n; ++b) {
    CompiledBlock& block = blocks[b];
    for (std::size_t o = 0; o < out[b].size(); ++o)
      if (out[b][o] == kInheritedWidth || out[b][o] <= 0)
        throw DiagramError(block.location, "cannot determine the width of output '" + block.name +
                                               "." + block.block->outputs()[o].name +
                                               "'; give the block an explicit width");
    block.input_widths = in[b];
    block.output_widths = out[b];
  }
}

}  // namespace tandem::passes
