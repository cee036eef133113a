#include "tandem/embed/diagram_schema.hpp"

#include <cmath>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tandem/embed/block_catalog.hpp"
#include "tandem/embed/diagram_settings.hpp"
#include "tandem/embed/diagram_spec.hpp"
#include "value_json.hpp"

namespace tandem {
namespace {

using Json = nlohmann::ordered_json;

/// An object from key-value pairs.
Json object(std::initializer_list<std::pair<std::string, Json>> members) {
  Json json = Json::object();
  for (const auto& [key, value] : members) json[key] = value;
  return json;
}

Json array(std::initializer_list<Json> items) {
  Json json = Json::array();
  for (const auto& item : items) json.push_back(item);
  return json;
}

/// A reference to `$defs/name`.
Json ref(const std::string& name) { return object({{"$ref", "#/$defs/" + name}}); }

const std::string kName = "[A-Za-z_][A-Za-z0-9_]*";
const std::string kIdentifier = "^" + kName + "$";
const std::string kPort = "^" + kName + "\\." + kName + "$";
/// `block.port` where the block may be inside subsystems (`role.sharing.robot`).
const std::string kSignal = "^" + kName + "(\\." + kName + ")+$";
const std::string kWire =
    "^\\s*" + kName + "\\." + kName + "\\s*->\\s*" + kName + "\\." + kName + "\\s*$";

/// What a subsystem block is, for the type's completion.
const char* const kSubsystemSummary =
    "another diagram file included as a block: `file:` names it, its `inputs:` and `outputs:` "
    "are the block's ports, the other keys set its parameters";

/// The definitions every block schema refers to: `$name` references and the value types.
Json value_definitions(Json defs) {
  defs["identifier"] = object({{"type", "string"}, {"pattern", kIdentifier}});
  defs["reference"] =
      (object({{"type", "string"},
               {"pattern", "^\\$" + kName + "$"},
               {"description",
                "a reference to a diagram parameter: `$name` stands for the value of "
                "`name` under `parameters:`"}}));
  // A number may be written as a formula (`1/$m`, `2*pi`): a string with an operator, a
  // parenthesis or a `$` in it, or the constants pi and e.
  defs["expression"] =
      object({{"type", "string"},
              {"pattern",
               "^(?!.*\\$(?![A-Za-z_]))(?=.*[-+*/^($])[-+*/^%()., "
               "0-9A-Za-z_$?:<>=!&|]+$|^\\s*(pi|e)\\s*$"},
              {"description",
               "a formula evaluated when the diagram is compiled: numbers, $name references to "
               "diagram parameters, + - * / ^, pi, e and functions such as sqrt, sin, exp"}});
  auto with_reference = [](Json schema) {
    return object({{"anyOf", array({std::move(schema), ref("reference")})}});
  };
  auto numeric = [](Json schema) {
    return object({{"anyOf", array({std::move(schema), ref("reference"), ref("expression")})}});
  };
  defs["number"] = numeric(object({{"type", "number"}}));
  defs["integer"] = numeric(object({{"type", "integer"}}));
  defs["boolean"] = with_reference(object({{"type", "boolean"}}));
  defs["string"] = with_reference(object({{"type", "string"}}));
  const Json numbers = object({{"type", "array"}, {"items", ref("number")}});
  defs["vector"] = (object({{"description", "a number or a list of numbers"},
                            {"anyOf", array({object({{"type", "number"}}), numbers,
                                             ref("reference"), ref("expression")})}}));
  const Json rows = object(
      {{"type", "array"}, {"items", object({{"anyOf", array({numbers, ref("reference")})}})}});
  defs["matrix"] =
      (object({{"description", "a number, a list of numbers (one row) or a list of rows"},
               {"anyOf", array({object({{"type", "number"}}), numbers, rows, ref("reference"),
                                ref("expression")})}}));
  defs["strings"] = (object(
      {{"description", "a name or a list of names"},
       {"anyOf", array({object({{"type", "string"}}),
                        object({{"type", "array"}, {"items", object({{"type", "string"}})}}),
                        ref("reference")})}}));
  defs["map"] = (object(
      {{"description", "a map of NAME: value (numbers, booleans, strings)"},
       {"type", "object"},
       {"additionalProperties", object({{"type", array({"number", "boolean", "string"})}})}}));
  defs["period"] =
      (object({{"description",
                "sample period, s: makes the block discrete with this period (an integer "
                "multiple of the base step)"},
               {"anyOf", array({object({{"type", "number"}, {"exclusiveMinimum", 0}}),
                                ref("reference")})}}));
  return defs;
}

/// The schema of one declared parameter: its kind, its bounds or choices, its description
/// and, when it has a fixed default, that default (completion inserts it).
Json parameter_schema(const ParameterDeclaration& parameter) {
  Json schema = Json::object();
  const char* kind = parameter_kind_name(parameter.kind());
  Json bounded = Json::object();
  if (parameter.lower())
    bounded[parameter.lower_open() ? "exclusiveMinimum" : "minimum"] = *parameter.lower();
  if (parameter.upper())
    bounded[parameter.upper_open() ? "exclusiveMaximum" : "maximum"] = *parameter.upper();
  const bool numeric =
      parameter.kind() == ParameterKind::kNumber || parameter.kind() == ParameterKind::kInteger;
  if (numeric && !bounded.empty()) {
    bounded["type"] = kind;
    schema["anyOf"] = array({bounded, ref("reference"), ref("expression")});
  } else if (parameter.kind() == ParameterKind::kString && !parameter.choices().empty()) {
    Json choices = Json::array();
    for (const auto& choice : parameter.choices()) choices.push_back(choice);
    schema["anyOf"] = array({object({{"enum", choices}}), ref("reference")});
  } else {
    schema["$ref"] = std::string("#/$defs/") + kind;
  }
  schema["description"] = parameter_summary(parameter);
  if (parameter.default_node()) schema["default"] = value_to_json(*parameter.default_node());
  return schema;
}

/// What hovering a block's `type:` shows: the type's summary, ports and parameters.
std::string type_hover(const BlockDeclaration& d) {
  std::string text = "**" + d.type_name() + "**: " + d.summary_text() + "\n";
  auto ports = [&](const char* title, const std::vector<PortDeclaration>& list) {
    if (list.empty()) return;
    text += std::string("\n") + title + ":\n";
    for (const auto& port : list)
      text += "- `" + port.name + "` [" + port_width_text(port) + "] " + port.doc + "\n";
  };
  ports("Inputs", documented_inputs(d));
  ports("Outputs", documented_outputs(d));
  if (!d.parameters().empty()) {
    text += "\nParameters:\n";
    for (const auto& parameter : d.parameters())
      text += "- `" + parameter.name() + "`: " + parameter_summary(parameter) + "\n";
  }
  return text;
}

/// `if type is T then T's parameters, nothing else`.
Json block_type_rule(const std::string& type, const BlockDeclaration& d) {
  const std::string hover = type_hover(d);
  Json properties = object(
      {{"type", object({{"const", type}, {"description", hover}, {"markdownDescription", hover}})},
       {"period", ref("period")}});
  Json required = array({"type"});
  for (const auto& parameter : d.parameters()) {
    properties[parameter.name()] = parameter_schema(parameter);
    if (parameter.required()) required.push_back(parameter.name());
  }
  return object({{"if", object({{"properties", object({{"type", object({{"const", type}})}})},
                                {"required", array({"type"})}})},
                 {"then", object({{"properties", std::move(properties)},
                                  {"required", std::move(required)},
                                  {"additionalProperties", false}})}});
}

Json subsystem_rule() {
  return object(
      {{"if", object({{"properties", object({{"type", object({{"const", "subsystem"}})}})},
                      {"required", array({"type"})}})},
       {"then",
        object({{"properties",
                 object({{"type",
                          object({{"const", "subsystem"}, {"description", kSubsystemSummary}})},
                         {"file", object({{"type", "string"},
                                          {"description",
                                           "the diagram file this block includes, relative to "
                                           "this one"}})}})},
                {"required", array({"type", "file"})}})}});
}

/// `$defs` for blocks: the per-type rules, and a block with a known type (`block`) or, in
/// diagrams that load plugins the schema was not made with, with any type (`plugin_block`).
Json block_definitions(Json defs, const BlockRegistry& registry, bool closed) {
  std::map<std::string, std::string> summaries = {{"subsystem", kSubsystemSummary}};
  std::map<std::string, std::string> hovers = {{"subsystem", kSubsystemSummary}};
  Json rules = Json::array();
  for (const auto& [type, entry] : registry.entries()) {
    if (type == "subsystem") continue;  // the loader's, not a registered block
    summaries[type] = entry.declaration.summary_text();
    hovers[type] = type_hover(entry.declaration);
    rules.push_back(block_type_rule(type, entry.declaration));
  }
  rules.push_back(subsystem_rule());
  defs["block_types"] = object({{"allOf", std::move(rules)}});

  // One branch per type rather than an enum: completion offers each with its summary, and a
  // hover shows the type under the cursor, not the list of all of them.
  Json branches = Json::array();
  for (const auto& [type, summary] : summaries)
    branches.push_back(
        object({{"const", type}, {"description", summary}, {"markdownDescription", hovers[type]}}));
  const Json known = object({{"anyOf", branches}});
  auto block = [&](Json type) {
    return object({{"type", "object"},
                   {"description", "a block: `type:` and the type's parameters"},
                   {"required", array({"type"})},
                   {"properties", object({{"type", std::move(type)}})},
                   {"allOf", array({ref("block_types")})}});
  };
  Json strict = known;
  strict["type"] = "string";
  strict["errorMessage"] = "unknown block type (`tandem blocks` lists them)";
  defs["block"] = block(strict);
  // Without the plugins' declarations a plugin's type cannot be told from a misspelt one;
  // with them (`tandem schema --plugin`) the list is closed in diagrams with plugins too.
  defs["plugin_block"] =
      closed ? block(strict)
             : block(object(
                   {{"type", "string"}, {"anyOf", array({known, object({{"type", "string"}})})}}));
  return defs;
}

/// A diagram's or solver's own setting (diagram_settings.hpp): its kind, bounds, default and
/// doc (with its unit), no `$name` reference (settings take none).
Json setting_schema(const ParameterDeclaration& setting) {
  Json schema = Json::object();
  schema["type"] = parameter_kind_name(setting.kind());
  if (setting.lower())
    schema[setting.lower_open() ? "exclusiveMinimum" : "minimum"] = *setting.lower();
  if (setting.upper())
    schema[setting.upper_open() ? "exclusiveMaximum" : "maximum"] = *setting.upper();
  if (setting.default_node()) schema["default"] = value_to_json(*setting.default_node());
  schema["description"] =
      setting.description() + (setting.unit_text().empty() ? "" : ", " + setting.unit_text());
  return schema;
}

/// The `solver:` section from its declaration (diagram_settings.hpp): the methods with their
/// descriptions, each setting with its kind, bounds, default and doc.
Json solver_schema() {
  Json properties = Json::object();
  for (const auto& setting : solver_declaration().parameters()) {
    Json schema = Json::object();
    if (setting.name() == "method") {
      Json names = Json::array(), docs = Json::array();
      for (const auto& method : solver_methods()) {
        names.push_back(method.name);
        docs.push_back(method.doc);
      }
      schema = object({{"enum", names}, {"enumDescriptions", docs}});
    } else if (setting.name() == "order") {
      std::set<int> orders;
      for (const auto& method : solver_methods())
        orders.insert(method.orders.begin(), method.orders.end());
      Json list = Json::array();
      for (int order : orders) list.push_back(order);
      schema = object({{"enum", list}});
    } else {
      properties[setting.name()] = setting_schema(setting);
      continue;
    }
    if (setting.default_node()) schema["default"] = value_to_json(*setting.default_node());
    schema["description"] = setting.description();
    properties[setting.name()] = std::move(schema);
  }
  return object({{"type", "object"},
                 {"description", solver_declaration().summary_text()},
                 {"additionalProperties", false},
                 {"properties", std::move(properties)}});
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

/// `metrics:` NAME: {of: block.port[i], kind: ..., options}: the options are the `metric`
/// block's own parameters, with their declarations' documentation.
Json metrics_schema(const BlockRegistry& registry) {
  Json properties = object(
      {{"of", object({{"type", "string"},
                      {"pattern", "^" + kName + "(\\." + kName + ")+(\\[[0-9]+\\])?$"},
                      {"description",
                       "the measured signal: block.port, or block.port[i] for element i (quote "
                       "it in a {flow: map})"}})}});
  if (const auto* metric = registry.find("metric"))
    for (const auto& parameter : metric->declaration.parameters())
      if (parameter.name() != "element" && parameter.name() != "report_as")
        properties[parameter.name()] = parameter_schema(parameter);
  return object({{"type", "object"},
                 {"description",
                  "measures of signals computed during the run, by name: in the --summary under "
                  "`metrics` and as columns of sweep rows"},
                 {"propertyNames", ref("identifier")},
                 {"additionalProperties", object({{"type", "object"},
                                                  {"required", array({"of", "kind"})},
                                                  {"properties", std::move(properties)},
                                                  {"additionalProperties", false}})}});
}

Json port_schema(const char* text) {
  return object({{"type", "string"}, {"pattern", kPort}, {"description", text}});
}

}  // namespace

std::string diagram_schema_json(const BlockRegistry& registry, bool closed) {
  const std::string extension_rule =
      "a diagram that extends another may set only name, duration, solver, parameters, log and "
      "metrics, and change the blocks and wires with blocks, wires, remove and replace_wires";
  Json properties = object(
      {{"name", object({{"type", "string"}, {"description", "the diagram's name"}})},
       {"rate", setting_schema(*diagram_declaration().find("rate"))},
       {"duration", setting_schema(*diagram_declaration().find("duration"))},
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
       {"remove",
        object({{"type", "array"},
                {"description",
                 "in a diagram that extends another: blocks (with the wires, logged signals and "
                 "metrics that name them) and wires of the extended diagram to leave out"},
                {"items", object({{"type", "string"},
                                  {"anyOf", array({object({{"pattern", kIdentifier}}),
                                                   object({{"pattern", kWire}})})},
                                  {"description", "a block name or \"from.port -> to.port\""}})}})},
       {"replace_wires",
        object({{"type", "array"},
                {"description",
                 "in a diagram that extends another: wires that replace the extended diagram's "
                 "wire into the same input"},
                {"items", object({{"type", "string"},
                                  {"pattern", kWire},
                                  {"description", "from.port -> to.port"}})}})},
       {"log", log_schema()},
       {"metrics", metrics_schema(registry)},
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
  for (const char* key : {"name", "duration", "solver", "parameters", "log", "metrics", "extends",
                          "blocks", "wires", "remove", "replace_wires"})
    extension_sections[key] = true;
  // Which block schema applies depends on `plugins:`; not offered as completions twice.
  auto blocks_of = [](const char* block) {
    return object({{"properties", object({{"blocks", object({{"additionalProperties", ref(block)},
                                                             {"doNotSuggest", true}})}})}});
  };
  // A variant's `blocks:` entry is a new block or, without `type:`, new parameters of one of
  // the extended diagram's blocks (whose type the schema cannot know).
  const Json change = object({{"type", "object"},
                              {"description", "new parameters of a block of the extended diagram"},
                              {"not", object({{"required", array({"type"})}})}});
  const Json variant_blocks =
      object({{"properties",
               object({{"blocks", object({{"additionalProperties",
                                           object({{"anyOf", array({ref("block"), change})}})},
                                          {"doNotSuggest", true}})}})}});
  const Json not_a_variant = object(
      {{"required", array({"blocks"})},
       {"not", object({{"anyOf", array({object({{"required", array({"remove"})}}),
                                        object({{"required", array({"replace_wires"})}})})}})},
       {"errorMessage",
        "remove and replace_wires change a diagram that this one extends: they "
        "need extends"}});
  Json rules = array({object({{"if", object({{"required", array({"extends"})}})},
                              {"then", object({{"properties", std::move(extension_sections)},
                                               {"additionalProperties", false},
                                               {"errorMessage", extension_rule}})},
                              {"else", not_a_variant}}),
                      object({{"if", object({{"required", array({"extends"})}})},
                              {"then", variant_blocks},
                              {"else", object({{"if", object({{"required", array({"plugins"})}})},
                                               {"then", blocks_of("plugin_block")},
                                               {"else", blocks_of("block")}})}})});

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
  schema["$defs"] = block_definitions(value_definitions(Json::object()), registry, closed);
  return schema.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace tandem
