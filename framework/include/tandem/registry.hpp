#pragma once
/// The block registry: block types by name, each with a factory and its documentation.
/// A block registers itself with TANDEM_REGISTER_BLOCK(Class); the class provides
/// `static BlockInfo info()` and a constructor taking `const Parameters&`.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tandem/block.hpp"
#include "tandem/parameters.hpp"

namespace tandem {

/// Documentation of one port, for `tandem blocks`.
struct PortDoc {
  std::string name;
  std::string width;  ///< e.g. "1", "n", "widths sum"
  std::string description;
};

/// Documentation of one parameter. An empty `default_value` means the parameter is required.
struct ParameterDoc {
  std::string name;
  std::string type;  ///< "number", "integer", "string", "vector", "matrix", "boolean"
  std::string default_value;
  std::string description;
};

/// Everything the registry knows about a block type apart from how to build it.
struct BlockInfo {
  std::string type;
  std::string summary;  ///< one line
  std::vector<PortDoc> inputs;
  std::vector<PortDoc> outputs;
  std::vector<ParameterDoc> parameters;
};

using BlockFactory = std::function<std::unique_ptr<Block>(const Parameters&)>;

/// Maps block type names to factories. One process-wide instance.
class BlockRegistry {
 public:
  struct Entry {
    BlockInfo info;
    BlockFactory factory;
  };

  static BlockRegistry& instance();

  /// Registers a type; returns true. A type registered twice throws std::logic_error.
  bool add(BlockInfo info, BlockFactory factory);
  /// The entry for `type`, or nullptr.
  const Entry* find(const std::string& type) const;
  /// All entries, sorted by type name.
  const std::map<std::string, Entry>& entries() const { return entries_; }

 private:
  std::map<std::string, Entry> entries_;
};

}  // namespace tandem

#define TANDEM_REGISTRY_CONCAT_INNER(a, b) a##b
#define TANDEM_REGISTRY_CONCAT(a, b) TANDEM_REGISTRY_CONCAT_INNER(a, b)

/// Registers block class `Class` under the type name given by `Class::info().type`.
#define TANDEM_REGISTER_BLOCK(Class)                                                       \
  namespace {                                                                              \
  [[maybe_unused]] const bool TANDEM_REGISTRY_CONCAT(tandem_registered_, __LINE__) =       \
      ::tandem::BlockRegistry::instance().add(Class::info(),                               \
                                              [](const ::tandem::Parameters& parameters) { \
                                                return std::unique_ptr<::tandem::Block>(   \
                                                    std::make_unique<Class>(parameters));  \
                                              });                                          \
  }
