#pragma once
/// A block's parameters as read from its YAML node, with type checks, defaults and the source
/// location of each value, so that a bad value is reported where it was written.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <map>
#include <string>

#include "tandem/error.hpp"

namespace tandem {

/// The parameters of one block. `$name` references have already been replaced by the
/// diagram's parameter values; locations still point at the block's own text.
class Parameters {
 public:
  Parameters() = default;
  /// `values` maps parameter names to resolved nodes; `locations` maps them to where they
  /// were written; `block_location` is the block's own entry (used for missing parameters).
  Parameters(std::string block_name, YAML::Node values,
             std::map<std::string, SourceLocation> locations, SourceLocation block_location);

  const std::string& block_name() const { return block_name_; }
  bool has(const std::string& name) const;

  /// A required number; throws DiagramError if missing or not a number.
  double number(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  /// A required integer.
  int integer(const std::string& name) const;
  int integer(const std::string& name, int fallback) const;
  bool boolean(const std::string& name, bool fallback) const;
  std::string string(const std::string& name) const;
  std::string string(const std::string& name, const std::string& fallback) const;
  /// A vector: a sequence of numbers, or a single number (length 1).
  Eigen::VectorXd vector(const std::string& name) const;
  Eigen::VectorXd vector(const std::string& name, const Eigen::VectorXd& fallback) const;
  /// A matrix: a sequence of rows (each a sequence of numbers), a single row, or a number.
  Eigen::MatrixXd matrix(const std::string& name) const;
  Eigen::MatrixXd matrix(const std::string& name, const Eigen::MatrixXd& fallback) const;

  /// Where parameter `name` was written (the block's location if it was not).
  SourceLocation location(const std::string& name) const;
  const SourceLocation& block_location() const { return block_location_; }
  /// Throws a DiagramError located at parameter `name`.
  [[noreturn]] void fail(const std::string& name, const std::string& message) const;

 private:
  YAML::Node require(const std::string& name) const;
  double to_number(const std::string& name, const YAML::Node& node) const;

  std::string block_name_;
  YAML::Node values_;
  std::map<std::string, SourceLocation> locations_;
  SourceLocation block_location_;
};

}  // namespace tandem
