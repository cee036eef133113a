// Pass 1: subsystems replaced by their blocks, wires through exposed ports connected inside.

#include <algorithm>

#include "parameter_references.hpp"
#include "passes.hpp"
#include "tandem/suggest.hpp"

namespace tandem::passes {
namespace {

/// Collects the blocks and wires of `spec` under `prefix` ("" or "role.inner.") into `flat`.
/// `scope` resolves the `$name` references of this level; `trail` names where we came from.
void flatten(const DiagramSpec& spec, const std::string& prefix, ParameterScope* scope,
             const std::string& trail, FlatDiagram& flat, Diagnostics& diagnostics) {
  for (const auto& block : spec.blocks) {
    if (block.subsystem.empty()) {
      flat.blocks.push_back({&block, prefix + block.name, scope, trail});
      continue;
    }
    const DiagramSpec& inner = block.subsystem.front();
    // The parameters passed in are evaluated here, in the including diagram's scope.
    ParameterScope inner_scope(inner.parameters);
    std::vector<std::string> names;
    for (const auto& parameter : inner.parameters) names.push_back(parameter.name);
    for (const auto& entry : block.parameters.entries()) {
      const std::string& key = entry.key.text();
      if (key == "type" || key == "file") continue;
      const SourceLocation where = value_location(entry, block);
      auto& inner_parameters = inner_scope.parameters();
      auto target = std::find_if(inner_parameters.begin(), inner_parameters.end(),
                                 [&](const auto& p) { return p.name == key; });
      try {
        if (target == inner_parameters.end())
          throw DiagramError(block.overridden.count(key) ? where : entry.key.location(),
                             "subsystem '" + prefix + block.name + "' (" + inner.file +
                                 ") has no parameter '" + key + "'" + did_you_mean(key, names));
        target->value = scope->resolve(entry.value, where);
        target->location = where;
      } catch (const DiagramError& e) {
        diagnostics.add(e);
      }
    }
    flat.scopes.push_back(std::move(inner_scope));
    flatten(inner, prefix + block.name + ".", &flat.scopes.back(),
            trail + (trail.empty() ? "" : ", ") + "in subsystem '" + prefix + block.name +
                "' included at " + block.location.str(),
            flat, diagnostics);
  }
  for (const auto& wire : spec.wires) {
    std::vector<Endpoint> sinks;
    try {
      sinks = resolve_inputs(spec, prefix, wire.to_block, wire.to_port, wire.location);
    } catch (const DiagramError& e) {
      diagnostics.add(e);
      diagnostics.wiring_incomplete = true;
      continue;
    }
    try {
      const auto source =
          resolve_output(spec, prefix, wire.from_block, wire.from_port, wire.location);
      for (const auto& sink : sinks)
        flat.wires.push_back({source.block, source.port, sink.block, sink.port, wire.location,
                              source.where, sink.where});
    } catch (const DiagramError& e) {
      diagnostics.add(e);
      for (const auto& sink : sinks) diagnostics.miswired_blocks.insert(sink.block);
    }
  }
}

}  // namespace

FlatDiagram flatten_subsystems(const DiagramSpec& spec, Diagnostics& diagnostics) {
  FlatDiagram flat;
  flat.blocks.reserve(spec.blocks.size() + spec.metrics.size());
  flat.wires.reserve(spec.wires.size() + spec.metrics.size());
  flat.scopes.emplace_back(spec.parameters);
  flatten(spec, "", &flat.scopes.front(), "", flat, diagnostics);
  return flat;
}

}  // namespace tandem::passes
