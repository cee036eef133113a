#include "tandem/block_catalog.hpp"

#include <sstream>

#include "tandem/json.hpp"

namespace tandem {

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

}  // namespace tandem
