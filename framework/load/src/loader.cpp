#include "tandem/embed/loader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "tandem/embed/diagram_settings.hpp"
#include "tandem/phase_clock.hpp"
#include "tandem/suggest.hpp"
#include "yaml_document.hpp"

namespace tandem {
namespace {

const std::vector<std::string> kTopLevelKeys = {
    "name", "rate",    "duration", "solver",  "parameters", "blocks", "wires",
    "log",  "metrics", "extends",  "plugins", "inputs",     "outputs"};
/// What a diagram that `extends:` another may say besides.
const std::vector<std::string> kExtensionKeys = {"name",  "duration", "solver",       "parameters",
                                                 "log",   "metrics",  "extends",      "blocks",
                                                 "wires", "remove",   "replace_wires"};
/// The sections that change the blocks and wires of an extended diagram, and only that.
const std::vector<std::string> kChangeKeys = {"remove", "replace_wires"};
/// The value of `key` in map `node`, or a null value.
const Value& at(const Value& node, std::string_view key) {
  static const Value null;
  const Value* value = node.find(key);
  return value ? *value : null;
}

/// Whether map `node` has `key`.
bool has(const Value& node, std::string_view key) { return node.find(key) != nullptr; }

bool is_identifier(const std::string& s) {
  if (s.empty()) return false;
  for (char ch : s)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
  return !std::isdigit(static_cast<unsigned char>(s[0]));
}

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return {};
  const auto end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

/// Where a file is included from: the including file's source and the `file:` value.
struct Inclusion {
  std::shared_ptr<const ValueSource> from;
  int line = 0, column = 0;
};

DiagramSpec load_chain(const std::string& path, const std::vector<std::string>& chain,
                       PhaseClock* clock = nullptr, const Inclusion& inclusion = {});

/// Where `value` was written, or `file` if it has no place of its own.
SourceLocation where_of(const Value& value, const std::string& file) {
  SourceLocation where = value.location();
  if (where.file.empty()) where.file = file;
  return where;
}

/// Reads a diagram section by section; each reader knows the file name for locations.
class Reader {
 public:
  /// `file` names the diagram in messages; relative paths are taken from `folder` ("" for the
  /// working directory).
  Reader(std::string file, std::vector<std::string> chain, std::string folder)
      : file_(std::move(file)), chain_(std::move(chain)), folder_(std::move(folder)) {}

  DiagramSpec read(const Value& root) {
    if (!root.is_map()) fail(root, "a diagram must be a map with a 'blocks:' section");
    const bool extension = root.find("extends") != nullptr;
    const auto& allowed = extension ? kExtensionKeys : kTopLevelKeys;
    for (const auto& entry : root.entries()) {
      const std::string& key = entry.key.text();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      collect([&] {
        if (extension &&
            std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), key) != kTopLevelKeys.end())
          fail(entry.key, "a diagram that extends another cannot have '" + key +
                              "'; it may set only name, duration, solver, parameters, log and "
                              "metrics, and change the blocks and wires with blocks, wires, "
                              "remove and replace_wires");
        if (std::find(kChangeKeys.begin(), kChangeKeys.end(), key) != kChangeKeys.end())
          fail(entry.key,
               "'" + key + "' changes the diagram another one extends: it needs 'extends:'");
        fail(entry.key, "unknown section '" + key + "'" + did_you_mean(key, kTopLevelKeys));
      });
    }
    if (extension) {
      DiagramSpec spec;
      collect([&] { spec = read_extension(root); });
      throw_collected();
      return spec;
    }
    DiagramSpec spec;
    spec.file = file_;
    // Each section is read on its own, so that the mistakes of several are reported together.
    collect([&] { spec.name = has(root, "name") ? diagram_name(at(root, "name")) : "diagram"; });
    collect([&] {
      if (!has(root, "rate")) return;
      spec.rate = setting(at(root, "rate"), "rate");
      const double step = 1.0 / spec.rate;
      if (!std::isfinite(step)) fail(at(root, "rate"), "rate must be a positive number of Hz");
    });
    collect([&] {
      if (!has(root, "duration")) return;
      spec.duration = setting(at(root, "duration"), "duration");
      spec.duration_location = located(at(root, "duration"));
    });
    collect([&] {
      if (has(root, "solver")) spec.solver = read_solver(at(root, "solver"));
    });
    collect([&] {
      if (has(root, "parameters")) spec.parameters = read_parameters(at(root, "parameters"));
    });
    collect([&] {
      if (!has(root, "blocks")) fail(root, "the diagram has no 'blocks:' section");
      spec.blocks = read_blocks(at(root, "blocks"));
      spec.block_index.reserve(spec.blocks.size());
      for (std::size_t b = 0; b < spec.blocks.size(); ++b)
        spec.block_index.emplace(spec.blocks[b].name, b);
    });
    collect([&] {
      if (has(root, "wires")) spec.wires = read_wires(at(root, "wires"));
    });
    collect([&] {
      if (has(root, "log")) spec.log = read_log(at(root, "log"));
    });
    collect([&] {
      if (has(root, "metrics")) spec.metrics = read_metrics(at(root, "metrics"));
    });
    collect([&] {
      if (has(root, "plugins")) spec.plugins = read_plugins(at(root, "plugins"));
    });
    collect([&] {
      if (has(root, "inputs")) spec.inputs = read_exposed(at(root, "inputs"), "inputs", true);
    });
    collect([&] {
      if (has(root, "outputs")) spec.outputs = read_exposed(at(root, "outputs"), "outputs", false);
    });
    throw_collected();
    return spec;
  }

 private:
  /// How deep subsystems and extends: chains may nest: the loader and the compiler's passes
  /// recurse once per level, so the input must not set the depth without a bound.
  static constexpr std::size_t kMaxNesting = 32;

  /// Refuses a file that would be the (kMaxNesting + 1)-th level, located at what includes it.
  void check_nesting(const Value& node, const std::string& what) const {
    if (chain_.size() < kMaxNesting) return;
    fail(node, what + " nest more than " + std::to_string(kMaxNesting) + " files deep (from " +
                   chain_.front() + ")");
  }

  /// A diagram that takes another's blocks and wires and overrides some of its settings.
  DiagramSpec read_extension(const Value& root) {
    const std::string base = scalar(at(root, "extends"), "extends");
    const std::filesystem::path base_path =
        std::filesystem::path(folder_) / std::filesystem::path(base);
    const std::string base_file = base_path.lexically_normal().string();
    for (const auto& seen : chain_)
      if (seen == base_file) {
        std::string cycle;
        for (const auto& link : chain_) cycle += link + " -> ";
        fail(at(root, "extends"), "diagrams extend each other in a cycle: " + cycle + base_file);
      }
    check_nesting(at(root, "extends"), "extends: chains");
    // The overload that does not throw: a path the system cannot look up (a name longer than
    // NAME_MAX, say) threw std::filesystem::filesystem_error past every handler (fuzzing).
    std::error_code error;
    if (!std::filesystem::exists(base_path, error))
      fail(at(root, "extends"), "cannot open the extended diagram '" + base_file + "'" +
                                    (error ? ": " + error.message() : ""));
    DiagramSpec spec = load_chain(base_file, chain_);
    if (has(root, "name")) spec.name = diagram_name(at(root, "name"));
    if (has(root, "duration")) {
      spec.duration = setting(at(root, "duration"), "duration");
      spec.duration_location = located(at(root, "duration"));
    }
    if (has(root, "solver")) spec.solver = read_solver(at(root, "solver"));
    if (has(root, "parameters")) {
      for (const auto& parameter : read_parameters(at(root, "parameters"))) {
        auto it = std::find_if(spec.parameters.begin(), spec.parameters.end(),
                               [&](const auto& p) { return p.name == parameter.name; });
        if (it == spec.parameters.end()) {
          std::vector<std::string> names;
          for (const auto& p : spec.parameters) names.push_back(p.name);
          throw DiagramError(parameter.location, "the extended diagram has no parameter '" +
                                                     parameter.name + "'" +
                                                     did_you_mean(parameter.name, names));
        }
        *it = parameter;
      }
    }
    // The wiring changed in this order: what is removed goes first (so that a block can be
    // put back with another type, an input wired anew), then blocks, replaced and added wires.
    collect([&] {
      if (has(root, "remove")) remove_from(spec, at(root, "remove"), base_file);
    });
    collect([&] {
      if (has(root, "blocks")) change_blocks(spec, at(root, "blocks"), base_file);
    });
    collect([&] {
      if (has(root, "replace_wires")) replace_wires(spec, at(root, "replace_wires"), base_file);
    });
    collect([&] {
      if (has(root, "wires")) add_wires(spec, at(root, "wires"));
    });
    // After `remove:`, which drops only the base's signals and metrics of what it removes:
    // the variant's own must name what is there.
    if (has(root, "log")) spec.log = read_log(at(root, "log"));
    if (has(root, "metrics"))
      for (auto& metric : read_metrics(at(root, "metrics")))
        spec.metrics.push_back(std::move(metric));
    spec.block_index.clear();
    for (std::size_t b = 0; b < spec.blocks.size(); ++b)
      spec.block_index.emplace(spec.blocks[b].name, b);
    return spec;
  }

  /// A wire as `from.port -> to.port`, the form messages quote.
  static std::string wire_text(const WireSpec& wire) {
    return wire.from_block + "." + wire.from_port + " -> " + wire.to_block + "." + wire.to_port;
  }

  /// How many of a section's mistakes get a "did you mean", which compares with every name of
  /// the base: a few are helped, and a hostile list of 10^5 of them stays linear.
  static constexpr int kSuggestions = 20;

  /// `remove:` of an extension: blocks (with every wire, logged signal and metric that names
  /// them) and wires of the extended diagram `base`, each of which must be there. One pass
  /// over the base's wires and blocks, whatever the length of the list.
  void remove_from(DiagramSpec& spec, const Value& node, const std::string& base) const {
    if (!node.is_list())
      fail(node,
           "'remove' must be a list of block names and wires (\"block.port -> "
           "block.port\")");
    std::unordered_set<std::string> blocks, wires;  // of the base
    for (const auto& block : spec.blocks) blocks.insert(block.name);
    for (const auto& wire : spec.wires) wires.insert(wire_text(wire));
    std::unordered_set<std::string> gone_blocks, gone_wires;  // what the list removes
    int suggested = 0;
    auto suggestion = [&](const std::string& text, bool wire) {
      if (++suggested > kSuggestions) return std::string();
      std::vector<std::string> names;
      if (wire)
        for (const auto& w : spec.wires) names.push_back(wire_text(w));
      else
        for (const auto& b : spec.blocks) names.push_back(b.name);
      return did_you_mean(text, names);
    };
    for (const auto& entry : node.elements())
      collect([&] {
        const std::string text = scalar(entry, "remove entry");
        if (text.find("->") != std::string::npos) {
          const std::string written = wire_text(read_wire(entry));
          if (wires.count(written) == 0)
            fail(entry, "the extended diagram " + base + " has no wire '" + written + "'" +
                            suggestion(written, true));
          if (!gone_wires.insert(written).second)
            fail(entry, "wire '" + written + "' is removed twice");
          return;
        }
        if (blocks.count(text) == 0) {
          // `pick.u1`, `role.sharing`: a port or a block inside a subsystem, neither of which
          // can go on its own.
          const std::string head = text.substr(0, text.find('.'));
          if (head != text && blocks.count(head) > 0)
            fail(entry, "'" + text + "' is not a block of the extended diagram " + base +
                            ": 'remove:' takes its blocks ('" + head +
                            "') and its wires (\"a.y -> b.u\")");
          fail(entry, "the extended diagram " + base + " has no block '" + text + "'" +
                          suggestion(text, false));
        }
        if (!gone_blocks.insert(text).second) fail(entry, "block '" + text + "' is removed twice");
      });
    if (gone_blocks.empty() && gone_wires.empty()) return;
    auto gone = [&](const std::string& block) { return gone_blocks.count(block) > 0; };
    // A signal path `role.sharing` is gone with `role`.
    auto gone_path = [&](const std::string& path) {
      return gone(path) || gone(path.substr(0, path.find('.')));
    };
    auto& all = spec.blocks;
    all.erase(
        std::remove_if(all.begin(), all.end(), [&](const BlockSpec& b) { return gone(b.name); }),
        all.end());
    spec.wires.erase(std::remove_if(spec.wires.begin(), spec.wires.end(),
                                    [&](const WireSpec& w) {
                                      return gone(w.from_block) || gone(w.to_block) ||
                                             gone_wires.count(wire_text(w)) > 0;
                                    }),
                     spec.wires.end());
    auto& signals = spec.log.signals;
    signals.erase(std::remove_if(signals.begin(), signals.end(),
                                 [&](const LogSignalSpec& s) { return gone_path(s.block); }),
                  signals.end());
    spec.metrics.erase(std::remove_if(spec.metrics.begin(), spec.metrics.end(),
                                      [&](const MetricSpec& m) { return gone_path(m.block); }),
                       spec.metrics.end());
  }

  /// `blocks:` of an extension: a name the extended diagram `base` has sets that block's
  /// parameters (as --set does, its type and subsystem file stay); any other name is a new
  /// block, written as in any diagram.
  void change_blocks(DiagramSpec& spec, const Value& node, const std::string& base) const {
    if (!node.is_map()) fail(node, "'blocks' must be a map of block names to {type: ...}");
    std::unordered_map<std::string, std::size_t> index;  // of the blocks as they are now
    std::unordered_set<std::string> names;
    for (std::size_t b = 0; b < spec.blocks.size(); ++b) {
      index.emplace(spec.blocks[b].name, b);
      names.insert(spec.blocks[b].name);
    }
    const std::size_t inherited = spec.blocks.size();
    int suggested = 0;
    for (const auto& entry : node.entries())
      collect([&] {
        const std::string& name = entry.key.text();
        const auto found = index.find(name);
        const Value& body = entry.value;
        if (found == index.end() || found->second >= inherited) {
          if (body.is_map() && !has(body, "type")) {
            std::vector<std::string> known;
            if (++suggested <= kSuggestions)
              for (std::size_t b = 0; b < inherited; ++b) known.push_back(spec.blocks[b].name);
            fail(entry.key, "the extended diagram " + base + " has no block '" + name +
                                "' to change" + did_you_mean(name, known) +
                                "; a new block needs a 'type:'");
          }
          spec.blocks.push_back(read_block(entry, names));
          index.emplace(name, spec.blocks.size() - 1);
          return;
        }
        BlockSpec& block = spec.blocks[found->second];
        if (!body.is_map())
          fail(body.is_null() ? entry.key : body,
               "block '" + name + "' of " + base +
                   " is changed by a map of its parameters ({k: 2}), got " +
                   (body.is_null() ? std::string("nothing") : "'" + body.flow_text() + "'"));
        const std::string again =
            "; to put another block in its place, remove it first (remove: [" + name +
            "]) and add it anew";
        if (has(body, "type") && at(body, "type").text() != block.type)
          fail(at(body, "type"), "block '" + name + "' of " + base + " is a '" + block.type +
                                     "': an entry of 'blocks:' with its name sets its "
                                     "parameters, not its type" +
                                     again);
        if (has(body, "file") && !block.subsystem.empty())
          fail(at(body, "file"),
               "the file of subsystem '" + name + "' of " + base + " cannot be changed" + again);
        for (const auto& parameter : body.entries())
          if (parameter.key.text() != "type") block.parameters.set(parameter.key, parameter.value);
      });
  }

  /// The inherited wires (not written in this file) into each input `block.port`, by index.
  std::unordered_map<std::string, std::vector<std::size_t>> inherited_inputs(
      const DiagramSpec& spec) const {
    std::unordered_map<std::string, std::vector<std::size_t>> inputs;
    for (std::size_t w = 0; w < spec.wires.size(); ++w)
      if (spec.wires[w].location.file != file_)
        inputs[spec.wires[w].to_block + "." + spec.wires[w].to_port].push_back(w);
    return inputs;
  }

  /// `replace_wires:` of an extension: each wire takes the place of the wires of the extended
  /// diagram `base` into its input, of which there must be one.
  void replace_wires(DiagramSpec& spec, const Value& node, const std::string& base) const {
    if (!node.is_list())
      fail(node, "'replace_wires' must be a list of \"block.port -> block.port\"");
    const auto inputs = inherited_inputs(spec);
    std::vector<bool> dropped(spec.wires.size(), false);
    std::unordered_set<std::string> replaced;
    for (const auto& entry : node.elements())
      collect([&] {
        const WireSpec wire = read_wire(entry);
        const std::string input = wire.to_block + "." + wire.to_port;
        const auto found = inputs.find(input);
        if (found == inputs.end())
          fail(entry, "wire '" + wire_text(wire) +
                          "' replaces nothing: no wire of the extended diagram " + base +
                          " drives '" + input + "'; add it under 'wires:'");
        if (!replaced.insert(input).second) fail(entry, "input '" + input + "' is replaced twice");
        // In the place of the first, so that the order of the wires stays the base's.
        spec.wires[found->second.front()] = wire;
        for (std::size_t i = 1; i < found->second.size(); ++i) dropped[found->second[i]] = true;
      });
    std::size_t kept = 0;
    for (std::size_t w = 0; w < spec.wires.size(); ++w) {
      if (dropped[w]) continue;
      if (kept != w) spec.wires[kept] = std::move(spec.wires[w]);  // not onto itself
      ++kept;
    }
    spec.wires.resize(kept);
  }

  /// `wires:` of an extension, added to those of the extended diagram: a wire into an input
  /// that one of those drives is the "driven twice" error, which says how to replace it.
  void add_wires(DiagramSpec& spec, const Value& node) const {
    const std::vector<WireSpec> added = read_wires(node);
    const auto inputs = inherited_inputs(spec);
    for (const auto& wire : added) {
      const auto found = inputs.find(wire.to_block + "." + wire.to_port);
      if (found != inputs.end()) {
        const WireSpec& old = spec.wires[found->second.front()];
        collect([&] {
          throw DiagramError(wire.location,
                             "input '" + wire.to_block + "." + wire.to_port +
                                 "' is driven twice: by " + old.from_block + "." + old.from_port +
                                 " (" + old.location.str() + ") and by " + wire.from_block + "." +
                                 wire.from_port +
                                 "; to replace the extended diagram's wire, list this one under "
                                 "'replace_wires:' (or remove the old one: remove: ['" +
                                 wire_text(old) + "'])");
        });
      }
      spec.wires.push_back(wire);
    }
  }

  /// Runs `read`, keeping a DiagramError it throws for throw_collected().
  template <class Read>
  void collect(Read read) const {
    try {
      read();
    } catch (const DiagramError& e) {
      errors_.push_back(e);
    }
  }

  /// Throws every error collected so far, sorted by location, as one DiagramError.
  void throw_collected() const {
    if (!errors_.empty()) throw DiagramError(errors_);
  }

  [[noreturn]] void fail(const Value& node, const std::string& message) const {
    throw DiagramError(located(node), message);
  }

  /// Where `node` was written; a value without a place of its own (built in code) is placed
  /// at the diagram's source.
  SourceLocation located(const Value& node) const {
    SourceLocation where = node.location();
    if (where.file.empty()) where.file = file_;
    return where;
  }

  /// The diagram's `name:`, which names the default log and summary (NAME.csv) in the
  /// working folder: a plain file name, so that no run writes elsewhere.
  std::string diagram_name(const Value& node) const {
    const std::string name = scalar(node, "name");
    const bool control = std::any_of(name.begin(), name.end(), [](char c) {
      return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (name.empty() || name == "." || name == ".." || control ||
        name.find_first_of("/\\") != std::string::npos)
      fail(node,
           "the diagram's name must be a plain file name (it names the default log, "
           "NAME.csv, in the working folder): no '/' or '\\', no control characters, "
           "not empty, '.' or '..'");
    return name;
  }

  std::string scalar(const Value& node, const std::string& what) const {
    if (!node.is_scalar()) fail(node, "'" + what + "' must be a single value");
    return node.text();
  }

  double number(const Value& node, const std::string& what) const {
    std::string ignored;
    const auto value = node.is_bool() ? std::nullopt : scalar_value(node, ignored);
    if (!value) fail(node, "'" + what + "' must be a number");
    return *value;
  }

  /// A top-level setting (rate, duration), checked against diagram_declaration().
  double setting(const Value& node, const std::string& name) const {
    const ParameterDeclaration* declared = diagram_declaration().find(name);
    const std::string error = declared->check(node);
    if (!error.empty()) fail(node, "'" + name + "': " + error);
    return number(node, name);
  }

  SolverSpec read_solver(const Value& node) const {
    if (!node.is_map()) fail(node, "'solver' must be a map such as {method: cvode-bdf}");
    SolverSpec solver;
    solver.location = located(node);
    apply_solver_settings(solver, node, file_);
    return solver;
  }

  std::vector<DiagramParameter> read_parameters(const Value& node) const {
    if (!node.is_map()) fail(node, "'parameters' must be a map of names to values");
    std::vector<DiagramParameter> parameters;
    for (const auto& entry : node.entries()) {
      const std::string& name = entry.key.text();
      if (!is_identifier(name))
        fail(entry.key, "parameter name '" + name + "' is not an identifier");
      parameters.push_back({name, entry.value, located(entry.key)});
    }
    return parameters;
  }

  std::vector<BlockSpec> read_blocks(const Value& node) const {
    if (!node.is_map()) fail(node, "'blocks' must be a map of block names to {type: ...}");
    std::vector<BlockSpec> blocks;
    blocks.reserve(node.size());
    std::unordered_set<std::string> names;
    names.reserve(node.size());
    for (const auto& entry : node.entries()) {
      collect([&] { blocks.push_back(read_block(entry, names)); });
    }
    return blocks;
  }

  BlockSpec read_block(const Value::Entry& entry, std::unordered_set<std::string>& names) const {
    {
      BlockSpec block;
      block.name = entry.key.text();
      block.location = located(entry.key);
      if (!is_identifier(block.name))
        fail(entry.key, "block name '" + block.name +
                            "' must be an identifier (letters, digits, underscores)");
      if (!names.insert(block.name).second)
        fail(entry.key, "block '" + block.name + "' is defined twice");
      const Value& body = entry.value;
      if (!body.is_map() || !has(body, "type"))
        fail(body.is_null() ? entry.key : body, "block '" + block.name + "' needs a 'type:'");
      const Value& type = at(body, "type");
      block.type = scalar(type, "type");
      block.type_location = located(type);
      block.parameters = body;  // keeps source marks; `type` is skipped by the compiler
      if (block.type == "subsystem") block.subsystem.push_back(read_subsystem(block, body));
      return block;
    }
  }

  std::vector<PluginSpec> read_plugins(const Value& node) const {
    if (!node.is_list()) fail(node, "'plugins' must be a list of shared-library paths");
    std::vector<PluginSpec> plugins;
    for (const auto& entry : node.elements())
      plugins.push_back({scalar(entry, "plugin"), located(entry), folder_});
    return plugins;
  }

  /// `inputs:` (name -> "block.port" or a list of them) or `outputs:` (name -> "block.port").
  std::vector<ExposedPortSpec> read_exposed(const Value& node, const std::string& section,
                                            bool many) const {
    if (!node.is_map())
      fail(node, "'" + section + "' must be a map of port names to \"block.port\"" +
                     (many ? " (or lists of them)" : ""));
    std::vector<ExposedPortSpec> ports;
    for (const auto& entry : node.entries()) {
      ExposedPortSpec port;
      port.name = entry.key.text();
      port.location = located(entry.key);
      if (!is_identifier(port.name))
        fail(entry.key, "port name '" + port.name + "' is not an identifier");
      const Value& value = entry.value;
      std::vector<Value> targets;
      if (value.is_list() && many) {
        targets = value.elements();
      } else {
        targets.push_back(value);
      }
      for (const auto& target : targets) {
        const std::string text = scalar(target, section + " entry");
        const auto dot = text.find('.');
        if (dot == std::string::npos || dot == 0 || dot + 1 == text.size())
          fail(target, "expected \"block.port\", got '" + text + "'");
        port.targets.emplace_back(text.substr(0, dot), text.substr(dot + 1));
      }
      ports.push_back(std::move(port));
    }
    return ports;
  }

  /// The diagram a `type: subsystem` block includes, relative to this file.
  DiagramSpec read_subsystem(const BlockSpec& block, const Value& body) const {
    if (!has(body, "file"))
      fail(body, "subsystem '" + block.name + "' needs 'file:', the diagram it includes");
    const std::string file = scalar(at(body, "file"), "file");
    const std::filesystem::path path =
        (std::filesystem::path(folder_) / std::filesystem::path(file)).lexically_normal();
    const std::string inner = path.string();
    for (const auto& seen : chain_)
      if (seen == inner) {
        std::string cycle;
        for (const auto& link : chain_) cycle += link + " -> ";
        fail(at(body, "file"), "subsystems include each other in a cycle: " + cycle + inner);
      }
    check_nesting(at(body, "file"), "subsystems");
    std::error_code error;  // not the throwing overload: see read_extension()
    if (!std::filesystem::exists(path, error)) {
      // The diagrams beside the one named, for "did you mean".
      std::vector<std::string> beside;
      std::error_code ignored;
      const std::filesystem::path folder = path.parent_path().empty() ? "." : path.parent_path();
      for (const auto& entry : std::filesystem::directory_iterator(folder, ignored)) {
        const std::string extension = entry.path().extension().string();
        if (extension == ".yaml" || extension == ".yml")
          beside.push_back(entry.path().filename().string());
      }
      std::sort(beside.begin(), beside.end());
      fail(at(body, "file"), "cannot open the subsystem's diagram '" + file + "' (tried " + inner +
                                 ")" + (error ? ": " + error.message() : "") +
                                 did_you_mean(path.filename().string(), beside));
    }
    const Value& file_value = at(body, "file");
    return load_chain(
        inner, chain_, nullptr,
        {file_value.source(), file_value.location().line, file_value.location().column});
  }

  WireSpec read_wire(const Value& node) const {
    const std::string text = scalar(node, "wire");
    const auto arrow = text.find("->");
    const std::string usage = "a wire is written \"block.port -> block.port\", got '" + text + "'";
    if (arrow == std::string::npos) fail(node, usage);
    const std::string from = trim(text.substr(0, arrow));
    const std::string to = trim(text.substr(arrow + 2));
    const auto from_dot = from.find('.');
    const auto to_dot = to.find('.');
    if (from_dot == std::string::npos || to_dot == std::string::npos) fail(node, usage);
    const SourceLocation where = located(node);
    WireSpec wire{from.substr(0, from_dot),
                  from.substr(from_dot + 1),
                  to.substr(0, to_dot),
                  to.substr(to_dot + 1),
                  where,
                  where,
                  where};
    if (wire.from_block.empty() || wire.from_port.empty() || wire.to_block.empty() ||
        wire.to_port.empty())
      fail(node, usage);
    return wire;
  }

  std::vector<WireSpec> read_wires(const Value& node) const {
    if (!node.is_list()) fail(node, "'wires' must be a list of \"block.port -> block.port\"");
    std::vector<WireSpec> wires;
    wires.reserve(node.size());
    for (const auto& entry : node.elements()) collect([&] { wires.push_back(read_wire(entry)); });
    return wires;
  }

 public:
  /// The metrics section on its own (a sweep file's).
  std::vector<MetricSpec> read_metrics_public(const Value& node) const {
    return read_metrics(node);
  }

 private:
  /// `metrics:` NAME: {of: block.port[i], kind: KIND, options...}; each entry on its own, so
  /// that every bad one is reported.
  std::vector<MetricSpec> read_metrics(const Value& node) const {
    if (!node.is_map())
      fail(node, "'metrics' must be a map of names to {of: block.port, kind: ...}");
    std::vector<MetricSpec> metrics;
    std::vector<DiagramError> errors;
    for (const auto& entry : node.entries()) {
      try {
        metrics.push_back(read_metric(entry));
      } catch (const DiagramError& e) {
        errors.push_back(e);
      }
    }
    if (!errors.empty()) throw DiagramError(errors);
    return metrics;
  }

  MetricSpec read_metric(const Value::Entry& entry) const {
    MetricSpec metric;
    metric.name = entry.key.text();
    metric.location = located(entry.key);
    if (!is_identifier(metric.name))
      fail(entry.key, "metric name '" + metric.name + "' is not an identifier");
    const Value& body = entry.value;
    if (!body.is_map() || !has(body, "of"))
      fail(body.is_map() ? body : entry.key,
           "metric '" + metric.name + "' needs 'of:', the signal it measures (block.port)");
    const std::string of = scalar(at(body, "of"), "of");
    metric.of_location = located(at(body, "of"));
    std::string signal = of;
    // `x.y[1]`: element 1 of output y of block x.
    if (const auto open = of.find('['); open != std::string::npos) {
      const auto close = of.find(']', open);
      const std::string index =
          of.substr(open + 1, close == std::string::npos ? 0 : close - open - 1);
      if (close != of.size() - 1 || index.empty() ||
          index.find_first_not_of("0123456789") != std::string::npos)
        fail(at(body, "of"),
             "a measured signal is written block.port or block.port[i], got '" + of + "'");
      const auto parsed =
          std::from_chars(index.data(), index.data() + index.size(), metric.element);
      if (parsed.ec != std::errc())
        fail(at(body, "of"),
             "element " + index + " of '" + signal.substr(0, open) + "' is too large");
      signal = of.substr(0, open);
    }
    const auto dot = signal.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == signal.size())
      fail(at(body, "of"),
           "a measured signal is written block.port or block.port[i], got '" + of + "'");
    metric.block = signal.substr(0, dot);
    metric.port = signal.substr(dot + 1);
    Value::Map options;
    for (const auto& option : body.entries()) {
      const std::string& key = option.key.text();
      if (key == "of") continue;
      if (key == "element" || key == "report_as")
        fail(option.key, "metric '" + metric.name + "': '" + key +
                             "' is set by the metrics section itself (write of: block.port[i])");
      options.push_back(option);  // the key keeps its location
    }
    if (!has(body, "kind")) fail(entry.key, "metric '" + metric.name + "' needs 'kind:'");
    metric.options = options;
    return metric;
  }

  LogSpec read_log(const Value& node) const {
    if (!node.is_map()) fail(node, "'log' must be a map {file: out.csv, signals: [block.port]}");
    LogSpec log;
    log.location = located(node);
    for (const auto& entry : node.entries()) {
      const std::string& key = entry.key.text();
      if (key != "file" && key != "signals")
        fail(entry.key,
             "unknown log setting '" + key + "'" + did_you_mean(key, {"file", "signals"}));
    }
    if (has(node, "file")) log.file = scalar(at(node, "file"), "file");
    if (has(node, "signals")) {
      if (!at(node, "signals").is_list()) fail(at(node, "signals"), "'signals' must be a list");
      for (const auto& entry : at(node, "signals").elements()) {
        const std::string text = scalar(entry, "signal");
        const auto dot = text.rfind('.');  // blocks in subsystems have dotted names
        if (dot == std::string::npos || dot == 0 || dot + 1 == text.size())
          fail(entry, "a logged signal is written block.port, got '" + text + "'");
        log.signals.push_back({text.substr(0, dot), text.substr(dot + 1), located(entry)});
      }
    }
    return log;
  }

  std::string file_;
  std::vector<std::string> chain_;  ///< files extended on the way here, for cycle detection
  std::string folder_;              ///< where relative paths are taken from
  mutable std::vector<DiagramError> errors_;  ///< collected by collect()
};

}  // namespace

void apply_solver_settings(SolverSpec& solver, const Value& settings, const std::string& file) {
  // The declared settings alone (a block declaration also knows the common `period`).
  std::vector<std::string> keys;
  for (const auto& setting : solver_declaration().parameters()) keys.push_back(setting.name());
  auto declared = [&](const std::string& key) -> const ParameterDeclaration* {
    for (const auto& setting : solver_declaration().parameters())
      if (setting.name() == key) return &setting;
    return nullptr;
  };
  auto fail = [&](const Value& at, const std::string& message) {
    throw DiagramError(where_of(at, file), message);
  };
  // The method first: which order is allowed depends on it.
  for (const auto& entry : settings.entries()) {
    const std::string& key = entry.key.text();
    if (declared(key) == nullptr)
      fail(entry.key, "unknown solver setting '" + key + "'" + did_you_mean(key, keys));
    if (key != "method") continue;
    std::string methods;
    std::vector<std::string> names;
    for (const auto& method : solver_methods()) {
      methods += (methods.empty() ? "" : ", ") + method.name;
      names.push_back(method.name);
    }
    if (!entry.value.is_scalar() || find_solver_method(entry.value.text()) == nullptr)
      fail(entry.value, "unknown solver method '" + entry.value.text() + "', expected one of " +
                            methods + did_you_mean(entry.value.text(), names));
    solver.method = entry.value.text();
  }
  for (const auto& entry : settings.entries()) {
    const std::string& key = entry.key.text();
    if (key == "method") continue;
    const ParameterDeclaration& setting = *declared(key);
    const std::string error = setting.check(entry.value);
    if (!error.empty()) fail(entry.value, "solver setting '" + key + "': " + error);
    if (setting.kind() == ParameterKind::kBoolean) {
      const std::optional<bool> flag = boolean_value(entry.value);  // check() read it
      if (key == "locate_events") solver.locate_events = flag.value_or(true);
      continue;
    }
    std::string ignored;
    const double number = *scalar_value(entry.value, ignored);
    if (setting.kind() == ParameterKind::kInteger) {
      // A double outside int's range does not convert (`order: 444...4` in fuzzing).
      if (std::abs(number) > std::numeric_limits<int>::max())
        fail(entry.value, "'" + key + "' must be an integer between -" +
                              std::to_string(std::numeric_limits<int>::max()) + " and " +
                              std::to_string(std::numeric_limits<int>::max()));
      const int integer = static_cast<int>(number);
      if (key == "order") {
        const SolverMethod* method = find_solver_method(solver.method);
        const SolverMethod& rule =
            method->orders.empty() ? *find_solver_method("arkode-erk") : *method;
        if (std::find(rule.orders.begin(), rule.orders.end(), integer) == rule.orders.end()) {
          std::string orders;
          for (std::size_t i = 0; i < rule.orders.size(); ++i)
            orders += (i == 0                        ? ""
                       : i + 1 == rule.orders.size() ? " or "
                                                     : ", ") +
                      std::to_string(rule.orders[i]);
          fail(entry.value, rule.name + " order must be " + orders);
        }
        solver.order = integer;
      }
      if (key == "substeps") solver.substeps = integer;
      if (key == "max_steps") solver.max_steps = integer;
      if (key == "max_events_per_tick") solver.max_events_per_tick = integer;
    } else {
      if (key == "rtol") solver.rtol = number;
      if (key == "atol") solver.atol = number;
      if (key == "event_tolerance") solver.event_tolerance = number;
    }
  }
}

std::vector<MetricSpec> read_metrics_section(const Value& node, const std::string& file) {
  return Reader(file, {}, std::filesystem::path(file).parent_path().string())
      .read_metrics_public(node);
}

DiagramSpec read_diagram(const Value& root, const std::string& file, const std::string& folder) {
  return Reader(file, {file}, folder).read(root);
}

namespace {

DiagramSpec parse(const std::string& text, const std::string& file_name,
                  std::vector<std::string> chain, PhaseClock* clock = nullptr,
                  const Inclusion& inclusion = {}) {
  const auto source = std::make_shared<const ValueSource>(
      ValueSource{file_name, inclusion.from, inclusion.line, inclusion.column});
  const Value root = load_yaml_document(text, source, {}, clock);
  chain.push_back(file_name);
  DiagramSpec spec =
      Reader(file_name, std::move(chain), std::filesystem::path(file_name).parent_path().string())
          .read(root);
  lap(clock, "spec: sections read");
  return spec;
}

DiagramSpec load_chain(const std::string& path, const std::vector<std::string>& chain,
                       PhaseClock* clock, const Inclusion& inclusion) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw DiagramError({path, 0, 0}, "is a directory, not a diagram file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw DiagramError({path, 0, 0},
                       std::string("cannot open diagram file: ") +
                           (std::filesystem::exists(path, error) ? "permission denied or unreadable"
                                                                 : "no such file"));
  // Read no further than the size a diagram may have: `extends: /dev/zero` was read until
  // memory ran out. Pipes are still read.
  const std::size_t limit = YamlLimits{}.max_bytes;
  std::string text;
  std::array<char, 1 << 16> chunk;
  do {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  } while (in && text.size() <= limit);
  if (text.size() > limit)
    throw DiagramError({path, 0, 0}, "the file has more than the " + std::to_string(limit) +
                                         " bytes a diagram or sweep may have");
  lap(clock, "read the file");
  return parse(text, path, chain, clock, inclusion);
}

}  // namespace

DiagramSpec load_diagram_text(const std::string& text, const std::string& file_name) {
  return parse(text, file_name, {});
}

Value load_value_text(const std::string& text, const std::string& file_name) {
  return load_yaml_document(text, file_name);
}

DiagramSpec load_diagram_file(const std::string& path, PhaseClock* clock) {
  return load_chain(std::filesystem::path(path).lexically_normal().string(), {}, clock);
}

namespace {

/// Sets `name` (a diagram parameter, `block.parameter`, or `subsystem.inner...`) to `value`.
void set_value(DiagramSpec& spec, const std::string& name, const Value& value,
               const SourceLocation& where) {
  const auto dot = name.find('.');
  if (dot == std::string::npos) {
    std::vector<std::string> names;
    for (auto& parameter : spec.parameters) {
      if (parameter.name == name) {
        parameter.value = value;
        parameter.location = where;
        parameter.set_by = where;
        return;
      }
      names.push_back(parameter.name);
    }
    throw DiagramError(where, "the diagram " + spec.file + " has no parameter '" + name + "'" +
                                  did_you_mean(name, names));
  }
  const std::string block_name = name.substr(0, dot);
  const std::string rest = name.substr(dot + 1);
  // `solver.method=ode4`: a solver setting, unless the diagram has a block called solver.
  const bool solver_block = std::any_of(spec.blocks.begin(), spec.blocks.end(),
                                        [](const BlockSpec& b) { return b.name == "solver"; });
  if (block_name == "solver" && !solver_block) {
    apply_solver_settings(spec.solver,
                          Value(Value::Map{{Value(rest).placed(value.source(), 0, 0), value}}),
                          where.file);
    return;
  }
  std::vector<std::string> names;
  for (auto& block : spec.blocks) {
    if (block.name != block_name) {
      names.push_back(block.name);
      continue;
    }
    // `role.wpra.tau_plus` reaches a block inside subsystem `role`; `role.tau_plus` is a
    // parameter passed to the subsystem, like any block parameter.
    if (!block.subsystem.empty() && rest.find('.') != std::string::npos)
      return set_value(block.subsystem.front(), rest, value, where);
    if (rest == "type") throw DiagramError(where, "a block's type cannot be overridden");
    // `fmu.start.mu=2`: one entry of a map parameter (the others stay as written).
    if (const auto inner = rest.find('.'); inner != std::string::npos) {
      const std::string parameter = rest.substr(0, inner);
      const Value* given = block.parameters.find(parameter);
      if (given != nullptr && !given->is_map() && !given->is_null())
        throw DiagramError(where, "parameter '" + parameter + "' of block '" + block_name +
                                      "' is not a map, so it has no entry '" +
                                      rest.substr(inner + 1) + "'");
      Value entries = given != nullptr && given->is_map() ? *given : Value(Value::Map{});
      entries.set(Value(rest.substr(inner + 1)).at(value.source(), 0, 0), value);
      block.parameters.set(Value(parameter).at(value.source(), 0, 0), entries);
      block.overridden[parameter] = where;
      return;
    }
    block.parameters.set(Value(rest).at(value.source(), 0, 0), value);
    block.overridden[rest] = where;
    return;
  }
  throw DiagramError(where, "the diagram " + spec.file + " has no block '" + block_name + "'" +
                                did_you_mean(block_name, names));
}

}  // namespace

Value parse_override_value(const std::string& text, const std::string& assignment) {
  const SourceLocation where{"--set " + assignment, 0, 0};
  const auto source = std::make_shared<const ValueSource>(ValueSource{where.file, {}, 0, 0});
  try {
    return load_yaml_document(text, source).placed(source);
  } catch (const DiagramError& e) {
    std::string message = e.message();
    if (message.rfind("malformed YAML: ", 0) == 0) message = message.substr(16);
    throw DiagramError(where, "value is not valid YAML: " + message);
  }
}

void apply_override(DiagramSpec& spec, const std::string& name, const Value& value) {
  SourceLocation where = value.location();
  if (where.file.empty()) where.file = "--set " + name;
  set_value(spec, name, value, where);
}

void apply_override(DiagramSpec& spec, const std::string& assignment) {
  const SourceLocation where{"--set " + assignment, 0, 0};
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw DiagramError(where, "expected NAME=VALUE or BLOCK.PARAMETER=VALUE");
  const std::string name = trim(assignment.substr(0, equals));
  set_value(spec, name, parse_override_value(assignment.substr(equals + 1), assignment), where);
}

}  // namespace tandem
