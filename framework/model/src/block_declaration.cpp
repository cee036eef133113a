#include "tandem/block_declaration.hpp"

#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

namespace tandem {
namespace {

PortDeclaration port(std::string name, int width, std::string width_doc, std::string doc) {
  PortDeclaration declared;
  declared.name = std::move(name);
  declared.width = width;
  declared.doc = std::move(doc);
  declared.width_doc = std::move(width_doc);
  return declared;
}

std::string width_text(int width) { return width == kInheritedWidth ? "w" : std::to_string(width); }

}  // namespace

struct BlockDeclaration::SharedPorts {
  std::mutex mutex;
  /// (outputs?, family members, their width) -> the list.
  std::map<std::tuple<bool, int, int>, std::shared_ptr<const std::vector<PortDeclaration>>> lists;
  /// The lists built before the last port was declared: blocks point at them without owning
  /// them (Block::Shape), so they are kept as long as the declaration.
  std::shared_ptr<SharedPorts> superseded;
};

namespace {

/// Starts a new set of shared lists (a port was declared), keeping the old one.
template <class Shared>
void renew(std::shared_ptr<Shared>& current) {
  auto next = std::make_shared<Shared>();
  next->superseded = std::move(current);
  current = std::move(next);
}

}  // namespace

BlockDeclaration::BlockDeclaration()
    : period_("period", ParameterKind::kNumber), shared_ports_(std::make_shared<SharedPorts>()) {
  period_.unit("s")
      .positive()
      .optional("inherited")
      .doc(
          "sample period: makes the block discrete with this period (an integer multiple of the "
          "base "
          "step)");
}

BlockDeclaration& BlockDeclaration::type(std::string name) {
  type_ = std::move(name);
  return *this;
}

BlockDeclaration& BlockDeclaration::summary(std::string text) {
  summary_ = std::move(text);
  return *this;
}

ZeroCrossingDeclaration& BlockDeclaration::zero_crossing(std::string name,
                                                         CrossingDirection direction,
                                                         std::string doc) {
  crossings_.push_back({std::move(name), direction, std::move(doc)});
  return crossings_.back();
}

PortDeclaration& BlockDeclaration::input(std::string name, int width, std::string doc) {
  renew(shared_ports_);
  inputs_.push_back(port(std::move(name), width, width_text(width), std::move(doc)));
  return inputs_.back();
}

PortDeclaration& BlockDeclaration::input(std::string name, std::string width, std::string doc) {
  renew(shared_ports_);
  inputs_.push_back(port(std::move(name), kInheritedWidth, std::move(width), std::move(doc)));
  return inputs_.back();
}

PortDeclaration& BlockDeclaration::inputs(std::string prefix, std::string width, std::string doc) {
  renew(shared_ports_);
  input_family_ = port(std::move(prefix), kInheritedWidth, std::move(width), std::move(doc));
  return *input_family_;
}

PortDeclaration& BlockDeclaration::output(std::string name, int width, std::string doc) {
  renew(shared_ports_);
  outputs_.push_back(port(std::move(name), width, width_text(width), std::move(doc)));
  outputs_.back().direct_feedthrough = false;
  return outputs_.back();
}

PortDeclaration& BlockDeclaration::output(std::string name, std::string width, std::string doc) {
  renew(shared_ports_);
  outputs_.push_back(port(std::move(name), kInheritedWidth, std::move(width), std::move(doc)));
  outputs_.back().direct_feedthrough = false;
  return outputs_.back();
}

PortDeclaration& BlockDeclaration::outputs(std::string prefix, std::string width, std::string doc) {
  renew(shared_ports_);
  output_family_ = port(std::move(prefix), kInheritedWidth, std::move(width), std::move(doc));
  output_family_->direct_feedthrough = false;
  return *output_family_;
}

ParameterDeclaration& BlockDeclaration::add(std::string name, ParameterKind kind) {
  if (name == "period" || name == "type" || find(name) != nullptr)
    throw std::logic_error("block type '" + type_ + "' declares parameter '" + name + "' twice");
  parameters_.emplace_back(std::move(name), kind);
  return parameters_.back();
}

ParameterDeclaration& BlockDeclaration::number(std::string name) {
  return add(std::move(name), ParameterKind::kNumber);
}
ParameterDeclaration& BlockDeclaration::integer(std::string name) {
  return add(std::move(name), ParameterKind::kInteger);
}
ParameterDeclaration& BlockDeclaration::boolean(std::string name) {
  return add(std::move(name), ParameterKind::kBoolean);
}
ParameterDeclaration& BlockDeclaration::string(std::string name) {
  return add(std::move(name), ParameterKind::kString);
}
ParameterDeclaration& BlockDeclaration::vector(std::string name) {
  return add(std::move(name), ParameterKind::kVector);
}
ParameterDeclaration& BlockDeclaration::matrix(std::string name) {
  return add(std::move(name), ParameterKind::kMatrix);
}
ParameterDeclaration& BlockDeclaration::strings(std::string name) {
  return add(std::move(name), ParameterKind::kStrings);
}
ParameterDeclaration& BlockDeclaration::map(std::string name) {
  return add(std::move(name), ParameterKind::kMap);
}

std::shared_ptr<const std::vector<PortDeclaration>> BlockDeclaration::shared_ports(
    bool outputs, int family, int width) const {
  std::lock_guard lock(shared_ports_->mutex);
  auto& list = shared_ports_->lists[{outputs, family, width}];
  if (list == nullptr) {
    auto ports = std::make_shared<std::vector<PortDeclaration>>();
    for (const auto& port : outputs ? outputs_ : inputs_)
      if (port.condition.empty()) ports->push_back(port);
    const auto& member = outputs ? output_family_ : input_family_;
    if (family > 0 && !member)
      throw std::logic_error("block type '" + type_ + "' declares no " +
                             (outputs ? "output" : "input") + " family");
    for (int i = 1; i <= family; ++i) {
      PortDeclaration port = *member;
      port.name += std::to_string(i);
      port.width = width;
      ports->push_back(std::move(port));
    }
    list = std::move(ports);
  }
  return list;
}

std::shared_ptr<const std::vector<PortDeclaration>> BlockDeclaration::shared_inputs(
    int family, int width) const {
  return shared_ports(false, family, width);
}

std::shared_ptr<const std::vector<PortDeclaration>> BlockDeclaration::shared_outputs(
    int family, int width) const {
  return shared_ports(true, family, width);
}

const ParameterDeclaration* BlockDeclaration::find(const std::string& name) const {
  if (name == "period") return &period_;
  for (const auto& parameter : parameters_)
    if (parameter.name() == name) return &parameter;
  return nullptr;
}

std::vector<std::string> BlockDeclaration::parameter_names() const {
  std::vector<std::string> names{"period"};
  for (const auto& parameter : parameters_) names.push_back(parameter.name());
  return names;
}

void BlockDeclaration::assign(void* block, std::type_index type,
                              const Parameters& parameters) const {
  if (bindings_.empty()) return;
  if (*bound_type_ != type)
    throw std::logic_error("block type '" + type_ +
                           "': configure() called with a class other than the one whose "
                           "members its parameters are bound to");
  for (const auto& binding : bindings_) binding.assign(block, parameters);
}

}  // namespace tandem
