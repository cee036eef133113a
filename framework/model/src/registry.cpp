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
  entries_.emplace(type, Entry{std::move(declaration), std::move(factory)});
  return true;
}

std::unique_ptr<Block> BlockRegistry::Entry::build(const Parameters& parameters) const {
  const Parameters checked = parameters.declared_by(declaration);
  std::unique_ptr<Block> block = factory(checked);
  if (!block->configured())
    throw std::logic_error("the constructor of block type '" + declaration.type_name() +
                           "' does not call p.configure(*this)");
  return block;
}

const BlockRegistry::Entry* BlockRegistry::find(const std::string& type) const {
  const auto it = entries_.find(type);
  return it == entries_.end() ? nullptr : &it->second;
}

}  // namespace tandem
