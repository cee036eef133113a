// Pass 1: subsystems replaced by their blocks, wires through exposed ports connected inside.

#include <algorithm>

#include "parameter_references.hpp"
#include "passes.hpp"
#include "subsystem_trail.hpp"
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
        inner_scope.passed(key, entry.value, scope);  // its formula as written, for messages
        target->location = where;
        // Where the value was given, for the messages about the inner values that use it: the
        // --set of this very parameter, or those of the outer parameters it refers to.
        const auto set = block.overridden.find(key);
        if (set != block.overridden.end())
          target->set_by = set->second;
        else if (!scope->origins().empty())
          target->set_by = scope->origins().front();
      } catch (const DiagramError& e) {
        diagnostics.add(within_subsystem(with_origins(e, where, scope->origins()), trail));
      }
    }
    flat.scopes.push_back(std::move(inner_scope));
    const std::string instance = prefix + block.name;
    flatten(inner, instance + ".", &flat.scopes.back(),
            trail + (trail.empty() ? "" : ", ") + subsystem_step(instance, block.location), flat,
            diagnostics);
    // The inner inputs each exposed input feeds, named as the user of the subsystem writes
    // them; after the inner levels, so that the outermost name is the one kept.
    for (const auto& exposed : inner.inputs)
      for (const auto& [inner_block, inner_port] : exposed.targets) {
        try {
          for (const auto& sink :
               resolve_inputs(inner, instance + ".", inner_block, inner_port, exposed.location))
            flat.exposed_inputs[sink.block + "." + sink.port] = {instance + "." + exposed.name,
                                                                 instance, block.location, trail};
        } catch (const DiagramError&) {
          // A wrong target is reported by the wire into the exposed input, if there is one.
        }
      }
  }
  for (const auto& wire : spec.wires) {
    std::vector<Endpoint> sinks;
    try {
      sinks = resolve_inputs(spec, prefix, wire.to_block, wire.to_port, wire.location);
    } catch (const DiagramError& e) {
      // A wire inside a subsystem's file: which instance of it, as for its blocks.
      diagnostics.add(within_subsystem(e, trail));
      diagnostics.wiring_incomplete = true;
      continue;
    }
    try {
      const auto source =
          resolve_output(spec, prefix, wire.from_block, wire.from_port, wire.location);
      // The ends as written where they are not the flat ports: through a subsystem's port,
      // whose flat block is longer than the name at this level (built only then: a sweep
      // flattens the diagram once a run).
      auto through = [&](const Endpoint& end, const std::string& block) {
        return end.block.size() != prefix.size() + block.size();
      };
      for (const auto& sink : sinks) {
        WireSpec flat_wire{source.block,  source.port,  sink.block, sink.port,
                           wire.location, source.where, sink.where};
        if (through(source, wire.from_block))
          flat_wire.written_from = prefix + wire.from_block + "." + wire.from_port;
        if (through(sink, wire.to_block))
          flat_wire.written_to = prefix + wire.to_block + "." + wire.to_port;
        flat_wire.trail = trail;
        flat.wires.push_back(std::move(flat_wire));
      }
    } catch (const DiagramError& e) {
      diagnostics.add(within_subsystem(e, trail));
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
