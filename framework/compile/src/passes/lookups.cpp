// Lookups of blocks and ports by name, shared by the compiler's passes.

#include <set>

#include "passes.hpp"
#include "subsystem_trail.hpp"
#include "tandem/suggest.hpp"

namespace tandem::passes {
namespace {

std::string port_names(const std::vector<PortDeclaration>& ports) {
  if (ports.empty()) return "none";
  std::string names;
  for (const auto& port : ports) names += (names.empty() ? "" : ", ") + port.name;
  return names;
}

std::vector<std::string> names_of(const std::vector<PortDeclaration>& ports) {
  std::vector<std::string> names;
  for (const auto& port : ports) names.push_back(port.name);
  return names;
}

const ExposedPortSpec& exposed(const std::vector<ExposedPortSpec>& ports,
                               const std::string& subsystem, const DiagramSpec& inner,
                               const std::string& port, const char* direction,
                               const SourceLocation& where) {
  std::vector<std::string> names;
  for (const auto& candidate : ports) {
    if (candidate.name == port) return candidate;
    names.push_back(candidate.name);
  }
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  throw DiagramError(where, "subsystem '" + subsystem + "' (" + inner.file + ") has no " +
                                direction + " port '" + port + "'" + did_you_mean(port, names) +
                                "; its " + direction + "s are: " + (list.empty() ? "none" : list));
}

}  // namespace

const BlockSpec& local_block(const DiagramSpec& spec, const std::string& prefix,
                             const std::string& name, const SourceLocation& where) {
  if (spec.block_index.size() == spec.blocks.size()) {
    const auto it = spec.block_index.find(name);
    if (it != spec.block_index.end()) return spec.blocks[it->second];
  }
  std::vector<std::string> names;
  for (const auto& block : spec.blocks) {
    if (block.name == name) return block;
    names.push_back(block.name);
  }
  throw DiagramError(where, "unknown block '" + prefix + name + "'" + did_you_mean(name, names));
}

Endpoint resolve_output(const DiagramSpec& spec, const std::string& prefix, const std::string& name,
                        const std::string& port, const SourceLocation& where) {
  const BlockSpec& block = local_block(spec, prefix, name, where);
  if (block.subsystem.empty()) return {prefix + name, port, where};
  const DiagramSpec& inner = block.subsystem.front();
  const ExposedPortSpec& out = exposed(inner.outputs, prefix + name, inner, port, "output", where);
  const auto& [inner_block, inner_port] = out.targets.front();
  try {
    return resolve_output(inner, prefix + name + ".", inner_block, inner_port, out.location);
  } catch (const DiagramError& e) {
    // Located in the subsystem's file, which may be included many times: say which instance.
    throw within_subsystem(e, subsystem_step(prefix + name, block.location));
  }
}

std::vector<Endpoint> resolve_inputs(const DiagramSpec& spec, const std::string& prefix,
                                     const std::string& name, const std::string& port,
                                     const SourceLocation& where) {
  const BlockSpec& block = local_block(spec, prefix, name, where);
  if (block.subsystem.empty()) return {{prefix + name, port, where}};
  const DiagramSpec& inner = block.subsystem.front();
  const ExposedPortSpec& in = exposed(inner.inputs, prefix + name, inner, port, "input", where);
  std::vector<Endpoint> sinks;
  try {
    for (const auto& [inner_block, inner_port] : in.targets)
      for (auto& sink :
           resolve_inputs(inner, prefix + name + ".", inner_block, inner_port, in.location))
        sinks.push_back(std::move(sink));
  } catch (const DiagramError& e) {
    throw within_subsystem(e, subsystem_step(prefix + name, block.location));  // as above
  }
  return sinks;
}

Endpoint resolve_signal_path(const DiagramSpec& spec, const std::string& block,
                             const std::string& port, const SourceLocation& where) {
  const DiagramSpec* level = &spec;
  std::string prefix, rest = block;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    const BlockSpec& outer = local_block(*level, prefix, rest.substr(0, dot), where);
    if (outer.subsystem.empty()) break;
    prefix += outer.name + ".";
    level = &outer.subsystem.front();
    rest = rest.substr(dot + 1);
  }
  return resolve_output(*level, prefix, rest, port, where);
}

namespace {

/// How many of the diagram's blocks come from its files: those added for its metrics come
/// last, one per entry of `metrics:`.
std::size_t file_block_count(const CompiledDiagram& diagram) {
  const std::size_t metrics = diagram.spec.metrics.size();
  return diagram.blocks.size() > metrics ? diagram.blocks.size() - metrics : 0;
}

/// Whether `name` is a block of the diagram's files.
bool is_file_block(const CompiledDiagram& diagram, const std::string& name) {
  const int index = diagram.find_block(name);
  return index >= 0 && static_cast<std::size_t>(index) < file_block_count(diagram);
}

/// The names of the blocks of one level (`prefix`) of a compiled diagram, in file order: a
/// subsystem's name where its first block is.
std::vector<std::string> level_names(const CompiledDiagram& diagram, const DiagramSpec& level,
                                     const std::string& prefix) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (std::size_t b = 0; b < file_block_count(diagram); ++b) {
    const std::string& name = diagram.blocks[b].name;
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string first =
        name.substr(prefix.size(), name.find('.', prefix.size()) - prefix.size());
    if (seen.insert(first).second) names.push_back(first);
  }
  for (const auto& subsystem : level.blocks)  // a subsystem without blocks
    if (!subsystem.subsystem.empty() && seen.insert(subsystem.name).second)
      names.push_back(subsystem.name);
  return names;
}

[[noreturn]] void unknown_block(const CompiledDiagram& diagram, const DiagramSpec& level,
                                const std::string& prefix, const std::string& name,
                                const SourceLocation& where) {
  throw DiagramError(where, "unknown block '" + prefix + name + "'" +
                                did_you_mean(name, level_names(diagram, level, prefix)));
}

/// The subsystem `name` of one level of an outline, or nullptr.
const DiagramSpec* subsystem_of(const DiagramSpec& level, const std::string& name) {
  const auto it = level.block_index.find(name);
  if (it == level.block_index.end() || it->second >= level.blocks.size()) return nullptr;
  const BlockSpec& block = level.blocks[it->second];
  return block.subsystem.empty() ? nullptr : &block.subsystem.front();
}

/// resolve_output() on a compiled diagram: `level` is an outline of one level.
Endpoint compiled_output(const CompiledDiagram& diagram, const DiagramSpec& level,
                         const std::string& prefix, const std::string& name,
                         const std::string& port, const SourceLocation& where) {
  const DiagramSpec* subsystem = subsystem_of(level, name);
  if (subsystem == nullptr) {
    if (!is_file_block(diagram, prefix + name)) unknown_block(diagram, level, prefix, name, where);
    return {prefix + name, port, where};
  }
  const DiagramSpec& inner = *subsystem;
  const ExposedPortSpec& out = exposed(inner.outputs, prefix + name, inner, port, "output", where);
  const auto& [inner_block, inner_port] = out.targets.front();
  try {
    return compiled_output(diagram, inner, prefix + name + ".", inner_block, inner_port,
                           out.location);
  } catch (const DiagramError& e) {
    // As resolve_output() says it; the outline keeps the instance's location.
    throw within_subsystem(
        e, subsystem_step(prefix + name, level.blocks[level.block_index.at(name)].location));
  }
}

}  // namespace

Endpoint resolve_compiled_signal_path(const CompiledDiagram& diagram, const std::string& block,
                                      const std::string& port, const SourceLocation& where) {
  const DiagramSpec* level = &diagram.spec;
  std::string prefix, rest = block;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    const std::string first = rest.substr(0, dot);
    const DiagramSpec* subsystem = subsystem_of(*level, first);
    if (subsystem == nullptr) {
      if (!is_file_block(diagram, prefix + first))
        unknown_block(diagram, *level, prefix, first, where);
      break;  // a block, not a subsystem: the rest names no block of it
    }
    prefix += first + ".";
    level = subsystem;
    rest = rest.substr(dot + 1);
  }
  return compiled_output(diagram, *level, prefix, rest, port, where);
}

int find_block(const CompiledDiagram& diagram, const std::string& name,
               const SourceLocation& where) {
  const int index = diagram.find_block(name);
  if (index >= 0) return index;
  std::vector<std::string> names;
  for (const auto& block : diagram.blocks) names.push_back(block.name);
  throw DiagramError(where, "unknown block '" + name + "'" + did_you_mean(name, names));
}

int find_port(const CompiledBlock& block, const std::vector<PortDeclaration>& ports,
              const std::string& port, const char* direction, const SourceLocation& where) {
  for (std::size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == port) return static_cast<int>(i);
  throw DiagramError(where, "block '" + block.name + "' (" + block.type + ") has no " + direction +
                                " port '" + port + "'" + did_you_mean(port, names_of(ports)) +
                                "; its " + direction + "s are: " + port_names(ports));
}

SourceLocation value_location(const Value::Entry& entry, const BlockSpec& spec) {
  const auto set = spec.overridden.find(entry.key.text());
  if (set != spec.overridden.end()) return set->second;
  SourceLocation where = entry.value.location();
  if (where.line == 0) where = entry.key.location();
  if (where.line == 0) where = spec.location;
  return where;
}

}  // namespace tandem::passes
