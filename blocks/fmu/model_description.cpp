#include "model_description.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <map>
#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>

namespace tandem::fmu {

const char* variable_type_name(VariableType type) {
  switch (type) {
    case VariableType::kFloat64:
      return "Float64";
    case VariableType::kFloat32:
      return "Float32";
    case VariableType::kInt8:
      return "Int8";
    case VariableType::kUInt8:
      return "UInt8";
    case VariableType::kInt16:
      return "Int16";
    case VariableType::kUInt16:
      return "UInt16";
    case VariableType::kInt32:
      return "Int32";
    case VariableType::kUInt32:
      return "UInt32";
    case VariableType::kInt64:
      return "Int64";
    case VariableType::kUInt64:
      return "UInt64";
    case VariableType::kBoolean:
      return "Boolean";
    case VariableType::kString:
      return "String";
    case VariableType::kOther:
      return "other";
  }
  return "?";
}

bool is_numeric(VariableType type) {
  return type != VariableType::kString && type != VariableType::kOther;
}

std::pair<double, double> integer_range(VariableType type) {
  switch (type) {
    case VariableType::kInt8:
      return {-128.0, 127.0};
    case VariableType::kUInt8:
      return {0.0, 255.0};
    case VariableType::kInt16:
      return {-32768.0, 32767.0};
    case VariableType::kUInt16:
      return {0.0, 65535.0};
    case VariableType::kInt32:
      return {-2147483648.0, 2147483647.0};
    case VariableType::kUInt32:
      return {0.0, 4294967295.0};
    case VariableType::kInt64:
      return {-9223372036854775808.0, 9223372036854774784.0};
    case VariableType::kUInt64:
      return {0.0, 18446744073709549568.0};
    default:
      return {0.0, 1.0};  // Boolean
  }
}

const Variable* ModelDescription::find(const std::string& name) const {
  for (const auto& variable : variables)
    if (variable.name == name) return &variable;
  return nullptr;
}

namespace {

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }

/// Line and column of byte `offset` of `text`, for a parse error.
std::string place_of(const std::string& text, std::ptrdiff_t offset) {
  int line = 1, column = 1;
  for (std::ptrdiff_t i = 0; i < offset && i < static_cast<std::ptrdiff_t>(text.size()); ++i) {
    if (text[static_cast<std::size_t>(i)] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// A non-negative integer attribute's text, checked: digits only, at most `max`.
std::uint64_t unsigned_of(const std::string& text, std::uint64_t max, const std::string& what) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    fail(what + " is '" + text + "', not a non-negative integer");
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE || value > max)
    fail(what + " is " + text + ", more than " + std::to_string(max));
  return value;
}

std::uint32_t value_reference_of(const pugi::xml_node& node, const std::string& name) {
  const pugi::xml_attribute attribute = node.attribute("valueReference");
  if (!attribute) fail("variable '" + name + "' has no valueReference");
  return static_cast<std::uint32_t>(
      unsigned_of(attribute.as_string(), 0xffffffffu, "the valueReference of '" + name + "'"));
}

std::vector<std::size_t> numbers_of(const char* text) {
  std::vector<std::size_t> numbers;
  std::istringstream in(text);
  std::string token;
  while (in >> token)
    numbers.push_back(static_cast<std::size_t>(unsigned_of(token, 0xffffffffu, "a dependency")));
  return numbers;
}

VariableType fmi3_type(const std::string& element) {
  static const std::map<std::string, VariableType> kTypes{
      {"Float64", VariableType::kFloat64},  {"Float32", VariableType::kFloat32},
      {"Int8", VariableType::kInt8},        {"UInt8", VariableType::kUInt8},
      {"Int16", VariableType::kInt16},      {"UInt16", VariableType::kUInt16},
      {"Int32", VariableType::kInt32},      {"UInt32", VariableType::kUInt32},
      {"Int64", VariableType::kInt64},      {"UInt64", VariableType::kUInt64},
      {"Boolean", VariableType::kBoolean},  {"String", VariableType::kString},
      {"Enumeration", VariableType::kInt64}};
  const auto found = kTypes.find(element);
  return found == kTypes.end() ? VariableType::kOther : found->second;
}

void read_fmi2(const pugi::xml_node& root, ModelDescription& model) {
  model.token = root.attribute("guid").as_string();
  if (const auto count = root.attribute("numberOfEventIndicators"))
    model.event_indicator_count =
        static_cast<int>(unsigned_of(count.as_string(), 100000, "numberOfEventIndicators"));
  for (const pugi::xml_node& scalar : root.child("ModelVariables").children("ScalarVariable")) {
    Variable variable;
    variable.name = scalar.attribute("name").as_string();
    if (variable.name.empty()) fail("a ScalarVariable has no name");
    variable.value_reference = value_reference_of(scalar, variable.name);
    variable.causality = scalar.attribute("causality").as_string("local");
    variable.variability = scalar.attribute("variability").as_string("");
    variable.initial = scalar.attribute("initial").as_string();
    variable.description = scalar.attribute("description").as_string();
    const pugi::xml_node type = scalar.first_child();
    variable.type_text = type.name();
    if (variable.type_text == "Real") {
      variable.type = VariableType::kFloat64;
    } else if (variable.type_text == "Integer" || variable.type_text == "Enumeration") {
      variable.type = VariableType::kInt32;
    } else if (variable.type_text == "Boolean") {
      variable.type = VariableType::kBoolean;
    } else if (variable.type_text == "String") {
      variable.type = VariableType::kString;
    } else {
      variable.type = VariableType::kOther;
    }
    // FMI 2's default variability is continuous, which only a Real can be.
    if (variable.variability.empty())
      variable.variability = variable.type == VariableType::kFloat64 ? "continuous" : "discrete";
    variable.start = type.attribute("start").as_string();
    variable.unit = type.attribute("unit").as_string();
    if (const auto derivative = type.attribute("derivative")) {
      const auto index = unsigned_of(derivative.as_string(), 0xffffffffu,
                                     "the derivative attribute of '" + variable.name + "'");
      if (index == 0) fail("variable '" + variable.name + "' has derivative=\"0\"");
      variable.derivative_of = static_cast<std::size_t>(index - 1);
    }
    model.variables.push_back(std::move(variable));
  }
  const pugi::xml_node structure = root.child("ModelStructure");
  auto index_of = [&](const pugi::xml_node& unknown) {
    const auto index =
        unsigned_of(unknown.attribute("index").as_string(), 0xffffffffu, "a ModelStructure index");
    if (index == 0 || index > model.variables.size())
      fail("ModelStructure refers to variable index " + std::to_string(index) + " of " +
           std::to_string(model.variables.size()));
    return static_cast<std::size_t>(index - 1);
  };
  for (const pugi::xml_node& unknown : structure.child("Derivatives").children("Unknown")) {
    const std::size_t derivative = index_of(unknown);
    const auto& of = model.variables[derivative].derivative_of;
    if (!of || *of >= model.variables.size())
      fail("derivative '" + model.variables[derivative].name + "' names no state");
    model.states.emplace_back(*of, derivative);
  }
  for (const pugi::xml_node& unknown : structure.child("Outputs").children("Unknown")) {
    OutputDependencies dependencies{index_of(unknown), std::nullopt};
    if (const auto listed = unknown.attribute("dependencies")) {
      std::vector<std::size_t> indices;
      for (const std::size_t index : numbers_of(listed.as_string()))
        if (index > 0) indices.push_back(index - 1);
      dependencies.depends_on = std::move(indices);
    }
    model.outputs.push_back(std::move(dependencies));
  }
}

void read_fmi3(const pugi::xml_node& root, ModelDescription& model) {
  model.token = root.attribute("instantiationToken").as_string();
  std::map<std::uint32_t, std::size_t> by_reference;
  for (const pugi::xml_node& element : root.child("ModelVariables").children()) {
    Variable variable;
    variable.type_text = element.name();
    variable.type = fmi3_type(variable.type_text);
    variable.name = element.attribute("name").as_string();
    if (variable.name.empty()) fail("a " + variable.type_text + " variable has no name");
    variable.value_reference = value_reference_of(element, variable.name);
    const bool is_float =
        variable.type == VariableType::kFloat64 || variable.type == VariableType::kFloat32;
    variable.causality = element.attribute("causality").as_string("local");
    variable.variability =
        element.attribute("variability").as_string(is_float ? "continuous" : "discrete");
    variable.initial = element.attribute("initial").as_string();
    variable.description = element.attribute("description").as_string();
    variable.unit = element.attribute("unit").as_string();
    variable.start = element.attribute("start").as_string();
    if (variable.type == VariableType::kString)
      if (const pugi::xml_node start = element.child("Start"))
        variable.start = start.attribute("value").as_string();
    variable.is_array = static_cast<bool>(element.child("Dimension"));
    by_reference[variable.value_reference] = model.variables.size();
    model.variables.push_back(std::move(variable));
  }
  // FMI 3 refers to variables by value reference (derivative="vr", ModelStructure).
  auto index_of = [&](std::uint32_t reference, const std::string& what) {
    const auto found = by_reference.find(reference);
    if (found == by_reference.end())
      fail(what + " refers to value reference " + std::to_string(reference) +
           ", which no variable has");
    return found->second;
  };
  std::size_t position = 0;
  for (const pugi::xml_node& element : root.child("ModelVariables").children()) {
    if (const auto derivative = element.attribute("derivative"))
      model.variables[position].derivative_of =
          index_of(static_cast<std::uint32_t>(
                       unsigned_of(derivative.as_string(), 0xffffffffu, "a derivative attribute")),
                   model.variables[position].name);
    ++position;
  }
  const pugi::xml_node structure = root.child("ModelStructure");
  for (const pugi::xml_node& entry : structure.children()) {
    const std::string kind = entry.name();
    if (!entry.attribute("valueReference")) continue;  // not a variable's entry
    const auto reference =
        static_cast<std::uint32_t>(unsigned_of(entry.attribute("valueReference").as_string(),
                                               0xffffffffu, "a ModelStructure valueReference"));
    if (kind == "ContinuousStateDerivative") {
      const std::size_t derivative = index_of(reference, "ContinuousStateDerivative");
      const auto& of = model.variables[derivative].derivative_of;
      if (!of) fail("derivative '" + model.variables[derivative].name + "' names no state");
      model.states.emplace_back(*of, derivative);
    } else if (kind == "EventIndicator") {
      ++model.event_indicator_count;
    } else if (kind == "Output") {
      OutputDependencies dependencies{index_of(reference, "Output"), std::nullopt};
      if (const auto listed = entry.attribute("dependencies")) {
        std::vector<std::size_t> indices;
        for (const std::size_t vr : numbers_of(listed.as_string()))
          indices.push_back(index_of(static_cast<std::uint32_t>(vr), "an output's dependencies"));
        dependencies.depends_on = std::move(indices);
      }
      model.outputs.push_back(std::move(dependencies));
    }
  }
}

}  // namespace

ModelDescription parse_model_description(const std::string& xml_text) {
  pugi::xml_document document;
  const pugi::xml_parse_result parsed = document.load_buffer(xml_text.data(), xml_text.size());
  if (!parsed)
    fail(std::string("modelDescription.xml is not well-formed XML: ") + parsed.description() +
         " at " + place_of(xml_text, parsed.offset));
  const pugi::xml_node root = document.child("fmiModelDescription");
  if (!root) fail("modelDescription.xml has no <fmiModelDescription> element");
  ModelDescription model;
  const std::string version = root.attribute("fmiVersion").as_string();
  if (version.rfind("2.", 0) == 0) {
    model.fmi_version = 2;
  } else if (version.rfind("3.", 0) == 0) {
    model.fmi_version = 3;
  } else {
    fail("FMI version '" + version + "' is not supported (2.0 and 3.0 are)");
  }
  model.model_name = root.attribute("modelName").as_string();
  model.description = root.attribute("description").as_string();
  model.generation_tool = root.attribute("generationTool").as_string();
  if (const pugi::xml_node cs = root.child("CoSimulation")) {
    model.co_simulation_identifier = cs.attribute("modelIdentifier").as_string();
    model.can_handle_variable_step =
        cs.attribute("canHandleVariableCommunicationStepSize").as_bool(false);
  }
  if (const pugi::xml_node me = root.child("ModelExchange"))
    model.model_exchange_identifier = me.attribute("modelIdentifier").as_string();
  if (model.co_simulation_identifier.empty() && model.model_exchange_identifier.empty())
    fail("modelDescription.xml offers neither co-simulation nor model exchange");
  if (model.fmi_version == 2)
    read_fmi2(root, model);
  else
    read_fmi3(root, model);
  return model;
}

}  // namespace tandem::fmu
