#include "parameter_references.hpp"

#include <algorithm>
#include <cctype>

#include "formula_error.hpp"
#include "tandem/parameter_declaration.hpp"
#include "tandem/parameter_expression.hpp"
#include "tandem/suggest.hpp"

namespace tandem::passes {
namespace {

bool identifier_char(char ch) {
  return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_';
}

/// Whether `text` is exactly one reference `$name`.
bool whole_reference(const std::string& text) {
  return text.size() > 1 && text[0] == '$' &&
         std::all_of(text.begin() + 1, text.end(), identifier_char);
}

std::string cycle_text(const std::vector<std::string>& chain, const std::string& name) {
  std::string text;
  const auto start = std::find(chain.begin(), chain.end(), name);
  for (auto it = start; it != chain.end(); ++it) text += "$" + *it + " -> ";
  return text + "$" + name;
}

/// Whether a string anywhere in `node` holds a '$'.
bool refers(const Value& node) {
  if (node.is_string()) return node.text().find('$') != std::string::npos;
  for (const auto& element : node.elements())
    if (refers(element)) return true;
  for (const auto& entry : node.entries())
    if (refers(entry.value)) return true;
  return false;
}

/// Where `parameter` was written, or `fallback` if it has no location.
SourceLocation located(const DiagramParameter& parameter, const SourceLocation& fallback) {
  return parameter.location.line > 0 || !parameter.location.file.empty() ? parameter.location
                                                                         : fallback;
}

}  // namespace

const DiagramParameter& ParameterScope::find(const std::string& name,
                                             const SourceLocation& where) const {
  std::vector<std::string> names;
  for (const auto& parameter : parameters_) {
    if (parameter.name == name) return parameter;
    names.push_back(parameter.name);
  }
  throw DiagramError(where,
                     "unknown diagram parameter '$" + name + "'" + did_you_mean(name, names));
}

Value ParameterScope::resolve(const Value& node, const SourceLocation& where) {
  origins_.clear();
  std::vector<std::string> chain;
  return resolve(node, where, chain);
}

Value ParameterScope::resolve(const Value& node, const SourceLocation& where,
                              std::vector<std::string>& chain) {
  if (node.is_string()) {
    const std::string& text = node.text();
    if (text.find('$') == std::string::npos) return node;
    // A quoted "$name" is the text $name itself, the one way to write a literal reference;
    // a quoted formula ("max($a, 1)", quoted for its comma) is still a formula.
    if (whole_reference(text)) {
      if (node.quoted()) return node;
      return value_of(text.substr(1), where, chain);
    }
    Value substituted(substitute(text, where, chain));
    return std::move(substituted).at(node.source(), node.location().line, node.location().column);
  }
  if (node.is_list()) {
    // Shared as it is unless an element refers to a parameter.
    if (!refers(node)) return node;
    Value::List copy;
    copy.reserve(node.size());
    for (const auto& element : node.elements()) copy.push_back(resolve(element, where, chain));
    return Value(std::move(copy)).at(node.source(), node.location().line, node.location().column);
  }
  if (node.is_map()) {
    if (!refers(node)) return node;
    Value::Map copy;
    copy.reserve(node.size());
    for (const auto& entry : node.entries())
      copy.push_back({entry.key, resolve(entry.value, where, chain)});
    return Value(std::move(copy)).at(node.source(), node.location().line, node.location().column);
  }
  return node;
}

std::string ParameterScope::substitute(const std::string& text, const SourceLocation& where,
                                       std::vector<std::string>& chain,
                                       std::vector<std::size_t>* origins) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '$') {
      out += text[i];
      if (origins != nullptr) origins->push_back(i);
      continue;
    }
    std::size_t end = i + 1;
    while (end < text.size() && identifier_char(text[end])) ++end;
    if (end == i + 1)
      throw DiagramError(where, "'$' must be followed by a parameter name in '" + text + "'");
    // In parentheses, so that `-$a` with a = -1 reads -(-1).
    out += "(" + format_number(number(text.substr(i + 1, end - i - 1), where, chain)) + ")";
    if (origins != nullptr) origins->resize(out.size(), i);  // the number is the `$name`
    i = end - 1;
  }
  return out;
}

void ParameterScope::check_parameter(const DiagramParameter& parameter, const Value& resolved,
                                     const SourceLocation& where) {
  const auto passed = passed_.find(parameter.name);
  if (passed == passed_.end()) {
    check_formulas(parameter.value, resolved, located(parameter, where),
                   "diagram parameter '" + parameter.name + "'");
    return;
  }
  // Passed by the instance: its formula is the including diagram's, with that diagram's names.
  const auto& [written, from] = passed->second;
  from->check_formulas(written, resolved, located(parameter, where),
                       "parameter '" + parameter.name + "' passed to the subsystem");
}

void ParameterScope::check_formulas(const Value& written, const Value& resolved,
                                    const SourceLocation& where, const std::string& what) {
  if (written.is_list() && resolved.is_list() && written.size() == resolved.size()) {
    for (std::size_t i = 0; i < written.size(); ++i) {
      // An element written in the file is located at itself; one of a --set at the --set.
      const SourceLocation own = written[i].location();
      check_formulas(written[i], resolved[i], own.line > 0 && own.file == where.file ? own : where,
                     what);
    }
    return;
  }
  if (!written.is_string() || !resolved.is_string()) return;
  const std::string& text = written.text();
  if (whole_reference(text) && !written.quoted()) {
    // The parameter's own formula is at fault: said there, once, however many use it.
    const DiagramParameter* parameter = nullptr;
    for (const auto& candidate : parameters_)
      if (candidate.name == text.substr(1)) parameter = &candidate;
    if (parameter != nullptr && parameter->value.text() != text)
      check_parameter(*parameter, resolved, where);
    return;
  }
  std::string error;
  if (scalar_value(resolved, error) || error.empty()) return;  // a number, or a word
  FormulaFailure failure;
  if (evaluate_formula(resolved.text(), failure)) return;
  std::vector<std::size_t> origins;
  if (text.find('$') != std::string::npos) {
    std::vector<std::string> chain;
    substitute(text, where, chain, &origins);  // succeeded once already: numbers are known
  }
  throw formula_error(written, where, origins, failure, what);
}

Value ParameterScope::value_of(const std::string& name, const SourceLocation& where,
                               std::vector<std::string>& chain) {
  if (std::find(chain.begin(), chain.end(), name) != chain.end())
    throw DiagramError(
        where, "diagram parameters refer to each other in a cycle: " + cycle_text(chain, name));
  const DiagramParameter& parameter = find(name, where);
  use(parameter);
  if (const auto known = resolved_.find(name); known != resolved_.end()) return known->second;
  // Each reference in the chain is a level of recursion: bound it (a cycle is found above).
  if (chain.size() >= 1000)
    throw DiagramError(where,
                       "diagram parameters refer to each other more than 1000 deep "
                       "($" +
                           chain.front() + " -> ... -> $" + name + ")");
  chain.push_back(name);
  // The origins of the parameters this one's value uses are its own too, also when it is
  // later taken from resolved_: gathered apart, then added to the caller's.
  std::vector<SourceLocation> outer;
  outer.swap(origins_);
  // An error inside the parameter's own value is located at that value.
  Value value;
  try {
    value = resolve(parameter.value, located(parameter, where), chain);
  } catch (...) {
    outer.swap(origins_);
    for (const auto& origin : outer) add_origin(origin);
    throw;
  }
  chain.pop_back();
  resolved_.emplace(name, value);
  if (!origins_.empty()) origins_of_.emplace(name, origins_);
  outer.swap(origins_);
  for (const auto& origin : outer) add_origin(origin);
  return value;
}

double ParameterScope::number(const std::string& name, const SourceLocation& where,
                              std::vector<std::string>& chain) {
  if (const auto known = numbers_.find(name); known != numbers_.end()) {
    use(find(name, where));
    return known->second;
  }
  const Value value = value_of(name, where, chain);
  std::string error;
  const auto number = scalar_value(value, error);
  if (!number && !error.empty()) {
    // A formula that cannot be evaluated is the parameter's error, said at its formula.
    check_parameter(find(name, where), value, where);
  }
  if (!number) {
    const std::string written = value.is_scalar() ? "'" + value.text() + "'"
                                : value.is_null() ? "empty"
                                                  : "a list or map";
    throw DiagramError(where, "diagram parameter '$" + name + "' is used in a formula but is " +
                                  written + ", not a number" + (error.empty() ? "" : ": " + error));
  }
  numbers_.emplace(name, *number);
  return *number;
}

void ParameterScope::use(const DiagramParameter& parameter) {
  used_.insert(parameter.name);
  if (!parameter.set_by.file.empty()) add_origin(parameter.set_by);
  if (const auto known = origins_of_.find(parameter.name); known != origins_of_.end())
    for (const auto& origin : known->second) add_origin(origin);
}

void ParameterScope::add_origin(const SourceLocation& origin) {
  for (const auto& known : origins_)
    if (known.str() == origin.str()) return;
  origins_.push_back(origin);
}

std::string origin_note(const std::vector<SourceLocation>& origins) {
  if (origins.empty()) return {};
  std::string list;
  for (const auto& origin : origins) list += (list.empty() ? "" : ", ") + origin.str();
  return " (the value comes from " + list + ")";
}

DiagramError with_origins(const DiagramError& error, const SourceLocation& where,
                          const std::vector<SourceLocation>& origins) {
  if (origins.empty()) return error;
  std::vector<DiagramError> noted;
  for (const auto& one : error.errors())
    noted.emplace_back(one.where(), one.where().str() == where.str()
                                        ? one.message() + origin_note(origins)
                                        : one.message());
  return DiagramError(noted);
}

std::vector<const DiagramParameter*> ParameterScope::unused() const {
  std::vector<const DiagramParameter*> result;
  for (const auto& parameter : parameters_)
    if (used_.count(parameter.name) == 0) result.push_back(&parameter);
  return result;
}

}  // namespace tandem::passes
