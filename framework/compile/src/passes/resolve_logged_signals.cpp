// Pass 8: the `log:` signals, which may name ports inside subsystems, as buffer slices; and
// find_signal(), the same lookup for a signal named after compilation (the scope's).

#include "passes.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/signal_name.hpp"

namespace tandem::passes {

void resolve_logged_signals(const DiagramSpec& spec, CompiledDiagram& diagram) {
  for (const auto& signal : spec.log.signals) {
    const Endpoint flat = resolve_signal_path(spec, signal.block, signal.port, signal.location);
    const int b = find_block(diagram, flat.block, signal.location);
    const CompiledBlock& block = diagram.blocks[b];
    const int port = find_port(block, block.block->outputs(), flat.port, "output", signal.location);
    diagram.logged.push_back({signal_name(signal.block, signal.port), block.output_offsets[port],
                              block.output_widths[port], block.block->outputs()[port].unit_text});
  }
}

}  // namespace tandem::passes

namespace tandem {

LoggedSignal find_signal(const CompiledDiagram& diagram, const std::string& name,
                         const SourceLocation& where) {
  const auto malformed = [&]() {
    return DiagramError(where,
                        "a signal is written block.port or block.port[i], got '" + name + "'");
  };
  std::string signal = name;
  int element = -1;
  if (const auto open = name.find('['); open != std::string::npos) {
    const auto close = name.find(']', open);
    const std::string index =
        name.substr(open + 1, close == std::string::npos ? 0 : close - open - 1);
    if (close != name.size() - 1 || index.empty() || index.size() > 9 ||
        index.find_first_not_of("0123456789") != std::string::npos)
      throw malformed();
    element = std::stoi(index);
    signal = name.substr(0, open);
  }
  const auto dot = signal.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == signal.size()) throw malformed();
  const LogSignalSpec spec{signal.substr(0, dot), signal.substr(dot + 1), where};
  const passes::Endpoint flat =
      passes::resolve_compiled_signal_path(diagram, spec.block, spec.port, spec.location);
  const int b = passes::find_block(diagram, flat.block, where);
  const CompiledBlock& block = diagram.blocks[b];
  const int port = passes::find_port(block, block.block->outputs(), flat.port, "output", where);
  const PortDeclaration& declared = block.block->outputs()[port];
  LoggedSignal found{signal, block.output_offsets[port], block.output_widths[port],
                     declared.unit_text};
  if (element >= 0) {
    if (element >= found.width)
      throw DiagramError(where, "'" + signal + "' has " + std::to_string(found.width) + " element" +
                                    (found.width == 1 ? "" : "s") + ", so '" + name +
                                    "' does not exist");
    found = {name, found.offset + element, 1,
             element_unit(declared.unit_text, element, found.width)};
  }
  return found;
}

}  // namespace tandem
