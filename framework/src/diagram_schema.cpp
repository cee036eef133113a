#include "tandem/diagram_schema.hpp"

#include <cmath>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tandem/block_catalog.hpp"
#include "tandem/diagram_spec.hpp"
#include "tandem/json.hpp"

namespace tandem {
namespace {

/// A JSON value built in memory and written with two-space indentation; object keys keep the
/// order they were set in.
class Json {
 public:
  Json() = default;  // null
  Json(bool value) : kind_(Kind::kBool), boolean_(value) {}
  Json(int value) : kind_(Kind::kNumber), number_(value) {}
  Json(double value) : kind_(Kind::kNumber), number_(value) {}
  Json(const char* text) : kind_(Kind::kString), text_(text) {}
  Json(std::string text) : kind_(Kind::kString), text_(std::move(text)) {}

  static Json array(std::vector<Json> items = {}) {
    Json json;
    json.kind_ = Kind::kArray;
    json.items_ = std::move(items);
    return json;
  }
  static Json object() {
    Json json;
    json.kind_ = Kind::kObject;
    return json;
  }

  /// Sets `key` of this object, replacing an earlier value of the same key.
  Json& set(const std::string& key, Json value) {
    for (std::size_t i = 0; i < keys_.size(); ++i)
      if (keys_[i] == key) {
        items_[i] = std::move(value);
        return *this;
      }
    keys_.push_back(key);
    items_.push_back(std::move(value));
    return *this;
  }
  /// Appends to this array.
  Json& push(Json value) {
    items_.push_back(std::move(value));
    return *this;
  }

  std::string dump() const {
    std::string out;
    write(out, 0);
    return out + "\n";
  }

 private:
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };

  bool is_container() const { return kind_ == Kind::kArray || kind_ == Kind::kObject; }

  void write(std::string& out, int indent) const {
    switch (kind_) {
      case Kind::kNull:
        out += "null";
        return;
      case Kind::kBool:
        out += boolean_ ? "true" : "false";
        return;
      case Kind::kNumber:  // whole numbers as integers: 100000, not 1e+05
        out += number_ == std::floor(number_) && std::abs(number_) < 1e15
                   ? std::to_string(static_cast<long long>(number_))
                   : json_number(number_);
        return;
      case Kind::kString:
        out += json_quote(text_);
        return;
      case Kind::kArray:
      case Kind::kObject:
        break;
    }
    const bool object = kind_ == Kind::kObject;
    if (items_.empty()) {
      out += object ? "{}" : "[]";
      return;
    }
    bool flat = !object;  // an array of scalars goes on one line
    for (const auto& item : items_) flat = flat && !item.is_container();
    if (flat) {
      out += "[";
      for (std::size_t i = 0; i < items_.size(); ++i) {
        if (i) out += ", ";
        items_[i].write(out, indent);
      }
      out += "]";
      return;
    }
    const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
    out += object ? "{\n" : "[\n";
    for (std::size_t i = 0; i < items_.size(); ++i) {
      out += inner;
      if (object) out += json_quote(keys_[i]) + ": ";
      items_[i].write(out, indent + 2);
      out += i + 1 < items_.size() ? ",\n" : "\n";
    }
    out += std::string(static_cast<std::size_t>(indent), ' ') + (object ? "}" : "]");
  }

  Kind kind_ = Kind::kNull;
  bool boolean_ = false;
  double number_ = 0.0;
  std::string text_;
  std::vector<std::string> keys_;  ///< of an object, parallel to items_
  std::vector<Json> items_;
};

/// An object from key-value pairs.
Json object(std::initializer_list<std::pair<std::string, Json>> members) {
  Json json = Json::object();
  for (const auto& [key, value] : members) json.set(key, value);
  return json;
}

Json array(std::initializer_list<Json> items) { return Json::array(items); }

/// A reference to `$defs/name`.
Json ref(const std::string& name) { return object({{"$ref", "#/$defs/" + name}}); }

const std::string kName = "[A-Za-z_][A-Za-z0-9_]*";
const std::string kIdentifier = "^" + kName + "$";
const std::string kPort = "^" + kName + "\\." + kName + "$";
/// `block.port` where the block may be inside subsystems (`role.sharing.robot`).
const std::string kSignal = "^" + kName + "(\\." + kName + ")+$";
const std::string kWire =
    "^\\s*" + kName + "\\." + kName + "\\s*->\\s*" + kName + "\\." + kName + "\\s*$";

/// The parameter value types of BlockInfo, each a `$defs` entry of the same name.
const std::vector<std::string> kValueTypes = {"number", "integer", "boolean",
                                              "string", "vector",  "matrix"};

/// What a subsystem block is, for the type's completion.
const char* const kSubsystemSummary =
    "another diagram file included as a block: `file:` names it, its `inputs:` and `outputs:` "
    "are the block's ports, the other keys set its parameters";

bool is_value_type(const std::string& type) {
  for (const auto& known : kValueTypes)
    if (known == type) return true;
  return false;
}

/// The definitions every block schema refers to: `$name` references and the value types.
Json value_definitions(Json defs) {
  defs.set("identifier", object({{"type", "string"}, {"pattern", kIdentifier}}));
  defs.set("reference",
           object({{"type", "string"},
                   {"pattern", "^\\$" + kName + "$"},
                   {"description",
                    "a reference to a diagram parameter: `$name` stands for the value of "
                    "`name` under `parameters:`"}}));
  auto with_reference = [](Json schema) {
    return object({{"anyOf", array({std::move(schema), ref("reference")})}});
  };
  defs.set("number", with_reference(object({{"type", "number"}})));
  defs.set("integer", with_reference(object({{"type", "integer"}})));
  defs.set("boolean", with_reference(object({{"type", "boolean"}})));
  defs.set("string", with_reference(object({{"type", "string"}})));
  const Json numbers = object({{"type", "array"}, {"items", ref("number")}});
  defs.set("vector",
           object({{"description", "a number or a list of numbers"},
                   {"anyOf", array({object({{"type", "number"}}), numbers, ref("reference")})}}));
  const Json rows = object(
      {{"type", "array"}, {"items", object({{"anyOf", array({numbers, ref("reference")})}})}});
  defs.set(
      "matrix",
      object({{"description", "a number, a list of numbers (one row) or a list of rows"},
              {"anyOf", array({object({{"type", "number"}}), numbers, rows, ref("reference")})}}));
  defs.set("period",
           object({{"description",
                    "sample period, s: makes the block discrete with this period (an integer "
                    "multiple of the base step)"},
                   {"anyOf", array({object({{"type", "number"}, {"exclusiveMinimum", 0}}),
                                    ref("reference")})}}));
  return defs;
}

/// The schema of one documented parameter: its type, its description and, when the default
/// is a plain value, that default (completion inserts it).
Json parameter_schema(const ParameterDoc& parameter) {
  std::string text = parameter.description;
  text += (text.empty() ? "(" : " (") + parameter.type;
  text += parameter.default_value.empty() ? "; required)"
                                          : "; default " + parameter.default_value + ")";
  Json schema = Json::object();
  if (is_value_type(parameter.type)) schema.set("$ref", "#/$defs/" + parameter.type);
  schema.set("description", text);
  const std::optional<YAML::Node> value = parameter_default_value(parameter);
  if (value && value->IsScalar()) {
    if (parameter.type == "string") {
      schema.set("default", value->Scalar());
    } else if (parameter.type == "boolean") {
      schema.set("default", value->as<bool>());
    } else {
      schema.set("default", value->as<double>());
    }
  }
  return schema;
}

/// `if type is T then T's parameters, nothing else`.
Json block_type_rule(const std::string& type, const BlockInfo& info) {
  Json properties = object({{"type", object({{"const", type}, {"description", info.summary}})},
                            {"period", ref("period")}});
  Json required = array({"type"});
  for (const auto& parameter : info.parameters) {
    if (parameter.name == "type") continue;
    properties.set(parameter.name, parameter_schema(parameter));
    if (parameter.default_value.empty()) required.push(parameter.name);
  }
  return object({{"if", object({{"properties", object({{"type", object({{"const", type}})}})},
                                {"required", array({"type"})}})},
                 {"then", object({{"description", info.summary},
                                  {"properties", std::move(properties)},
                                  {"required", std::move(required)},
                                  {"additionalProperties", false}})}});
}

Json subsystem_rule() {
  return object(
      {{"if", object({{"properties", object({{"type", object({{"const", "subsystem"}})}})},
                      {"required", array({"type"})}})},
       {"then",
        object({{"description", kSubsystemSummary},
                {"properties",
                 object({{"type",
                          object({{"const", "subsystem"}, {"description", kSubsystemSummary}})},
                         {"file", object({{"type", "string"},
                                          {"description",
                                           "the diagram file this block includes, relative to "
                                           "this one"}})}})},
                {"required", array({"type", "file"})}})}});
}

/// `$defs` for blocks: the per-type rules, and a block with a known type (`block`) or, in
/// diagrams that load plugins, with any type (`plugin_block`).
Json block_definitions(Json defs, const BlockRegistry& registry) {
  std::map<std::string, std::string> summaries = {{"subsystem", kSubsystemSummary}};
  Json rules = Json::array();
  for (const auto& [type, entry] : registry.entries()) {
    if (type == "subsystem") continue;  // the loader's, not a registered block
    summaries[type] = entry.info.summary;
    rules.push(block_type_rule(type, entry.info));
  }
  rules.push(subsystem_rule());
  defs.set("block_types", object({{"allOf", std::move(rules)}}));

  Json names = Json::array();
  Json descriptions = Json::array();
  for (const auto& [type, summary] : summaries) {
    names.push(type);
    descriptions.push(summary);
  }
  const Json known = object({{"enum", names}, {"enumDescriptions", descriptions}});
  const std::string about =
      "the block type (`tandem blocks` lists them, docs/blocks.md documents them)";
  auto block = [&](Json type) {
    return object({{"type", "object"},
                   {"description", "a block: `type:` and the type's parameters"},
                   {"required", array({"type"})},
                   {"properties", object({{"type", std::move(type)}})},
                   {"allOf", array({ref("block_types")})}});
  };
  Json strict = known;
  strict.set("type", "string");
  strict.set("description", about);
  defs.set("block", block(std::move(strict)));
  defs.set("plugin_block",
           block(object({{"type", "string"},
                         {"description", about + "; a plugin's types are not checked"},
                         {"anyOf", array({known, object({{"type", "string"}})})}})));
  return defs;
}

Json solver_schema() {
  const SolverSpec defaults;
  auto positive = [](const char* text, double fallback) {
    return object({{"type", "number"},
                   {"exclusiveMinimum", 0},
                   {"default", fallback},
                   {"description", text}});
  };
  auto at_least_one = [](const char* text, int fallback) {
    return object(
        {{"type", "integer"}, {"minimum", 1}, {"default", fallback}, {"description", text}});
  };
  return object(
      {{"type", "object"},
       {"description", "how continuous states are integrated between ticks"},
       {"additionalProperties", false},
       {"properties",
        object(
            {{"method",
              object({{"enum", array({"cvode-bdf", "arkode-erk"})},
                      {"enumDescriptions",
                       array({"CVODE's variable-order BDF (rtol, atol, max_steps): for stiff "
                              "plants",
                              "explicit Runge-Kutta at a fixed step (order, substeps): a "
                              "fixed cost per tick, the real-time choice"})},
                      {"default", defaults.method},
                      {"description", "the integrator"}})},
             {"rtol", positive("cvode-bdf: relative tolerance", defaults.rtol)},
             {"atol", positive("cvode-bdf: absolute tolerance", defaults.atol)},
             {"order", object({{"enum", array({2, 3, 4, 5, 6, 8})},
                               {"default", defaults.order},
                               {"description", "arkode-erk: order of the method"}})},
             {"substeps", at_least_one("arkode-erk: fixed steps per base step", defaults.substeps)},
             {"max_steps", at_least_one("cvode-bdf: internal steps allowed per base step",
                                        defaults.max_steps)}})}});
}

Json log_schema() {
  return object(
      {{"type", "object"},
       {"description", "signals written to CSV, one row per base step"},
       {"additionalProperties", false},
       {"properties",
        object({{"file", object({{"type", "string"},
                                 {"description", "the CSV file (default: the diagram's name)"}})},
                {"signals",
                 object({{"type", "array"},
                         {"description", "the logged outputs"},
                         {"items", object({{"type", "string"},
                                           {"pattern", kSignal},
                                           {"description",
                                            "block.port; a block inside a subsystem is "
                                            "subsystem.block (role.sharing.robot)"}})}})}})}});
}

Json port_schema(const char* text) {
  return object({{"type", "string"}, {"pattern", kPort}, {"description", text}});
}

}  // namespace

std::string diagram_schema_json(const BlockRegistry& registry) {
  const DiagramSpec defaults;
  const std::string extension_rule =
      "a diagram that extends another may set only name, duration, solver, parameters and log";
  Json properties = object(
      {{"name", object({{"type", "string"}, {"description", "the diagram's name"}})},
       {"rate", object({{"type", "number"},
                        {"exclusiveMinimum", 0},
                        {"default", defaults.rate},
                        {"description", "base rate, Hz"}})},
       {"duration", object({{"type", "number"},
                            {"minimum", 0},
                            {"default", defaults.duration},
                            {"description", "simulated time, s"}})},
       {"solver", solver_schema()},
       {"parameters",
        object({{"type", "object"},
                {"description",
                 "diagram parameters, name: any YAML value; blocks refer to them as `$name`, "
                 "`--set name=value` overrides one"},
                {"propertyNames", ref("identifier")}})},
       {"blocks", object({{"type", "object"},
                          {"description", "the blocks, name: {type: ..., parameters}"},
                          {"propertyNames", ref("identifier")}})},
       {"wires", object({{"type", "array"},
                         {"description", "connections, each \"block.port -> block.port\""},
                         {"items", object({{"type", "string"},
                                           {"pattern", kWire},
                                           {"description", "from.port -> to.port"}})}})},
       {"log", log_schema()},
       {"extends",
        object({{"type", "string"},
                {"description",
                 "another diagram file (relative to this one) whose blocks and wires this one "
                 "takes; " +
                     extension_rule}})},
       {"plugins", object({{"type", "array"},
                           {"description",
                            "shared libraries of block types to load, relative to this diagram"},
                           {"items", object({{"type", "string"}})}})},
       {"inputs",
        object({{"type", "object"},
                {"description",
                 "for a diagram used as a subsystem: its input ports, name: the inner "
                 "block.port it feeds, or a list of them"},
                {"propertyNames", ref("identifier")},
                {"additionalProperties",
                 object({{"anyOf", array({port_schema("an inner input, block.port"),
                                          object({{"type", "array"},
                                                  {"items", port_schema("an inner input, "
                                                                        "block.port")}})})}})}})},
       {"outputs",
        object({{"type", "object"},
                {"description",
                 "for a diagram used as a subsystem: its output ports, name: the inner "
                 "block.port it stands for"},
                {"propertyNames", ref("identifier")},
                {"additionalProperties", port_schema("an inner output, block.port")}})}});

  // A variant may have only these sections; `errorMessage` is the language server's message.
  Json extension_sections = Json::object();
  for (const char* key : {"name", "duration", "solver", "parameters", "log", "extends"})
    extension_sections.set(key, true);
  // Which block schema applies depends on `plugins:`; not offered as completions twice.
  auto blocks_of = [](const char* block) {
    return object({{"properties", object({{"blocks", object({{"additionalProperties", ref(block)},
                                                             {"doNotSuggest", true}})}})}});
  };
  Json rules = array({object({{"if", object({{"required", array({"extends"})}})},
                              {"then", object({{"properties", std::move(extension_sections)},
                                               {"additionalProperties", false},
                                               {"errorMessage", extension_rule}})},
                              {"else", object({{"required", array({"blocks"})}})}}),
                      object({{"if", object({{"required", array({"plugins"})}})},
                              {"then", blocks_of("plugin_block")},
                              {"else", blocks_of("block")}})});

  Json schema = object(
      {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
       {"title", "tandem diagram"},
       {"description",
        "A tandem block diagram: blocks with their parameters, wires between their ports, and "
        "how to run it. Generated by `tandem schema` from the registered block types."},
       {"type", "object"},
       {"properties", std::move(properties)},
       {"additionalProperties", false},
       {"allOf", std::move(rules)}});
  schema.set("$defs", block_definitions(value_definitions(Json::object()), registry));
  return schema.dump();
}

}  // namespace tandem
