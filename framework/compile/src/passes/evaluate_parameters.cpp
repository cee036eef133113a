// After the blocks are built: the diagram parameters of each scope evaluated, for the lists
// of evaluated parameters (evaluated_parameters.hpp).

#include <map>

#include "passes.hpp"
#include "tandem/embed/evaluated_parameters.hpp"

namespace tandem::passes {
namespace {

/// The subsystem instance `prefix` (`role.inner.`) names in `spec`, or nullptr.
const BlockSpec* instance_of(const DiagramSpec& spec, const std::string& prefix) {
  const DiagramSpec* level = &spec;
  const BlockSpec* found = nullptr;
  std::size_t start = 0;
  // Each level is a name and a dot; the depth of subsystems is bounded by the loader.
  for (std::size_t dot = prefix.find('.'); dot != std::string::npos;
       start = dot + 1, dot = prefix.find('.', start)) {
    if (level == nullptr) return nullptr;
    const std::string name = prefix.substr(start, dot - start);
    found = nullptr;
    for (const auto& block : level->blocks)
      if (block.name == name) found = &block;
    if (found == nullptr) return nullptr;
    level = found->subsystem.empty() ? nullptr : &found->subsystem.front();
  }
  return found;
}

}  // namespace

void evaluate_diagram_parameters(const DiagramSpec& spec, FlatDiagram& flat, CompiledDiagram& out) {
  // A scope's instance name, from a block in it (`motor.gain` in `motor`'s scope); the
  // diagram's own scope is the first.
  std::map<const ParameterScope*, std::string> prefixes;
  if (!flat.scopes.empty()) prefixes[&flat.scopes.front()] = "";
  for (const auto& block : flat.blocks)
    if (block.scope != nullptr && block.spec != nullptr &&
        block.name.size() >= block.spec->name.size())
      prefixes.emplace(block.scope,
                       block.name.substr(0, block.name.size() - block.spec->name.size()));
  for (auto& scope : flat.scopes) {
    const auto prefix = prefixes.find(&scope);
    if (prefix == prefixes.end()) continue;  // a subsystem with nothing but subsystems in it
    // A subsystem instance's parameters hold what the instance passed, resolved: its
    // formula is the one written at the instance.
    const BlockSpec* instance =
        prefix->second.empty() ? nullptr : instance_of(spec, prefix->second);
    for (const auto& parameter : scope.parameters()) {
      const Value* passed =
          instance != nullptr ? instance->parameters.find(parameter.name) : nullptr;
      const Value& written = passed != nullptr ? *passed : parameter.value;
      Value value = parameter.value;
      try {
        value = evaluated_value(scope.resolve(parameter.value, parameter.location));
      } catch (const DiagramError&) {
        // An unused parameter that cannot be resolved is a warning's business, not an error:
        // listed as written.
      }
      out.diagram_parameters.push_back({prefix->second + parameter.name, false, std::move(value),
                                        written_as_formula(written) ? formula_text(written) : ""});
    }
  }
}

}  // namespace tandem::passes
