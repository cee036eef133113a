#include "tandem/block.hpp"

#include <stdexcept>

#include "tandem/block_declaration.hpp"

namespace tandem {

void Block::adopt(const BlockDeclaration& declaration) {
  if (declaration_ != nullptr)
    throw std::logic_error("block type '" + declaration.type_name() + "' is configured twice");
  declaration_ = &declaration;
  inputs_ = declaration.input_ports();
  outputs_ = declaration.output_ports();
}

void Block::set_input_width(int port, int width) {
  inputs_.at(static_cast<std::size_t>(port)).width = width;
}

void Block::set_output_width(int port, int width) {
  outputs_.at(static_cast<std::size_t>(port)).width = width;
}

void Block::set_input_feedthrough(int port, bool direct_feedthrough) {
  inputs_.at(static_cast<std::size_t>(port)).direct_feedthrough = direct_feedthrough;
}

namespace {

void add_family(std::vector<PortDeclaration>& ports, const PortDeclaration* family, int count,
                int width, const char* direction) {
  if (family == nullptr)
    throw std::logic_error(std::string("the block type declares no ") + direction + " family");
  for (int i = 1; i <= count; ++i) {
    PortDeclaration port = *family;
    port.name += std::to_string(i);
    port.width = width;
    ports.push_back(std::move(port));
  }
}

}  // namespace

void Block::declare_input_family(int count, int width) {
  if (declaration_ == nullptr) throw std::logic_error("declare_input_family before configure");
  add_family(inputs_, declaration_->input_family(), count, width, "input");
}

void Block::declare_output_family(int count, int width) {
  if (declaration_ == nullptr) throw std::logic_error("declare_output_family before configure");
  add_family(outputs_, declaration_->output_family(), count, width, "output");
}

bool Block::infer_widths(std::span<int> inputs, std::span<int> outputs) const {
  // Element-wise default: all ports declared as inherited share one width.
  int common = kInheritedWidth;
  auto visit = [&](std::span<int> widths, const std::vector<PortDeclaration>& declared) {
    for (std::size_t i = 0; i < widths.size(); ++i) {
      if (declared[i].width != kInheritedWidth || widths[i] == kInheritedWidth) continue;
      if (common == kInheritedWidth) common = widths[i];
      if (widths[i] != common) return false;
    }
    return true;
  };
  if (!visit(inputs, inputs_) || !visit(outputs, outputs_)) return false;
  if (common == kInheritedWidth) return true;
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (inputs_[i].width == kInheritedWidth) inputs[i] = common;
  for (std::size_t i = 0; i < outputs.size(); ++i)
    if (outputs_[i].width == kInheritedWidth) outputs[i] = common;
  return true;
}

}  // namespace tandem
