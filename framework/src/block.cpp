#include "tandem/block.hpp"

#include <stdexcept>

#include "tandem/block_declaration.hpp"

namespace tandem {

void Block::adopt(const BlockDeclaration& declaration) {
  if (declaration_ != nullptr)
    throw std::logic_error("block type '" + declaration.type_name() + "' is configured twice");
  declaration_ = &declaration;
  inputs_ = declaration.shared_inputs();
  outputs_ = declaration.shared_outputs();
}

const std::vector<PortDeclaration>& Block::no_ports() {
  static const std::vector<PortDeclaration> none;
  return none;
}

std::vector<PortDeclaration>& Block::own(std::shared_ptr<const std::vector<PortDeclaration>>& ports,
                                         std::shared_ptr<std::vector<PortDeclaration>>& owned) {
  if (owned == nullptr) {
    owned = ports ? std::make_shared<std::vector<PortDeclaration>>(*ports)
                  : std::make_shared<std::vector<PortDeclaration>>();
    ports = owned;
  }
  return *owned;
}

void Block::set_input_width(int port, int width) {
  own(inputs_, own_inputs_).at(static_cast<std::size_t>(port)).width = width;
}

void Block::set_output_width(int port, int width) {
  own(outputs_, own_outputs_).at(static_cast<std::size_t>(port)).width = width;
}

void Block::set_input_feedthrough(int port, bool direct_feedthrough) {
  own(inputs_, own_inputs_).at(static_cast<std::size_t>(port)).direct_feedthrough =
      direct_feedthrough;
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
  // Still the declared ports: the shared list with the family's members.
  if (own_inputs_ == nullptr && inputs_->size() == declaration_->input_ports().size()) {
    if (declaration_->input_family() == nullptr)
      throw std::logic_error("the block type declares no input family");
    inputs_ = declaration_->shared_inputs(count, width);
    return;
  }
  add_family(own(inputs_, own_inputs_), declaration_->input_family(), count, width, "input");
}

void Block::declare_output_family(int count, int width) {
  if (declaration_ == nullptr) throw std::logic_error("declare_output_family before configure");
  if (own_outputs_ == nullptr && outputs_->size() == declaration_->output_ports().size()) {
    if (declaration_->output_family() == nullptr)
      throw std::logic_error("the block type declares no output family");
    outputs_ = declaration_->shared_outputs(count, width);
    return;
  }
  add_family(own(outputs_, own_outputs_), declaration_->output_family(), count, width, "output");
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
  const auto& declared_inputs = this->inputs();
  const auto& declared_outputs = this->outputs();
  if (!visit(inputs, declared_inputs) || !visit(outputs, declared_outputs)) return false;
  if (common == kInheritedWidth) return true;
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (declared_inputs[i].width == kInheritedWidth) inputs[i] = common;
  for (std::size_t i = 0; i < outputs.size(); ++i)
    if (declared_outputs[i].width == kInheritedWidth) outputs[i] = common;
  return true;
}

}  // namespace tandem
