// Pass 8: the `log:` signals, which may name ports inside subsystems, as buffer slices.

#include "passes.hpp"

namespace tandem::passes {
namespace {

/// The flat (block, port) of a logged `a.b.port`: `a.b` may go down through subsystems and
/// end at a block inside one or at a subsystem, whose exposed output `port` is then meant.
Endpoint resolve_signal(const DiagramSpec& spec, const LogSignalSpec& signal) {
  const DiagramSpec* level = &spec;
  std::string prefix, rest = signal.block;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    const BlockSpec& block = local_block(*level, prefix, rest.substr(0, dot), signal.location);
    if (block.subsystem.empty()) break;
    prefix += block.name + ".";
    level = &block.subsystem.front();
    rest = rest.substr(dot + 1);
  }
  return resolve_output(*level, prefix, rest, signal.port, signal.location);
}

}  // namespace

void resolve_logged_signals(const DiagramSpec& spec, CompiledDiagram& diagram) {
  for (const auto& signal : spec.log.signals) {
    const Endpoint flat = resolve_signal(spec, signal);
    const int b = find_block(diagram, flat.block, signal.location);
    const CompiledBlock& block = diagram.blocks[b];
    const int port = find_port(block, block.block->outputs(), flat.port, "output", signal.location);
    diagram.logged.push_back(
        {signal.block + "." + signal.port, block.output_offsets[port], block.output_widths[port]});
  }
}

}  // namespace tandem::passes
