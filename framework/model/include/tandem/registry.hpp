#pragma once
/// The block registry: block types by name, each with its declaration and a factory.
/// A built-in block registers itself with TANDEM_REGISTER_BLOCK(Class), a plugin's with
/// tandem::register_block<Class>(registry); the class provides
/// `static void declare(BlockDeclaration&)` and a constructor taking `const Parameters&` that
/// begins with `p.configure(*this)`.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>

#include "tandem/block.hpp"
#include "tandem/block_declaration.hpp"
#include "tandem/parameters.hpp"

namespace tandem {

/// Builds a block from parameters already checked against its type's declaration (use
/// BlockRegistry::Entry::build, which checks them).
using BlockFactory = std::function<std::unique_ptr<Block>(const Parameters&)>;

/// Maps block type names to declarations and factories. One process-wide instance.
class BlockRegistry {
 public:
  struct Entry {
    BlockDeclaration declaration;
    BlockFactory factory;  ///< as registered: expects checked parameters

    /// Checks `parameters` against the declaration (DiagramError at the first bad one), then
    /// builds the block; a constructor that does not call p.configure(*this) is a
    /// std::logic_error.
    std::unique_ptr<Block> build(const Parameters& parameters) const;
  };

  static BlockRegistry& instance();

  /// Registers a type; returns true. A type registered twice, or a declaration without a type
  /// name, throws std::logic_error.
  bool add(BlockDeclaration declaration, BlockFactory factory);
  /// The entry for `type`, or nullptr.
  const Entry* find(const std::string& type) const;
  /// All entries, sorted by type name.
  const std::map<std::string, Entry>& entries() const { return entries_; }

 private:
  std::map<std::string, Entry> entries_;
};

/// The declaration of block class `Class` (what its `declare()` says).
template <class Class>
BlockDeclaration declaration_of() {
  BlockDeclaration declaration;
  Class::declare(declaration);
  return declaration;
}

/// Registers block class `Class` in `registry` under the type name its `declare()` gives.
/// Throws std::logic_error if `registry` already has that type.
template <class Class>
bool register_block(BlockRegistry& registry) {
  return registry.add(declaration_of<Class>(), [](const Parameters& parameters) {
    std::unique_ptr<Block> block = std::make_unique<Class>(parameters);
    // &Class::update names Block's member unless Class (or a base between) overrides it.
    if constexpr (std::is_same_v<decltype(&Class::update), void (Block::*)(const Context&) const>)
      mark_update_empty(*block);
    return block;
  });
}

}  // namespace tandem

#define TANDEM_REGISTRY_CONCAT_INNER(a, b) a##b
#define TANDEM_REGISTRY_CONCAT(a, b) TANDEM_REGISTRY_CONCAT_INNER(a, b)

/// Registers block class `Class` in the process-wide registry, at static initialisation.
#define TANDEM_REGISTER_BLOCK(Class)                                                 \
  namespace {                                                                        \
  [[maybe_unused]] const bool TANDEM_REGISTRY_CONCAT(tandem_registered_, __LINE__) = \
      ::tandem::register_block<Class>(::tandem::BlockRegistry::instance());          \
  }
