#pragma once
/// A block's parameters as given in the diagram (a map of the value tree), checked against the
/// block type's declaration (kinds, bounds, required ones), with the source location of each value,
/// so that a bad value is reported where it was written.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <typeindex>
#include <utility>
#include <vector>

#include "tandem/compact_location.hpp"
#include "tandem/error.hpp"
#include "tandem/parameter_declaration.hpp"
#include "tandem/value.hpp"

namespace tandem {

class Block;
class BlockDeclaration;

/// The parameters of one block. `$name` references have already been replaced by the
/// diagram's parameter values; locations still point at the block's own text. Readers return
/// the value given in the diagram or the declared default; a missing required parameter or a
/// value the declaration does not allow is a DiagramError located at it.
class Parameters {
 public:
  /// The (name, value) pairs given, in the order written.
  using Values = std::vector<std::pair<std::string, Value>>;

  Parameters();
  /// `values` maps parameter names to resolved values; `locations` maps them to where they
  /// were written; `block_location` is the block's own entry (used for missing parameters).
  Parameters(std::string block_name, const Value& values,
             std::map<std::string, SourceLocation> locations, SourceLocation block_location);
  /// The same from (name, value) pairs (a name of `locations` not among them is not kept).
  Parameters(std::string block_name, Values values, std::map<std::string, SourceLocation> locations,
             SourceLocation block_location);
  /// The same with the location of each value, `locations[i]` that of `values[i]`.
  Parameters(std::string block_name, Values values, const std::vector<SourceLocation>& locations,
             const SourceLocation& block_location);

  /// These parameters checked against `declaration` (which must outlive them): every value
  /// given must be declared and allowed. Throws DiagramError at the first that is not (all of
  /// them when there are several). Parameters already checked against `declaration` are not
  /// checked again. A copy shares the values (they are never changed).
  Parameters declared_by(const BlockDeclaration& declaration) const;
  /// Every value given that `declaration` does not declare or allow, and every required
  /// parameter that is missing, each as a located error (empty when all is well).
  /// `unresolved`: parameters given but whose value could not be read (already an error), not
  /// to be reported missing.
  std::vector<DiagramError> errors_against(const BlockDeclaration& declaration,
                                           const std::set<std::string>& unresolved = {}) const;

  const std::string& block_name() const { return given_->block_name; }
  /// The values given, in the order written (their `$name`s resolved).
  const Values& given() const { return given_->values; }
  /// Whether the diagram gives parameter `name`.
  bool has(const std::string& name) const;
  /// Whether parameter `name` is absent and declared optional without a default (so there is
  /// nothing to read; a required one that is absent is an error when read).
  bool absent_optional(const std::string& name) const;

  /// Readers, one per kind; each returns the given value or the declared default. Reading a
  /// parameter the block type does not declare, or with another kind, is a std::logic_error
  /// (a bug in the block), as is reading an optional parameter without a default that is
  /// absent (check has() first).
  double number(const std::string& name) const;
  int integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  std::string string(const std::string& name) const;
  /// A vector: a sequence of numbers, or a single number (length 1).
  Eigen::VectorXd vector(const std::string& name) const;
  /// A matrix: a sequence of rows (each a sequence of numbers), a single row, or a number.
  Eigen::MatrixXd matrix(const std::string& name) const;
  /// A list of names: a sequence of strings, or one string (a list of one).
  std::vector<std::string> strings(const std::string& name) const;
  /// A map of names to scalars, as given (each entry keeps where it was written); an empty
  /// map when the parameter is absent and has no default.
  Value map(const std::string& name) const;

  /// Declares `block`'s ports as its type declares them and sets its bound parameter members
  /// (BlockDeclaration::parameter). Every block constructor begins with `p.configure(*this)`.
  template <class B>
  void configure(B& block) const {
    configure_block(block, &block, std::type_index(typeid(B)));
  }

  /// Where parameter `name` was written (the block's location if it was not).
  SourceLocation location(const std::string& name) const;
  /// Where the block was written (a copy: the locations are kept compactly).
  SourceLocation block_location() const { return given_->block_location.expanded(); }
  /// Throws a DiagramError located at parameter `name`.
  [[noreturn]] void fail(const std::string& name, const std::string& message) const;

 private:
  void configure_block(Block& block, void* self, std::type_index type) const;
  /// The value of `name` to read as `kind`: given, else the default; throws if neither.
  const Value& value(const std::string& name, ParameterKind kind) const;
  double to_number(const std::string& name, const Value& node) const;

  /// The given value of `name`, or nullptr.
  const Value* find(const std::string& name) const;

  /// What the diagram gave, shared by the copies. A compiled diagram keeps one for each of its
  /// blocks, hence the compact locations: one per value, in the order of `values`.
  struct Given {
    std::string block_name;
    Values values;
    std::vector<CompactLocation> locations;
    CompactLocation block_location;
  };
  std::shared_ptr<const Given> given_;
  const BlockDeclaration* declaration_ = nullptr;  ///< set by declared_by(), after the checks
};

}  // namespace tandem
