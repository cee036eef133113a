#include "tandem/compiler.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <set>

#include "tandem/suggest.hpp"
#include "yaml_location.hpp"

namespace tandem {
namespace {

/// Input ports are referred to as (block index, port index).
struct PortRef {
  int block = -1;
  int port = -1;
};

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

class Compiler {
  /// A block of the flattened diagram: its spec (full name), the parameters its `$name`
  /// references resolve against, and the subsystems it sits in (for messages).
  struct FlatBlock {
    BlockSpec spec;
    const std::vector<DiagramParameter>* scope;
    std::string trail;
  };

 public:
  Compiler(const DiagramSpec& spec, const BlockRegistry& registry)
      : spec_(spec), registry_(registry) {}

  CompiledDiagram run() {
    out_.spec = spec_;
    out_.step = 1.0 / spec_.rate;
    flatten(spec_, "", &spec_.parameters, "");
    out_.wires = wires_;
    build_blocks();
    connect_wires();
    infer_widths();
    resolve_rates();
    sort();
    lay_out();
    resolve_log();
    return std::move(out_);
  }

 private:
  // --- building ------------------------------------------------------------------------------

  /// `node` with every `$name` replaced by the value of parameter `name` of `scope`.
  static YAML::Node resolve_references(const YAML::Node& node, const SourceLocation& where,
                                       const std::vector<DiagramParameter>& scope, int depth = 0) {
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

  // --- subsystems ----------------------------------------------------------------------------

  /// Where a parameter value was written: the value, else its key, else the block.
  static SourceLocation value_location(const std::string& file, const YAML::const_iterator& it,
                                       const BlockSpec& spec) {
    const SourceLocation& block = spec.location;
    const auto set = spec.overridden.find(it->first.Scalar());
    if (set != spec.overridden.end()) return set->second;
    SourceLocation where = location_of(file, it->second);
    if (where.line == 0) where = location_of(file, it->first);
    if (where.line == 0) where = block;
    return where;
  }

  /// Collects the blocks and wires of `spec` under `prefix` ("" or "role.inner."), replacing
  /// subsystem blocks by their contents and their exposed ports by the inner ports.
  /// `scope` resolves the `$name` references of this level; `trail` names where we came from.
  void flatten(const DiagramSpec& spec, const std::string& prefix,
               const std::vector<DiagramParameter>* scope, const std::string& trail) {
    for (const auto& block : spec.blocks) {
      if (block.subsystem.empty()) {
        flat_.push_back({block, scope, trail});
        flat_.back().spec.name = prefix + block.name;
        continue;
      }
      const DiagramSpec& inner = block.subsystem.front();
      // The parameters passed in are evaluated here, in the including diagram's scope.
      std::vector<DiagramParameter> inner_scope = inner.parameters;
      std::vector<std::string> names;
      for (const auto& parameter : inner.parameters) names.push_back(parameter.name);
      for (auto it = block.parameters.begin(); it != block.parameters.end(); ++it) {
        const std::string key = it->first.Scalar();
        if (key == "type" || key == "file") continue;
        const SourceLocation where = value_location(spec.file, it, block);
        auto target = std::find_if(inner_scope.begin(), inner_scope.end(),
                                   [&](const auto& p) { return p.name == key; });
        if (target == inner_scope.end())
          throw DiagramError(
              block.overridden.count(key) ? where : location_of(spec.file, it->first),
              "subsystem '" + prefix + block.name + "' (" + inner.file + ") has no parameter '" +
                  key + "'" + did_you_mean(key, names));
        target->value = resolve_references(it->second, where, *scope);
        target->location = where;
      }
      scopes_.push_back(std::move(inner_scope));
      flatten(inner, prefix + block.name + ".", &scopes_.back(),
              trail + (trail.empty() ? "" : ", ") + "in subsystem '" + prefix + block.name +
                  "' included at " + block.location.str());
    }
    for (const auto& wire : spec.wires) {
      const auto source =
          resolve_output(spec, prefix, wire.from_block, wire.from_port, wire.location);
      for (const auto& sink :
           resolve_inputs(spec, prefix, wire.to_block, wire.to_port, wire.location))
        wires_.push_back({source.block, source.port, sink.block, sink.port, wire.location,
                          source.where, sink.where});
    }
  }

  static const BlockSpec& local_block(const DiagramSpec& spec, const std::string& prefix,
                                      const std::string& name, const SourceLocation& where) {
    std::vector<std::string> names;
    for (const auto& block : spec.blocks) {
      if (block.name == name) return block;
      names.push_back(block.name);
    }
    throw DiagramError(where, "unknown block '" + prefix + name + "'" + did_you_mean(name, names));
  }

  static const ExposedPortSpec& exposed(const std::vector<ExposedPortSpec>& ports,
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
                                  "; its " + direction +
                                  "s are: " + (list.empty() ? "none" : list));
  }

  /// A port of the flattened diagram, and where it was named (a wire, or the `inputs:` or
  /// `outputs:` entry of the subsystem that exposes it).
  struct Endpoint {
    std::string block, port;
    SourceLocation where;
  };

  /// The flat port an output `name.port` of this level stands for.
  static Endpoint resolve_output(const DiagramSpec& spec, const std::string& prefix,
                                 const std::string& name, const std::string& port,
                                 const SourceLocation& where) {
    const BlockSpec& block = local_block(spec, prefix, name, where);
    if (block.subsystem.empty()) return {prefix + name, port, where};
    const DiagramSpec& inner = block.subsystem.front();
    const ExposedPortSpec& out =
        exposed(inner.outputs, prefix + name, inner, port, "output", where);
    const auto& [inner_block, inner_port] = out.targets.front();
    return resolve_output(inner, prefix + name + ".", inner_block, inner_port, out.location);
  }

  /// The flat ports an input `name.port` of this level feeds.
  static std::vector<Endpoint> resolve_inputs(const DiagramSpec& spec, const std::string& prefix,
                                              const std::string& name, const std::string& port,
                                              const SourceLocation& where) {
    const BlockSpec& block = local_block(spec, prefix, name, where);
    if (block.subsystem.empty()) return {{prefix + name, port, where}};
    const DiagramSpec& inner = block.subsystem.front();
    const ExposedPortSpec& in = exposed(inner.inputs, prefix + name, inner, port, "input", where);
    std::vector<Endpoint> sinks;
    for (const auto& [inner_block, inner_port] : in.targets)
      for (auto& sink :
           resolve_inputs(inner, prefix + name + ".", inner_block, inner_port, in.location))
        sinks.push_back(std::move(sink));
    return sinks;
  }

  // --- building ------------------------------------------------------------------------------

  void build_blocks() {
    for (const auto& flat : flat_) {
      try {
        build_block(flat);
      } catch (const DiagramError& e) {
        if (flat.trail.empty()) throw;
        throw DiagramError(e.where(), e.message() + " (" + flat.trail + ")");
      }
    }
  }

  void build_block(const FlatBlock& flat) {
    const BlockSpec& block_spec = flat.spec;
    const BlockRegistry::Entry* entry = registry_.find(block_spec.type);
    if (entry == nullptr) {
      std::vector<std::string> types{"subsystem"};
      for (const auto& [type, unused] : registry_.entries()) types.push_back(type);
      throw DiagramError(block_spec.type_location, "unknown block type '" + block_spec.type + "'" +
                                                       did_you_mean(block_spec.type, types));
    }
    std::vector<std::string> allowed{"period"};
    for (const auto& parameter : entry->info.parameters) allowed.push_back(parameter.name);

    const std::string& file = block_spec.location.file;
    YAML::Node values(YAML::NodeType::Map);
    std::map<std::string, SourceLocation> locations;
    for (auto it = block_spec.parameters.begin(); it != block_spec.parameters.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (key == "type") continue;
      const SourceLocation where = value_location(file, it, block_spec);
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        const SourceLocation key_location = location_of(file, it->first);
        const bool from_file = key_location.line > 0 && block_spec.overridden.count(key) == 0;
        throw DiagramError(from_file ? key_location : where,
                           "block '" + block_spec.name + "' (" + block_spec.type +
                               ") has no parameter '" + key + "'" + did_you_mean(key, allowed));
      }
      values[key] = resolve_references(it->second, where, *flat.scope);
      locations[key] = where;
    }
    Parameters parameters(block_spec.name, values, locations, block_spec.location);

    CompiledBlock compiled;
    compiled.name = block_spec.name;
    compiled.type = block_spec.type;
    compiled.location = block_spec.location;
    try {
      compiled.block = entry->factory(parameters);
    } catch (const DiagramError&) {
      throw;
    } catch (const std::exception& e) {
      throw DiagramError(block_spec.location,
                         "block '" + block_spec.name + "' (" + block_spec.type + "): " + e.what());
    }
    if (parameters.has("period")) {
      const double period = parameters.number("period");
      if (period <= 0) parameters.fail("period", "must be positive (s)");
      if (compiled.block->continuous_state_size() > 0)
        parameters.fail("period", "a block with continuous states cannot have a period");
      compiled.block->set_sample_time(SampleTime::discrete(period));
      period_locations_[static_cast<int>(out_.blocks.size())] = parameters.location("period");
    }
    out_.blocks.push_back(std::move(compiled));
  }

  int find_block(const std::string& name, const SourceLocation& where) const {
    const int index = out_.find_block(name);
    if (index >= 0) return index;
    std::vector<std::string> names;
    for (const auto& block : out_.blocks) names.push_back(block.name);
    throw DiagramError(where, "unknown block '" + name + "'" + did_you_mean(name, names));
  }

  int find_port(const CompiledBlock& block, const std::vector<PortDeclaration>& ports,
                const std::string& port, const char* direction, const SourceLocation& where) const {
    for (std::size_t i = 0; i < ports.size(); ++i)
      if (ports[i].name == port) return static_cast<int>(i);
    throw DiagramError(where, "block '" + block.name + "' (" + block.type + ") has no " +
                                  direction + " port '" + port + "'" +
                                  did_you_mean(port, names_of(ports)) + "; its " + direction +
                                  "s are: " + port_names(ports));
  }

  void connect_wires() {
    driver_.resize(out_.blocks.size());
    driver_wire_.resize(out_.blocks.size());
    for (std::size_t b = 0; b < out_.blocks.size(); ++b) {
      driver_[b].assign(out_.blocks[b].block->inputs().size(), PortRef{});
      driver_wire_[b].assign(out_.blocks[b].block->inputs().size(), -1);
    }
    for (std::size_t w = 0; w < wires_.size(); ++w) {
      const WireSpec& wire = wires_[w];
      const int from = find_block(wire.from_block, wire.location);
      const int to = find_block(wire.to_block, wire.location);
      const CompiledBlock& source = out_.blocks[from];
      const CompiledBlock& sink = out_.blocks[to];
      const int out_port =
          find_port(source, source.block->outputs(), wire.from_port, "output", wire.from_location);
      const int in_port =
          find_port(sink, sink.block->inputs(), wire.to_port, "input", wire.to_location);
      if (driver_[to][in_port].block >= 0) {
        const WireSpec& first = wires_[driver_wire_[to][in_port]];
        throw DiagramError(wire.location, "input '" + wire.to_block + "." + wire.to_port +
                                              "' is driven twice: by " + first.from_block + "." +
                                              first.from_port + " (line " +
                                              std::to_string(first.location.line) + ") and by " +
                                              wire.from_block + "." + wire.from_port);
      }
      driver_[to][in_port] = {from, out_port};
      driver_wire_[to][in_port] = static_cast<int>(w);
    }
    for (std::size_t b = 0; b < out_.blocks.size(); ++b) {
      const auto& inputs = out_.blocks[b].block->inputs();
      for (std::size_t i = 0; i < inputs.size(); ++i)
        if (driver_[b][i].block < 0)
          throw DiagramError(out_.blocks[b].location, "input '" + out_.blocks[b].name + "." +
                                                          inputs[i].name +
                                                          "' is not driven by any wire");
    }
  }

  // --- widths --------------------------------------------------------------------------------

  void infer_widths() {
    const std::size_t n = out_.blocks.size();
    std::vector<std::vector<int>> in(n), out(n);
    for (std::size_t b = 0; b < n; ++b) {
      for (const auto& port : out_.blocks[b].block->inputs()) in[b].push_back(port.width);
      for (const auto& port : out_.blocks[b].block->outputs()) out[b].push_back(port.width);
    }
    auto check_wire = [&](std::size_t b, std::size_t i) {
      const PortRef d = driver_[b][i];
      int& driven = in[b][i];
      int& driving = out[d.block][d.port];
      if (driving != kInheritedWidth && driven == kInheritedWidth) {
        driven = driving;
        return true;
      }
      if (driving == kInheritedWidth && driven != kInheritedWidth) {
        driving = driven;
        return true;
      }
      if (driving != driven) {
        const WireSpec& wire = wires_[driver_wire_[b][i]];
        throw DiagramError(wire.location, "width mismatch: " + wire.from_block + "." +
                                              wire.from_port + " has " + std::to_string(driving) +
                                              " element(s) but " + wire.to_block + "." +
                                              wire.to_port + " expects " + std::to_string(driven));
      }
      return false;
    };
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t b = 0; b < n; ++b)
        for (std::size_t i = 0; i < in[b].size(); ++i) changed |= check_wire(b, i);
      for (std::size_t b = 0; b < n; ++b) {
        const auto before_in = in[b];
        const auto before_out = out[b];
        if (!out_.blocks[b].block->infer_widths(in[b], out[b])) {
          std::string widths;
          const auto& ports = out_.blocks[b].block->inputs();
          for (std::size_t i = 0; i < ports.size(); ++i)
            widths += (i ? ", " : "") + ports[i].name + "=" +
                      (in[b][i] == kInheritedWidth ? "?" : std::to_string(in[b][i]));
          throw DiagramError(out_.blocks[b].location,
                             "block '" + out_.blocks[b].name + "' (" + out_.blocks[b].type +
                                 ") cannot take the widths of its inputs (" + widths + ")");
        }
        changed |= before_in != in[b] || before_out != out[b];
      }
    }
    for (std::size_t b = 0; b < n; ++b) {
      CompiledBlock& block = out_.blocks[b];
      for (std::size_t o = 0; o < out[b].size(); ++o)
        if (out[b][o] == kInheritedWidth || out[b][o] <= 0)
          throw DiagramError(block.location, "cannot determine the width of output '" + block.name +
                                                 "." + block.block->outputs()[o].name +
                                                 "'; give the block an explicit width");
      block.input_widths = in[b];
      block.output_widths = out[b];
    }
  }

  // --- rates ---------------------------------------------------------------------------------

  std::int64_t ticks_of(std::size_t b, double period) const {
    if (period == 0.0) return 1;
    const double ratio = period / out_.step;
    const double rounded = std::round(ratio);
    if (rounded < 1 || std::abs(ratio - rounded) > 1e-9 * std::max(1.0, ratio)) {
      const auto it = period_locations_.find(static_cast<int>(b));
      const SourceLocation where =
          it != period_locations_.end() ? it->second : out_.blocks[b].location;
      throw DiagramError(
          where, "block '" + out_.blocks[b].name + "': period " + std::to_string(period) +
                     " s is not a multiple of the base step " + std::to_string(out_.step) + " s");
    }
    return static_cast<std::int64_t>(rounded);
  }

  void resolve_rates() {
    const std::size_t n = out_.blocks.size();
    std::vector<bool> known(n, false);
    for (std::size_t b = 0; b < n; ++b) {
      CompiledBlock& block = out_.blocks[b];
      const SampleTime st = block.block->sample_time();
      switch (st.kind) {
        case SampleTime::Kind::kContinuous:
          block.rate = Rate::kContinuous;
          known[b] = true;
          break;
        case SampleTime::Kind::kDiscrete:
          block.rate = Rate::kDiscrete;
          block.period_ticks = ticks_of(b, st.period);
          known[b] = true;
          break;
        case SampleTime::Kind::kConstant:
          block.rate = Rate::kConstant;
          known[b] = true;
          break;
        case SampleTime::Kind::kInherited:
          break;
      }
      if (block.block->continuous_state_size() > 0 && block.rate != Rate::kContinuous)
        throw DiagramError(block.location, "block '" + block.name +
                                               "' has continuous states but is not continuous");
    }
    // Inherited blocks take the combined rate of their drivers: continuous if any driver is,
    // else the gcd of the discrete periods, else constant. Iterate to a fixed point.
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t b = 0; b < n; ++b) {
        if (out_.blocks[b].block->sample_time().kind != SampleTime::Kind::kInherited) continue;
        bool any = false, continuous = false;
        std::int64_t ticks = 0;
        for (const PortRef& d : driver_[b]) {
          if (!known[d.block]) continue;
          any = true;
          const CompiledBlock& driver = out_.blocks[d.block];
          if (driver.rate == Rate::kContinuous) continuous = true;
          if (driver.rate == Rate::kDiscrete) ticks = std::gcd(ticks, driver.period_ticks);
        }
        if (!any) continue;
        const Rate rate = continuous  ? Rate::kContinuous
                          : ticks > 0 ? Rate::kDiscrete
                                      : Rate::kConstant;
        const std::int64_t period = rate == Rate::kDiscrete ? ticks : 1;
        CompiledBlock& block = out_.blocks[b];
        if (!known[b] || block.rate != rate || block.period_ticks != period) {
          block.rate = rate;
          block.period_ticks = period;
          known[b] = true;
          changed = true;
        }
      }
    }
    for (std::size_t b = 0; b < n; ++b)
      if (!known[b]) {
        out_.blocks[b].rate = Rate::kDiscrete;  // nothing drives it: run at the base rate
        out_.blocks[b].period_ticks = 1;
      }
  }

  // --- sorting -------------------------------------------------------------------------------

  void sort() {
    const std::size_t n = out_.blocks.size();
    std::vector<std::vector<int>> readers(n);
    std::vector<int> pending(n, 0);
    for (std::size_t b = 0; b < n; ++b) {
      const auto& inputs = out_.blocks[b].block->inputs();
      for (std::size_t i = 0; i < inputs.size(); ++i) {
        if (!inputs[i].direct_feedthrough) continue;
        readers[driver_[b][i].block].push_back(static_cast<int>(b));
        ++pending[b];
      }
    }
    std::set<int> ready;
    for (std::size_t b = 0; b < n; ++b)
      if (pending[b] == 0) ready.insert(static_cast<int>(b));
    while (!ready.empty()) {
      const int b = *ready.begin();
      ready.erase(ready.begin());
      out_.order.push_back(b);
      for (int reader : readers[b])
        if (--pending[reader] == 0) ready.insert(reader);
    }
    if (out_.order.size() == n) return;
    report_loop(pending);
  }

  [[noreturn]] void report_loop(const std::vector<int>& pending) const {
    // Walk backwards along unsatisfied feed-through inputs until a block repeats.
    int b = 0;
    while (pending[b] == 0) ++b;
    std::vector<int> path;
    std::vector<int> seen(pending.size(), -1);
    while (seen[b] < 0) {
      seen[b] = static_cast<int>(path.size());
      path.push_back(b);
      const auto& inputs = out_.blocks[b].block->inputs();
      for (std::size_t i = 0; i < inputs.size(); ++i) {
        const int d = driver_[b][i].block;
        if (inputs[i].direct_feedthrough && pending[d] > 0) {
          b = d;
          break;
        }
      }
    }
    std::vector<int> cycle(path.begin() + seen[b], path.end());
    std::reverse(cycle.begin(), cycle.end());
    // Start at the block declared first, so the message reads in file order.
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    std::string chain;
    for (int c : cycle) chain += out_.blocks[c].name + " -> ";
    chain += out_.blocks[cycle.front()].name;
    throw DiagramError(out_.blocks[cycle.front()].location,
                       "algebraic loop: " + chain +
                           " (each feeds its input straight through to its output; break the "
                           "loop with a block that has state, such as unit_delay or integrator)");
  }

  // --- layout --------------------------------------------------------------------------------

  void lay_out() {
    for (auto& block : out_.blocks) {
      for (int width : block.output_widths) {
        block.output_offsets.push_back(out_.signal_size);
        out_.signal_size += width;
      }
      block.state_offset = out_.state_size;
      out_.state_size += block.block->continuous_state_size();
      block.discrete_offset = out_.discrete_state_size;
      out_.discrete_state_size += block.block->discrete_state_size();
    }
    for (std::size_t b = 0; b < out_.blocks.size(); ++b)
      for (const PortRef& d : driver_[b])
        out_.blocks[b].input_offsets.push_back(out_.blocks[d.block].output_offsets[d.port]);
  }

  /// The flat (block, port) of a logged `a.b.port`: `a.b` may go down through subsystems and
  /// end at a block inside one or at a subsystem, whose exposed output `port` is then meant.
  Endpoint resolve_signal(const LogSignalSpec& signal) const {
    const DiagramSpec* level = &spec_;
    std::string prefix, rest = signal.block;
    for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
      const BlockSpec& block = local_block(*level, prefix, rest.substr(0, dot), signal.location);
      if (block.subsystem.empty()) break;
      prefix += block.name + ".";
      level = &block.subsystem.front();
      rest = rest.substr(dot + 1);
    }
    return resolve_output(*level, prefix, rest, signal.port, signal.location);
  }

  void resolve_log() {
    for (const auto& signal : spec_.log.signals) {
      const Endpoint flat = resolve_signal(signal);
      const std::string& flat_block = flat.block;
      const std::string& flat_port = flat.port;
      const int b = find_block(flat_block, signal.location);
      const CompiledBlock& block = out_.blocks[b];
      const int port =
          find_port(block, block.block->outputs(), flat_port, "output", signal.location);
      out_.logged.push_back({signal.block + "." + signal.port, block.output_offsets[port],
                             block.output_widths[port]});
    }
  }

  const DiagramSpec& spec_;
  const BlockRegistry& registry_;
  std::vector<FlatBlock> flat_;
  std::vector<WireSpec> wires_;
  std::deque<std::vector<DiagramParameter>> scopes_;  ///< parameters of each subsystem instance
  CompiledDiagram out_;
  std::vector<std::vector<PortRef>> driver_;
  std::vector<std::vector<int>> driver_wire_;
  std::map<int, SourceLocation> period_locations_;
};

}  // namespace

int CompiledDiagram::find_block(const std::string& name) const {
  for (std::size_t b = 0; b < blocks.size(); ++b)
    if (blocks[b].name == name) return static_cast<int>(b);
  return -1;
}

std::string CompiledDiagram::signal_name(int offset) const {
  for (const auto& block : blocks)
    for (std::size_t o = 0; o < block.output_offsets.size(); ++o) {
      const int begin = block.output_offsets[o];
      const int width = block.output_widths[o];
      if (offset >= begin && offset < begin + width) {
        std::string name = block.name + "." + block.block->outputs()[o].name;
        if (width > 1) name += "[" + std::to_string(offset - begin) + "]";
        return name;
      }
    }
  return "?";
}

CompiledDiagram compile(const DiagramSpec& spec, BlockRegistry& registry) {
  load_plugins(spec, registry);
  return Compiler(spec, registry).run();
}

}  // namespace tandem
