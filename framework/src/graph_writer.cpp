#include "tandem/graph_writer.hpp"

#include <sstream>

namespace tandem {
namespace {

std::string escape_record(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '{' || ch == '}' || ch == '|' || ch == '<' || ch == '>' || ch == '"' || ch == ' ')
      out += '\\';
    out += ch;
  }
  return out;
}

std::string ports_field(const std::vector<PortDeclaration>& ports, const char* prefix) {
  std::string field;
  for (std::size_t i = 0; i < ports.size(); ++i) {
    if (i) field += "|";
    field += "<" + std::string(prefix) + ports[i].name + "> " + escape_record(ports[i].name);
  }
  return field;
}

}  // namespace

std::string to_dot(const CompiledDiagram& diagram) {
  std::ostringstream dot;
  dot << "digraph " << '"' << diagram.spec.name << '"' << " {\n"
      << "  rankdir=LR;\n  node [shape=record, fontname=\"Helvetica\", fontsize=10];\n"
      << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (const auto& block : diagram.blocks) {
    std::string label = "{";
    const auto& inputs = block.block->inputs();
    const auto& outputs = block.block->outputs();
    if (!inputs.empty()) label += "{" + ports_field(inputs, "in_") + "}|";
    label += escape_record(block.name) + "\\n(" + escape_record(block.type) + ")";
    if (!outputs.empty()) label += "|{" + ports_field(outputs, "out_") + "}";
    label += "}";
    dot << "  \"" << block.name << "\" [label=\"" << label << "\"];\n";
  }
  for (const auto& wire : diagram.spec.wires) {
    const int to = diagram.find_block(wire.to_block);
    int width = 1;
    const auto& inputs = diagram.blocks[to].block->inputs();
    for (std::size_t i = 0; i < inputs.size(); ++i)
      if (inputs[i].name == wire.to_port) width = diagram.blocks[to].input_widths[i];
    dot << "  \"" << wire.from_block << "\":\"out_" << wire.from_port << "\" -> \"" << wire.to_block
        << "\":\"in_" << wire.to_port << "\"";
    if (width != 1) dot << " [label=\"" << width << "\"]";
    dot << ";\n";
  }
  dot << "}\n";
  return dot.str();
}

}  // namespace tandem
