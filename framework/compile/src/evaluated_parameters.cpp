#include "tandem/embed/evaluated_parameters.hpp"

#include "tandem/block_declaration.hpp"

namespace tandem {

Value evaluated_value(const Value& value) {
  const SourceLocation where = value.location();
  if (value.is_string()) {
    std::string ignored;
    if (const auto number = scalar_value(value, ignored))
      return Value(*number).at(value.source(), where.line, where.column);
    return value;
  }
  if (value.is_list()) {
    Value::List elements;
    elements.reserve(value.size());
    for (const auto& element : value.elements()) elements.push_back(evaluated_value(element));
    return Value(std::move(elements)).at(value.source(), where.line, where.column);
  }
  if (value.is_map()) {
    Value::Map entries;
    entries.reserve(value.size());
    for (const auto& entry : value.entries())
      entries.push_back({entry.key, evaluated_value(entry.value)});
    return Value(std::move(entries)).at(value.source(), where.line, where.column);
  }
  return value;
}

bool written_as_formula(const Value& written) {
  if (written.is_string()) {
    if (written.text().find('$') != std::string::npos) return true;
    std::string ignored;
    return scalar_value(written, ignored).has_value();
  }
  for (const auto& element : written.elements())
    if (written_as_formula(element)) return true;
  for (const auto& entry : written.entries())
    if (written_as_formula(entry.value)) return true;
  return false;
}

std::string formula_text(const Value& written) {
  if (written.is_scalar()) return written.text();
  if (!written.is_list()) return written.flow_text();
  std::string text = "[";
  for (std::size_t i = 0; i < written.size(); ++i)
    text += (i ? ", " : "") + formula_text(written[i]);
  return text + "]";
}

namespace {

/// A block's parameter `name` (`plant.k`) for the list.
EvaluatedParameter block_parameter(std::string name, Value value, std::string formula,
                                   bool declared_default = false) {
  EvaluatedParameter parameter;
  parameter.name = std::move(name);
  parameter.of_block = true;
  parameter.value = std::move(value);
  parameter.formula = std::move(formula);
  parameter.declared_default = declared_default;
  return parameter;
}

}  // namespace

std::vector<EvaluatedParameter> evaluated_parameters(const CompiledDiagram& diagram) {
  std::vector<EvaluatedParameter> list;
  for (const auto& parameter : diagram.diagram_parameters) {
    EvaluatedParameter entry = parameter;
    entry.value = evaluated_value(parameter.value);
    if (written_as_formula(parameter.written)) entry.formula = formula_text(parameter.written);
    entry.written = Value();
    list.push_back(std::move(entry));
  }
  for (const auto& block : diagram.blocks) {
    const auto formula_of = [&](const std::string& name) -> std::string {
      for (const auto& [parameter, written] : block.formulas)
        if (parameter == name) return written;
      return {};
    };
    for (const auto& [name, value] : block.parameters.given()) {
      if (name == "type" || value.is_null()) continue;
      const ParameterDeclaration* declared =
          block.entry != nullptr ? block.entry->declaration.find(name) : nullptr;
      // A string parameter is text, not a formula, even where it reads like one.
      const bool text = declared != nullptr && (declared->kind() == ParameterKind::kString ||
                                                declared->kind() == ParameterKind::kStrings);
      list.push_back(block_parameter(block.name + "." + name, text ? value : evaluated_value(value),
                                     formula_of(name)));
    }
    if (block.entry == nullptr) continue;
    for (const auto& declared : block.entry->declaration.parameters())
      if (!block.parameters.has(declared.name()) && declared.default_node())
        list.push_back(block_parameter(block.name + "." + declared.name(),
                                       evaluated_value(*declared.default_node()), "", true));
  }
  return list;
}

std::string parameter_line(const EvaluatedParameter& parameter) {
  std::string line = parameter.name + " = " + formula_text(parameter.value);
  if (!parameter.formula.empty()) line += "  (= " + parameter.formula + ")";
  if (parameter.declared_default) line += "  (default)";
  return line;
}

}  // namespace tandem
