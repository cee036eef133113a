// Pass 2: every block built from its type's factory, its parameters checked against the
// type's declaration.

#include "../yaml_location.hpp"
#include "parameter_references.hpp"
#include "passes.hpp"
#include "tandem/suggest.hpp"

namespace tandem::passes {
namespace {

CompiledBlock build_block(const FlatBlock& flat, const BlockRegistry& registry) {
  const BlockSpec& block_spec = flat.spec;
  const BlockRegistry::Entry* entry = registry.find(block_spec.type);
  if (entry == nullptr) {
    std::vector<std::string> types{"subsystem"};
    for (const auto& [type, unused] : registry.entries()) types.push_back(type);
    throw DiagramError(block_spec.type_location, "unknown block type '" + block_spec.type + "'" +
                                                     did_you_mean(block_spec.type, types));
  }
  const BlockDeclaration& declaration = entry->declaration;

  const std::string& file = block_spec.location.file;
  YAML::Node values(YAML::NodeType::Map);
  std::map<std::string, SourceLocation> locations;
  for (auto it = block_spec.parameters.begin(); it != block_spec.parameters.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (key == "type") continue;
    const SourceLocation where = value_location(file, it, block_spec);
    if (declaration.find(key) == nullptr) {
      // An unknown name is shown at its key in the file, or at the --set that gave it.
      const SourceLocation key_location = location_of(file, it->first);
      const bool from_file = key_location.line > 0 && block_spec.overridden.count(key) == 0;
      throw DiagramError(from_file ? key_location : where,
                         "block '" + block_spec.name + "' (" + block_spec.type +
                             ") has no parameter '" + key + "'" +
                             did_you_mean(key, declaration.parameter_names()));
    }
    values[key] = resolve_references(it->second, where, *flat.scope);
    locations[key] = where;
  }
  const Parameters parameters =
      Parameters(block_spec.name, values, locations, block_spec.location).declared_by(declaration);

  CompiledBlock compiled;
  compiled.name = block_spec.name;
  compiled.type = block_spec.type;
  compiled.location = block_spec.location;
  try {
    compiled.block = entry->build(parameters);
  } catch (const DiagramError&) {
    throw;
  } catch (const std::exception& e) {
    throw DiagramError(block_spec.location,
                       "block '" + block_spec.name + "' (" + block_spec.type + "): " + e.what());
  }
  if (parameters.has("period")) {
    if (compiled.block->continuous_state_size() > 0)
      parameters.fail("period", "a block with continuous states cannot have a period");
    compiled.block->set_sample_time(SampleTime::discrete(parameters.number("period")));
    compiled.period_location = parameters.location("period");
  }
  return compiled;
}

}  // namespace

void build_blocks(const FlatDiagram& flat, const BlockRegistry& registry, CompiledDiagram& out) {
  for (const auto& block : flat.blocks) {
    try {
      out.blocks.push_back(build_block(block, registry));
    } catch (const DiagramError& e) {
      if (block.trail.empty()) throw;
      throw DiagramError(e.where(), e.message() + " (" + block.trail + ")");
    }
  }
}

}  // namespace tandem::passes
