#include "tandem/block.hpp"

#include <stdexcept>

#include "tandem/block_declaration.hpp"

namespace tandem {

void Block::adopt(const BlockDeclaration& declaration) {
  if (shape_->declaration != nullptr)
    throw std::logic_error("block type '" + declaration.type_name() + "' is configured twice");
  shape_->declaration = &declaration;
  shape_->inputs = declaration.shared_inputs().get();
  shape_->outputs = declaration.shared_outputs().get();
}

const std::vector<PortDeclaration>& Block::no_ports() {
  static const std::vector<PortDeclaration> none;
  return none;
}

std::vector<PortDeclaration>& Block::own(bool outputs) {
  if (shape_->own == nullptr) shape_->own = std::make_unique<OwnPorts>();
  OwnPorts& own = *shape_->own;
  bool& owned = outputs ? own.own_outputs : own.own_inputs;
  std::vector<PortDeclaration>& ports = outputs ? own.outputs : own.inputs;
  const std::vector<PortDeclaration>*& shown = outputs ? shape_->outputs : shape_->inputs;
  if (!owned) {
    if (shown != nullptr) ports = *shown;
    owned = true;
    shown = &ports;
  }
  return ports;
}

void Block::set_input_width(int port, int width) {
  own(false).at(static_cast<std::size_t>(port)).width = width;
}

void Block::set_output_width(int port, int width) {
  own(true).at(static_cast<std::size_t>(port)).width = width;
}

namespace {

/// Appends the declared conditional port `name` of `declared` to `ports`; returns its index.
int add_conditional(std::vector<PortDeclaration>& ports,
                    const std::vector<PortDeclaration>& declared, const std::string& name,
                    const char* direction) {
  for (const auto& port : declared)
    if (port.name == name && !port.condition.empty()) {
      ports.push_back(port);
      return static_cast<int>(ports.size()) - 1;
    }
  throw std::logic_error(std::string("the block type declares no conditional ") + direction + " '" +
                         name + "'");
}

}  // namespace

CrossingDirection Block::zero_crossing_direction(int i) const {
  const auto& declared = shape_->declaration->zero_crossings();
  if (declared.empty())
    throw std::logic_error("block type '" + shape_->declaration->type_name() +
                           "' uses zero crossings it does not declare");
  return declared[static_cast<std::size_t>(i) % declared.size()].direction;
}

int Block::add_input(const std::string& name) {
  if (shape_->declaration == nullptr) throw std::logic_error("add_input before configure");
  return add_conditional(own(false), shape_->declaration->input_ports(), name, "input");
}

int Block::add_output(const std::string& name) {
  if (shape_->declaration == nullptr) throw std::logic_error("add_output before configure");
  return add_conditional(own(true), shape_->declaration->output_ports(), name, "output");
}

int Block::add_input(PortDeclaration port) {
  auto& ports = own(false);
  ports.push_back(std::move(port));
  return static_cast<int>(ports.size()) - 1;
}

int Block::add_output(PortDeclaration port) {
  auto& ports = own(true);
  ports.push_back(std::move(port));
  return static_cast<int>(ports.size()) - 1;
}

void Block::set_input_feedthrough(int port, bool direct_feedthrough) {
  own(false).at(static_cast<std::size_t>(port)).direct_feedthrough = direct_feedthrough;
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
  if (shape_->declaration == nullptr)
    throw std::logic_error("declare_input_family before configure");
  // Still the declared ports: the shared list with the family's members.
  if ((shape_->own == nullptr || !shape_->own->own_inputs) &&
      shape_->inputs->size() == shape_->declaration->shared_inputs()->size()) {
    if (shape_->declaration->input_family() == nullptr)
      throw std::logic_error("the block type declares no input family");
    shape_->inputs = shape_->declaration->shared_inputs(count, width).get();
    return;
  }
  add_family(own(false), shape_->declaration->input_family(), count, width, "input");
}

void Block::declare_output_family(int count, int width) {
  if (shape_->declaration == nullptr)
    throw std::logic_error("declare_output_family before configure");
  if ((shape_->own == nullptr || !shape_->own->own_outputs) &&
      shape_->outputs->size() == shape_->declaration->shared_outputs()->size()) {
    if (shape_->declaration->output_family() == nullptr)
      throw std::logic_error("the block type declares no output family");
    shape_->outputs = shape_->declaration->shared_outputs(count, width).get();
    return;
  }
  add_family(own(true), shape_->declaration->output_family(), count, width, "output");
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
