#pragma once
/// `$name` references in parameter values, resolved against the diagram parameters of one
/// scope (the diagram, or one instance of a subsystem). Internal to the compiler.
///
/// A value that is exactly `$name` stands for the parameter's value as written (a number, a
/// list, a string, a formula). A `$name` inside a longer text (`1/$m`, `[$a, 2*$a]`,
/// `"$k*u1"`) is replaced by the parameter's number, so that a formula of parameters becomes a
/// formula of numbers, evaluated where a number is read (parameter_expression.hpp). Diagram
/// parameters may refer to each other; a cycle is an error.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "tandem/embed/diagram_spec.hpp"

namespace tandem::passes {

/// The diagram parameters one level of a diagram sees, and which of them were used.
class ParameterScope {
 public:
  explicit ParameterScope(std::vector<DiagramParameter> parameters)
      : parameters_(std::move(parameters)) {}

  /// `node` with every `$name` resolved; an unknown name, a cycle or a parameter that is not a
  /// number inside a formula is a DiagramError at `where`.
  Value resolve(const Value& node, const SourceLocation& where);

  std::vector<DiagramParameter>& parameters() { return parameters_; }
  /// The parameters no value referred to, in declaration order.
  std::vector<const DiagramParameter*> unused() const;

 private:
  const DiagramParameter& find(const std::string& name, const SourceLocation& where) const;
  Value resolve(const Value& node, const SourceLocation& where, std::vector<std::string>& chain);
  /// The value of parameter `name` with its own references resolved; `chain` holds the
  /// parameters being resolved, to find cycles.
  Value value_of(const std::string& name, const SourceLocation& where,
                 std::vector<std::string>& chain);
  /// The value of parameter `name` as a number (its formula evaluated).
  double number(const std::string& name, const SourceLocation& where,
                std::vector<std::string>& chain);
  std::string substitute(const std::string& text, const SourceLocation& where,
                         std::vector<std::string>& chain);

  std::vector<DiagramParameter> parameters_;
  std::set<std::string> used_;
  /// Each parameter's resolved value and number once known, so that parameters referring to
  /// each other many times are resolved once each (not exponentially often).
  std::map<std::string, Value> resolved_;
  std::map<std::string, double> numbers_;
};

}  // namespace tandem::passes
