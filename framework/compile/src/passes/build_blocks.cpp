// Pass 2: every block built from its type's factory, its parameters checked against the
// type's declaration.

#include <algorithm>

#include "parameter_references.hpp"
#include "passes.hpp"
#include "tandem/embed/evaluated_parameters.hpp"
#include "tandem/suggest.hpp"

namespace tandem::passes {

std::unique_ptr<Block> build_instance(const BlockRegistry::Entry& entry,
                                      const Parameters& parameters, const std::string& name,
                                      const std::string& type, const SourceLocation& location) {
  std::unique_ptr<Block> block;
  try {
    block = entry.build(parameters);
  } catch (const DiagramError&) {
    throw;
  } catch (const std::exception& e) {
    throw DiagramError(location, "block '" + name + "' (" + type + "): " + e.what());
  } catch (...) {
    // A plugin's constructor may throw anything (`throw 42`): not a reason to terminate.
    throw DiagramError(location, "block '" + name + "' (" + type +
                                     "): its constructor threw something that is "
                                     "not a std::exception");
  }
  if (parameters.has("period")) {
    if (block->continuous_state_size() > 0)
      parameters.fail("period", "a block with continuous states cannot have a period");
    block->set_sample_time(SampleTime::discrete(parameters.number("period")));
  }
  return block;
}

namespace {

CompiledBlock build_block(const FlatBlock& flat, const BlockRegistry& registry) {
  // `flat.scope` is shared by the blocks of one level; resolving marks parameters used.
  const BlockSpec& block_spec = *flat.spec;
  const BlockRegistry::Entry* entry = registry.find(block_spec.type);
  if (entry == nullptr) {
    std::vector<std::string> types{"subsystem"};
    for (const auto& [type, unused] : registry.entries()) types.push_back(type);
    throw DiagramError(block_spec.type_location, "unknown block type '" + block_spec.type + "'" +
                                                     did_you_mean(block_spec.type, types));
  }
  const BlockDeclaration& declaration = entry->declaration;

  Parameters::Values values;
  std::vector<SourceLocation> locations;  // of each value
  // Exactly the room the values need: the compiled block keeps them (`type` is no parameter).
  const std::size_t count =
      block_spec.parameters.size() - (block_spec.parameters.find("type") ? 1 : 0);
  values.reserve(count);
  locations.reserve(count);
  std::vector<DiagramError> errors;  // every bad parameter of the block, not only the first
  std::set<std::string> unresolved;
  std::vector<std::pair<std::string, std::string>> formulas;  // CompiledBlock::formulas
  // The `--set`s and sweep values behind each value (where it is, its origins), for the
  // messages about it: they are located at the value in the file, which did not say it.
  std::vector<std::pair<SourceLocation, std::vector<SourceLocation>>> origins;
  // A parameter of a block inside a subsystem set by --set is reported at the --set, which
  // does not say where the block is: its place in the subsystem's file is added.
  std::vector<SourceLocation> set_inside;
  auto noted = [&](const DiagramError& error) {
    DiagramError result = error;
    for (const auto& [where, from] : origins) result = with_origins(result, where, from);
    if (set_inside.empty()) return result;
    std::vector<DiagramError> placed;
    for (const auto& one : result.errors()) {
      const bool at_set =
          std::any_of(set_inside.begin(), set_inside.end(),
                      [&](const SourceLocation& set) { return set.str() == one.where().str(); });
      placed.emplace_back(one.where(), at_set ? one.message() + " (block '" + flat.name +
                                                    "' is at " + block_spec.location.str() + ")"
                                              : one.message());
    }
    return DiagramError(placed);
  };
  for (const auto& entry : block_spec.parameters.entries()) {
    const std::string& key = entry.key.text();
    if (key == "type") continue;
    const SourceLocation where = value_location(entry, block_spec);
    if (!flat.trail.empty() && block_spec.overridden.count(key) > 0) set_inside.push_back(where);
    if (declaration.find(key) == nullptr) {
      // An unknown name is shown at its key in the file, or at the --set that gave it.
      const SourceLocation key_location = entry.key.location();
      const bool from_file = key_location.line > 0 && block_spec.overridden.count(key) == 0;
      errors.emplace_back(from_file ? key_location : where,
                          "block '" + flat.name + "' (" + block_spec.type + ") has no parameter '" +
                              key + "'" + did_you_mean(key, declaration.parameter_names()));
      continue;
    }
    try {
      // Keys are unique (the document's are checked; a --set replaces the value in its map).
      Value resolved = flat.scope->resolve(entry.value, where);
      // A formula that cannot be evaluated is quoted as written, not with its numbers put in.
      const ParameterKind kind = declaration.find(key)->kind();
      // Only numbers are formulas: a string parameter ("++") is not tried as one (muParser
      // refusing it costs microseconds a block).
      if (kind == ParameterKind::kNumber || kind == ParameterKind::kInteger ||
          kind == ParameterKind::kVector || kind == ParameterKind::kMatrix) {
        flat.scope->check_formulas(entry.value, resolved, where,
                                   "block '" + flat.name + "', parameter '" + key + "'");
        if (written_as_formula(entry.value)) formulas.emplace_back(key, formula_text(entry.value));
      } else if (entry.value.is_string() && entry.value.text().find('$') != std::string::npos) {
        formulas.emplace_back(key, formula_text(entry.value));  // `expr: $gain*u1`, as written
      }
      values.emplace_back(key, std::move(resolved));
      locations.push_back(where);
    } catch (const DiagramError& e) {
      errors.push_back(e);
      unresolved.insert(key);
    }
    if (!flat.scope->origins().empty()) origins.emplace_back(where, flat.scope->origins());
  }
  const Parameters given(flat.name, std::move(values), std::move(locations), block_spec.location);
  if (!errors.empty()) {
    for (const auto& error : given.errors_against(declaration, unresolved)) errors.push_back(error);
    throw noted(DiagramError(errors));
  }
  // The one check of the values (the block's factory does not check them again).
  const Parameters parameters = [&] {
    try {
      return given.declared_by(declaration);
    } catch (const DiagramError& e) {
      throw noted(e);
    }
  }();

  CompiledBlock compiled;
  compiled.name = flat.name;
  compiled.type = block_spec.type;
  compiled.block =
      build_instance(*entry, parameters, flat.name, block_spec.type, block_spec.location);
  compiled.entry = entry;
  compiled.parameters = parameters;
  compiled.formulas = std::move(formulas);
  return compiled;
}

}  // namespace

void build_blocks(FlatDiagram& flat, const BlockRegistry& registry, CompiledDiagram& out,
                  Diagnostics& diagnostics) {
  // Exactly as many as there are: a vector grown by doubling keeps up to twice the memory.
  out.blocks.reserve(flat.blocks.size());
  for (const auto& block : flat.blocks) {
    try {
      out.blocks.push_back(build_block(block, registry));
    } catch (const DiagramError& e) {
      diagnostics.broken_blocks.insert(block.name);
      if (block.trail.empty()) {
        diagnostics.add(e);
      } else {
        for (const auto& one : e.errors())
          diagnostics.add(DiagramError(one.where(), one.message() + " (" + block.trail + ")"));
      }
    }
  }
  // Names are unique (the flattened diagram's are); the first of two would win.
  out.block_index.build(out.blocks.size(),
                        [&](std::size_t b) -> const std::string& { return out.blocks[b].name; });
}

std::vector<DiagramWarning> unused_parameters(const FlatDiagram& flat) {
  std::vector<DiagramWarning> warnings;
  std::set<std::string> seen;  // a subsystem included twice warns once
  for (const auto& scope : flat.scopes)
    for (const DiagramParameter* parameter : scope.unused())
      if (seen.insert(parameter->location.str() + parameter->name).second)
        warnings.push_back({parameter->location, "diagram parameter '" + parameter->name +
                                                     "' is not used by any block"});
  return warnings;
}

}  // namespace tandem::passes
