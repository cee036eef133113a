#include "tandem/block_catalog.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

#include "tandem/json.hpp"

namespace tandem {
namespace {

bool is_number(const YAML::Node& node) {
  double value = 0.0;
  return node.IsScalar() && !node.Scalar().empty() && YAML::convert<double>::decode(node, value) &&
         std::isfinite(value);
}

bool is_number_list(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0) return false;
  for (const auto& element : node)
    if (!is_number(element)) return false;
  return true;
}

bool is_row_list(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0) return false;
  for (const auto& row : node)
    if (!is_number_list(row) || row.size() != node[0].size()) return false;
  return true;
}

/// `text` fit for a Markdown table cell: no line breaks, pipes escaped.
std::string cell(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '|') {
      out += "\\|";
    } else if (ch == '\n' || ch == '\r') {
      out += ' ';
    } else {
      out += ch;
    }
  }
  return out;
}

/// The anchor GitHub gives the heading "## `type`".
std::string anchor(const std::string& type) {
  std::string out;
  for (const char ch : type) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || ch == '_' || ch == '-') out += static_cast<char>(std::tolower(c));
    if (ch == ' ') out += '-';
  }
  return out;
}

}  // namespace

std::optional<YAML::Node> parameter_default_value(const ParameterDoc& parameter) {
  if (parameter.default_value.empty()) return std::nullopt;
  if (parameter.type == "string") return YAML::Node(parameter.default_value);
  YAML::Node node;
  try {
    node = YAML::Load(parameter.default_value);
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
  bool valid = false;
  if (parameter.type == "number") {
    valid = is_number(node);
  } else if (parameter.type == "integer") {
    valid = is_number(node) && node.as<double>() == std::floor(node.as<double>());
  } else if (parameter.type == "boolean") {
    bool value = false;
    valid = node.IsScalar() && YAML::convert<bool>::decode(node, value);
  } else if (parameter.type == "vector") {
    valid = is_number(node) || is_number_list(node);
  } else if (parameter.type == "matrix") {
    valid = is_number(node) || is_number_list(node) || is_row_list(node);
  }
  if (!valid) return std::nullopt;
  return node;
}

std::string block_catalog_text(const BlockRegistry& registry) {
  std::ostringstream out;
  for (const auto& [type, entry] : registry.entries()) {
    const BlockInfo& info = entry.info;
    out << type << " - " << info.summary << "\n";
    auto ports = [&](const char* title, const std::vector<PortDoc>& list) {
      if (list.empty()) return;
      out << "  " << title << ":\n";
      for (const auto& port : list)
        out << "    " << port.name << " [" << port.width << "]  " << port.description << "\n";
    };
    ports("inputs", info.inputs);
    ports("outputs", info.outputs);
    if (!info.parameters.empty()) {
      out << "  parameters:\n";
      for (const auto& parameter : info.parameters) {
        out << "    " << parameter.name << " (" << parameter.type;
        out << (parameter.default_value.empty() ? ", required"
                                                : ", default " + parameter.default_value);
        out << ")  " << parameter.description << "\n";
      }
    }
    out << "\n";
  }
  return out.str();
}

std::string block_catalog_json(const BlockRegistry& registry) {
  std::ostringstream out;
  out << "[\n";
  bool first = true;
  for (const auto& [type, entry] : registry.entries()) {
    const BlockInfo& info = entry.info;
    if (!first) out << ",\n";
    first = false;
    auto ports = [&](const std::vector<PortDoc>& list) {
      std::string text = "[";
      for (std::size_t i = 0; i < list.size(); ++i)
        text += (i ? ", " : "") + std::string("{\"name\": ") + json_quote(list[i].name) +
                ", \"width\": " + json_quote(list[i].width) +
                ", \"description\": " + json_quote(list[i].description) + "}";
      return text + "]";
    };
    out << "  {\"type\": " << json_quote(type) << ", \"summary\": " << json_quote(info.summary)
        << ",\n   \"inputs\": " << ports(info.inputs)
        << ",\n   \"outputs\": " << ports(info.outputs) << ",\n   \"parameters\": [";
    for (std::size_t i = 0; i < info.parameters.size(); ++i) {
      const auto& p = info.parameters[i];
      out << (i ? ", " : "") << "{\"name\": " << json_quote(p.name)
          << ", \"type\": " << json_quote(p.type)
          << ", \"required\": " << (p.default_value.empty() ? "true" : "false");
      if (!p.default_value.empty()) out << ", \"default\": " << json_quote(p.default_value);
      out << ", \"description\": " << json_quote(p.description) << "}";
    }
    out << "]}";
  }
  out << "\n]\n";
  return out.str();
}

std::string block_catalog_markdown(const BlockRegistry& registry) {
  std::ostringstream out;
  out << "# Block reference\n\n"
      << "<!-- Generated by `tandem blocks --markdown`: do not edit. Regenerate with\n"
      << "     build/bin/tandem blocks --markdown > docs/blocks.md -->\n\n"
      << "The block types built into tandem, with their ports and parameters, as the block\n"
      << "registry documents them. This file is generated: after adding or changing a block,\n"
      << "regenerate it with `build/bin/tandem blocks --markdown > docs/blocks.md` (a test fails\n"
      << "while it is out of date).\n\n"
      << "In a diagram, parameters sit beside `type:`; a parameter without a default is\n"
      << "required. Every block also takes `period` (number > 0, s), which makes it discrete\n"
      << "with that period. Any parameter value may be a `$name` reference to the diagram's\n"
      << "`parameters:`. A *vector* is a number or a list of numbers; a *matrix* is a number, a\n"
      << "list of numbers (one row) or a list of rows. A subsystem is a block\n"
      << "`{type: subsystem, file: other.yaml, ...}` whose other keys are parameters of the\n"
      << "included diagram.\n\n"
      << "| type | summary |\n|---|---|\n";
  for (const auto& [type, entry] : registry.entries())
    out << "| [`" << type << "`](#" << anchor(type) << ") | " << cell(entry.info.summary) << " |\n";
  for (const auto& [type, entry] : registry.entries()) {
    const BlockInfo& info = entry.info;
    out << "\n## `" << type << "`\n\n" << info.summary << "\n\n";
    if (info.inputs.empty() && info.outputs.empty()) {
      out << "No ports.\n\n";
    } else {
      out << "| port | direction | width | description |\n|---|---|---|---|\n";
      auto ports = [&](const char* direction, const std::vector<PortDoc>& list) {
        for (const auto& port : list)
          out << "| `" << cell(port.name) << "` | " << direction << " | " << cell(port.width)
              << " | " << cell(port.description) << " |\n";
      };
      ports("input", info.inputs);
      ports("output", info.outputs);
      out << "\n";
    }
    if (info.parameters.empty()) {
      out << "No parameters besides `period`.\n";
      continue;
    }
    out << "| parameter | type | default | description |\n|---|---|---|---|\n";
    for (const auto& parameter : info.parameters) {
      std::string fallback = "*required*";
      if (parameter_default_value(parameter)) {
        fallback = "`" + cell(parameter.default_value) + "`";
      } else if (!parameter.default_value.empty()) {
        fallback = cell(parameter.default_value);
      }
      out << "| `" << cell(parameter.name) << "` | " << cell(parameter.type) << " | " << fallback
          << " | " << cell(parameter.description) << " |\n";
    }
  }
  return out.str();
}

}  // namespace tandem
