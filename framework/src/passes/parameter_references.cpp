#include "parameter_references.hpp"

#include "tandem/suggest.hpp"

namespace tandem::passes {

YAML::Node resolve_references(const YAML::Node& node, const SourceLocation& where,
                              const std::vector<DiagramParameter>& scope, int depth) {
  if (depth > 16) throw DiagramError(where, "parameter references nest too deeply (a cycle?)");
  if (node.IsScalar() && node.Tag() != "!" && !node.Scalar().empty() && node.Scalar()[0] == '$') {
    const std::string name = node.Scalar().substr(1);
    std::vector<std::string> names;
    for (const auto& parameter : scope) {
      if (parameter.name == name)
        return resolve_references(parameter.value, where, scope, depth + 1);
      names.push_back(parameter.name);
    }
    throw DiagramError(where,
                       "unknown diagram parameter '$" + name + "'" + did_you_mean(name, names));
  }
  if (node.IsSequence()) {
    YAML::Node copy(YAML::NodeType::Sequence);
    for (const auto& element : node)
      copy.push_back(resolve_references(element, where, scope, depth));
    return copy;
  }
  if (node.IsMap()) {
    YAML::Node copy(YAML::NodeType::Map);
    for (auto it = node.begin(); it != node.end(); ++it)
      copy[it->first.Scalar()] = resolve_references(it->second, where, scope, depth);
    return copy;
  }
  return node;
}

}  // namespace tandem::passes
