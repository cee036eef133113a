// After the blocks are built: the diagram parameters of each scope evaluated, for the lists
// of evaluated parameters (evaluated_parameters.hpp).

#include <string>
#include <unordered_map>

#include "passes.hpp"
#include "tandem/embed/evaluated_parameters.hpp"

namespace tandem::passes {
namespace {

/// Every subsystem instance of `spec` by its prefix (`role.inner.`), found in one walk (the
/// depth of subsystems is bounded by the loader).
void collect_instances(const DiagramSpec& spec, const std::string& prefix,
                       std::unordered_map<std::string, const BlockSpec*>& instances) {
  for (const auto& block : spec.blocks) {
    if (block.subsystem.empty()) continue;
    const std::string inner = prefix + block.name + ".";
    instances.emplace(inner, &block);
    collect_instances(block.subsystem.front(), inner, instances);
  }
}

}  // namespace

void evaluate_diagram_parameters(const DiagramSpec& spec, FlatDiagram& flat, CompiledDiagram& out) {
  // A scope's instance name, from a block in it (`motor.gain` in `motor`'s scope); the
  // diagram's own scope is the first.
  std::unordered_map<const ParameterScope*, std::string> prefixes;
  if (!flat.scopes.empty()) prefixes[&flat.scopes.front()] = "";
  for (const auto& block : flat.blocks)
    if (block.scope != nullptr && block.spec != nullptr && prefixes.count(block.scope) == 0 &&
        block.name.size() >= block.spec->name.size())
      prefixes.emplace(block.scope,
                       block.name.substr(0, block.name.size() - block.spec->name.size()));
  std::unordered_map<std::string, const BlockSpec*> instances;
  if (flat.scopes.size() > 1) collect_instances(spec, "", instances);
  for (auto& scope : flat.scopes) {
    const auto prefix = prefixes.find(&scope);
    if (prefix == prefixes.end()) continue;  // a subsystem with nothing but subsystems in it
    // A subsystem instance's parameters hold what the instance passed, resolved: its
    // formula is the one written at the instance.
    const auto instance = prefix->second.empty() ? instances.end() : instances.find(prefix->second);
    for (const auto& parameter : scope.parameters()) {
      const Value* passed =
          instance != instances.end() ? instance->second->parameters.find(parameter.name) : nullptr;
      Value value = parameter.value;
      try {
        value = scope.resolve(parameter.value, parameter.location);
      } catch (const DiagramError&) {
        // An unused parameter that cannot be resolved is a warning's business, not an error:
        // listed as written.
      }
      // Evaluated when listed (evaluated_parameters()), not at every compile.
      EvaluatedParameter entry;
      entry.name = prefix->second + parameter.name;
      entry.value = std::move(value);
      entry.written = passed != nullptr ? *passed : parameter.value;
      out.diagram_parameters.push_back(std::move(entry));
    }
  }
}

}  // namespace tandem::passes
