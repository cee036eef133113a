#include "tandem/registry.hpp"

#include <stdexcept>

namespace tandem {

BlockRegistry& BlockRegistry::instance() {
  static BlockRegistry registry;
  return registry;
}

bool BlockRegistry::add(BlockInfo info, BlockFactory factory) {
  const std::string type = info.type;
  if (entries_.count(type) != 0)
    throw std::logic_error("block type '" + type + "' is registered twice");
  entries_.emplace(type, Entry{std::move(info), std::move(factory)});
  return true;
}

const BlockRegistry::Entry* BlockRegistry::find(const std::string& type) const {
  const auto it = entries_.find(type);
  return it == entries_.end() ? nullptr : &it->second;
}

}  // namespace tandem
