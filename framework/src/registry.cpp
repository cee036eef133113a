#include "tandem/registry.hpp"

#include <stdexcept>

namespace tandem {

BlockRegistry& BlockRegistry::instance() {
  static BlockRegistry registry;
  return registry;
}

bool BlockRegistry::add(BlockDeclaration declaration, BlockFactory factory) {
  const std::string type = declaration.type_name();
  if (type.empty()) throw std::logic_error("a block declaration without a type name");
  if (entries_.count(type) != 0)
    throw std::logic_error("block type '" + type + "' is registered twice");
  auto [it, inserted] = entries_.emplace(type, Entry{std::move(declaration), {}});
  // The map's nodes do not move, so the factory may keep the declaration's address.
  const BlockDeclaration* declared = &it->second.declaration;
  it->second.factory = [declared, build = std::move(factory)](const Parameters& parameters) {
    const Parameters checked = parameters.declared_by(*declared);
    std::unique_ptr<Block> block = build(checked);
    if (!block->configured())
      throw std::logic_error("the constructor of block type '" + declared->type_name() +
                             "' does not call p.configure(*this)");
    return block;
  };
  return true;
}

const BlockRegistry::Entry* BlockRegistry::find(const std::string& type) const {
  const auto it = entries_.find(type);
  return it == entries_.end() ? nullptr : &it->second;
}

}  // namespace tandem
