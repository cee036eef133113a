#include "tandem/block.hpp"

namespace tandem {

int Block::declare_input(std::string name, int width, bool direct_feedthrough) {
  inputs_.push_back({std::move(name), width, direct_feedthrough});
  return static_cast<int>(inputs_.size()) - 1;
}

int Block::declare_output(std::string name, int width) {
  outputs_.push_back({std::move(name), width, false});
  return static_cast<int>(outputs_.size()) - 1;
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
