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

  /// Where the values of the parameters the last resolve() used were set, for those a `--set`
  /// or a sweep gave (DiagramParameter::set_by): also when it threw, so that its error can name
  /// them.
  const std::vector<SourceLocation>& origins() const { return origins_; }

  /// Throws, if a formula in `written` (a value of a parameter that reads numbers, or part of
  /// one) cannot be evaluated, a DiagramError that quotes it as written and points into it
  /// (formula_error.hpp); `resolved` is resolve(written). A `$name` standing for a formula is
  /// followed to that parameter, and its formula's error is located there, so that it is the
  /// same error, said once, for every block that uses it. `what` names the value ("block 'g',
  /// parameter 'k'"); `where` is where it was given.
  void check_formulas(const Value& written, const Value& resolved, const SourceLocation& where,
                      const std::string& what);

  /// Notes that parameter `name` holds what a subsystem instance passed, written as
  /// `written` in the scope `from` (which outlives this one): a formula of it that cannot be
  /// evaluated is quoted as written there, and located there.
  void passed(const std::string& name, const Value& written, ParameterScope* from) {
    passed_[name] = {written, from};
  }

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
  /// `text` with each `$name` replaced by the parameter's number; `origins`, if given, gets
  /// for each character of the result the offset in `text` it came from.
  std::string substitute(const std::string& text, const SourceLocation& where,
                         std::vector<std::string>& chain,
                         std::vector<std::size_t>* origins = nullptr);

  /// check_formulas() of parameter `parameter`'s formula, whose value is `resolved`: where it
  /// is written, in this scope or in the one that passed it.
  void check_parameter(const DiagramParameter& parameter, const Value& resolved,
                       const SourceLocation& where);

  /// Notes that `parameter` was used, with its origin if a `--set` or sweep gave it.
  void use(const DiagramParameter& parameter);
  /// Adds `origin` to origins_ unless it is there.
  void add_origin(const SourceLocation& origin);

  std::vector<DiagramParameter> parameters_;
  std::set<std::string> used_;
  std::vector<SourceLocation> origins_;  ///< see origins()
  /// The origins of each resolved parameter's value (those that have any).
  std::map<std::string, std::vector<SourceLocation>> origins_of_;
  /// Each parameter's resolved value and number once known, so that parameters referring to
  /// each other many times are resolved once each (not exponentially often).
  std::map<std::string, Value> resolved_;
  std::map<std::string, double> numbers_;
  /// What subsystem instances passed (see passed()).
  std::map<std::string, std::pair<Value, ParameterScope*>> passed_;
};

/// " (the value comes from --set NAME=VALUE)" for the origins of a value (ParameterScope::
/// origins()), "" if there are none: appended to a message about a value a `--set` or sweep
/// gave, since the message is located where the value is used.
std::string origin_note(const std::vector<SourceLocation>& origins);

/// `error` with origin_note(origins) appended to each of its errors located at `where` (the
/// value's place): the ones about the value itself.
DiagramError with_origins(const DiagramError& error, const SourceLocation& where,
                          const std::vector<SourceLocation>& origins);

}  // namespace tandem::passes
