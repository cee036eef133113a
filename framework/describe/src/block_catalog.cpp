#include "tandem/embed/block_catalog.hpp"

#include <cctype>
#include <nlohmann/json.hpp>
#include <sstream>

#include "value_json.hpp"

namespace tandem {
namespace {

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

std::vector<PortDeclaration> with_family(std::vector<PortDeclaration> ports,
                                         const PortDeclaration* family) {
  if (family != nullptr) {
    PortDeclaration documented = *family;
    documented.name += "1.." + family->name + "n";
    ports.push_back(std::move(documented));
  }
  return ports;
}

void text_of(std::ostringstream& out, const BlockDeclaration& d) {
  out << d.type_name() << " - " << d.summary_text() << "\n";
  auto ports = [&](const char* title, const std::vector<PortDeclaration>& list) {
    if (list.empty()) return;
    out << "  " << title << ":\n";
    for (const auto& port : list)
      out << "    " << port.name << " [" << port_width_text(port) << "]  " << port.doc
          << (port.condition.empty() ? "" : " (" + port.condition + ")") << "\n";
  };
  ports("inputs", documented_inputs(d));
  ports("outputs", documented_outputs(d));
  if (!d.zero_crossings().empty()) {
    out << "  zero crossings:\n";
    for (const auto& crossing : d.zero_crossings())
      out << "    " << crossing.name << " (" << crossing_direction_name(crossing.direction) << ")  "
          << crossing.doc << "\n";
  }
  if (!d.parameters().empty()) {
    out << "  parameters:\n";
    for (const auto& parameter : d.parameters()) {
      out << "    " << parameter.name() << " (" << parameter_kind_name(parameter.kind());
      if (!parameter.unit_text().empty()) out << ", " << parameter.unit_text();
      if (!parameter.constraint_text().empty()) out << ", " << parameter.constraint_text();
      out << (parameter.required() ? ", required" : ", default " + parameter.default_text());
      out << ")  " << parameter.description() << "\n";
    }
  }
}

}  // namespace

std::string port_width_text(const PortDeclaration& port) {
  return port.width_doc.empty() ? std::to_string(port.width) : port.width_doc;
}

std::vector<PortDeclaration> documented_inputs(const BlockDeclaration& declaration) {
  return with_family(declaration.input_ports(), declaration.input_family());
}

std::vector<PortDeclaration> documented_outputs(const BlockDeclaration& declaration) {
  return with_family(declaration.output_ports(), declaration.output_family());
}

std::string parameter_summary(const ParameterDeclaration& parameter) {
  std::string details = parameter_kind_name(parameter.kind());
  if (!parameter.unit_text().empty()) details += ", " + parameter.unit_text();
  if (!parameter.constraint_text().empty()) details += "; " + parameter.constraint_text();
  details += parameter.required() ? "; required" : "; default " + parameter.default_text();
  return parameter.description() + (parameter.description().empty() ? "(" : " (") + details + ")";
}

std::string block_type_text(const BlockDeclaration& declaration) {
  std::ostringstream out;
  text_of(out, declaration);
  out << "  (every block also takes period: number, s, > 0)\n";
  return out.str();
}

std::string block_catalog_text(const BlockRegistry& registry) {
  std::ostringstream out;
  for (const auto& [type, entry] : registry.entries()) {
    text_of(out, entry.declaration);
    out << "\n";
  }
  return out.str();
}

std::string block_catalog_json(const BlockRegistry& registry) {
  nlohmann::ordered_json catalog = nlohmann::ordered_json::array();
  for (const auto& [type, entry] : registry.entries()) {
    const BlockDeclaration& d = entry.declaration;
    auto ports = [](const std::vector<PortDeclaration>& list) {
      nlohmann::ordered_json array = nlohmann::ordered_json::array();
      for (const auto& port : list) {
        nlohmann::ordered_json entry = {
            {"name", port.name}, {"width", port_width_text(port)}, {"description", port.doc}};
        if (!port.condition.empty()) entry["condition"] = port.condition;
        if (!port.unit_text.empty()) entry["unit"] = port.unit_text;
        array.push_back(std::move(entry));
      }
      return array;
    };
    nlohmann::ordered_json crossings = nlohmann::ordered_json::array();
    for (const auto& crossing : d.zero_crossings())
      crossings.push_back({{"name", crossing.name},
                           {"direction", crossing_direction_name(crossing.direction)},
                           {"description", crossing.doc}});
    nlohmann::ordered_json parameters = nlohmann::ordered_json::array();
    for (const auto& p : d.parameters()) {
      nlohmann::ordered_json parameter = {
          {"name", p.name()}, {"type", parameter_kind_name(p.kind())}, {"required", p.required()}};
      if (p.default_node()) {
        parameter["default"] = value_to_json(*p.default_node());
      } else if (!p.required()) {
        parameter["default"] = p.default_text();
      }
      if (!p.unit_text().empty()) parameter["unit"] = p.unit_text();
      if (!p.constraint_text().empty()) parameter["allowed"] = p.constraint_text();
      parameter["description"] = p.description();
      parameters.push_back(std::move(parameter));
    }
    catalog.push_back({{"type", type},
                       {"summary", d.summary_text()},
                       {"inputs", ports(documented_inputs(d))},
                       {"outputs", ports(documented_outputs(d))},
                       {"parameters", std::move(parameters)}});
    if (!crossings.empty()) catalog.back()["zero_crossings"] = std::move(crossings);
  }
  return catalog.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string block_catalog_markdown(const BlockRegistry& registry) {
  std::ostringstream out;
  out << "# Block reference\n\n"
      << "<!-- Generated by `tandem blocks --markdown`: do not edit. Regenerate with\n"
      << "     build/bin/tandem blocks --markdown > docs/blocks.md -->\n\n"
      << "The block types built into tandem, with their ports and parameters, as each block\n"
      << "type declares them. This file is generated: after adding or changing a block,\n"
      << "regenerate it with `build/bin/tandem blocks --markdown > docs/blocks.md` (a test fails\n"
      << "while it is out of date).\n\n"
      << "In a diagram, parameters sit beside `type:`; a parameter without a default is\n"
      << "required, and a value outside the allowed range is an error located at it. Every\n"
      << "block also takes `period` (number > 0, s), which makes it discrete with that period.\n"
      << "Any parameter value may be a `$name` reference to the diagram's `parameters:`. A\n"
      << "*vector* is a number or a list of numbers; a *matrix* is a number, a list of numbers\n"
      << "(one row) or a list of rows; bounds apply to each element. A subsystem is a block\n"
      << "`{type: subsystem, file: other.yaml, ...}` whose other keys are parameters of the\n"
      << "included diagram.\n\n"
      << "| type | summary |\n|---|---|\n";
  for (const auto& [type, entry] : registry.entries())
    out << "| [`" << type << "`](#" << anchor(type) << ") | "
        << cell(entry.declaration.summary_text()) << " |\n";
  for (const auto& [type, entry] : registry.entries()) {
    const BlockDeclaration& d = entry.declaration;
    out << "\n## `" << type << "`\n\n" << d.summary_text() << "\n\n";
    const auto inputs = documented_inputs(d), outputs = documented_outputs(d);
    if (inputs.empty() && outputs.empty()) {
      out << "No ports.\n\n";
    } else {
      out << "| port | direction | width | description |\n|---|---|---|---|\n";
      auto ports = [&](const char* direction, const std::vector<PortDeclaration>& list) {
        for (const auto& port : list)
          out << "| `" << cell(port.name) << "` | " << direction << " | "
              << cell(port_width_text(port)) << " | " << cell(port.doc)
              << (port.condition.empty() ? "" : " (" + cell(port.condition) + ")") << " |\n";
      };
      ports("input", inputs);
      ports("output", outputs);
      out << "\n";
    }
    if (!d.zero_crossings().empty()) {
      out << "| zero crossing | direction | description |\n|---|---|---|\n";
      for (const auto& crossing : d.zero_crossings())
        out << "| `" << cell(crossing.name) << "` | " << crossing_direction_name(crossing.direction)
            << " | " << cell(crossing.doc) << " |\n";
      out << "\n";
    }
    if (d.parameters().empty()) {
      out << "No parameters besides `period`.\n";
      continue;
    }
    out << "| parameter | type | unit | allowed | default | description |\n"
        << "|---|---|---|---|---|---|\n";
    for (const auto& parameter : d.parameters()) {
      std::string fallback = "*required*";
      if (parameter.default_node()) {
        fallback = "`" + cell(parameter.default_text()) + "`";
      } else if (!parameter.required()) {
        fallback = cell(parameter.default_text());
      }
      out << "| `" << cell(parameter.name()) << "` | "
          << cell(parameter_kind_name(parameter.kind())) << " | " << cell(parameter.unit_text())
          << " | " << cell(parameter.constraint_text()) << " | " << fallback << " | "
          << cell(parameter.description()) << " |\n";
    }
  }
  return out.str();
}

}  // namespace tandem
