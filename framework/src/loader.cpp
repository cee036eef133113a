#include "tandem/loader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <unordered_set>

#include "tandem/phase_clock.hpp"
#include "tandem/suggest.hpp"
#include "yaml_document.hpp"
#include "yaml_location.hpp"

namespace tandem {
namespace {

const std::vector<std::string> kTopLevelKeys = {
    "name", "rate",    "duration", "solver",  "parameters", "blocks", "wires",
    "log",  "metrics", "extends",  "plugins", "inputs",     "outputs"};
/// What a diagram that `extends:` another may say besides.
const std::vector<std::string> kExtensionKeys = {"name", "duration", "solver", "parameters",
                                                 "log",  "metrics",  "extends"};
const std::vector<std::string> kSolverKeys = {"method", "rtol",     "atol",
                                              "order",  "substeps", "max_steps"};
const std::vector<std::string> kSolverMethods = {
    "cvode-bdf", "arkode-erk", "arkode-esdirk", "ode1", "ode2", "ode3", "ode4", "ode5"};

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

DiagramSpec load_chain(const std::string& path, const std::vector<std::string>& chain,
                       PhaseClock* clock = nullptr);

/// Reads a diagram section by section; each reader knows the file name for locations.
class Reader {
 public:
  Reader(std::string file, std::vector<std::string> chain)
      : file_(std::move(file)), chain_(std::move(chain)) {}

  DiagramSpec read(const YAML::Node& root) {
    if (!root.IsMap()) fail(root, "a diagram must be a map with a 'blocks:' section");
    const bool extension = static_cast<bool>(root["extends"]);
    const auto& allowed = extension ? kExtensionKeys : kTopLevelKeys;
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      collect([&] {
        if (extension &&
            std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), key) != kTopLevelKeys.end())
          fail(it->first, "a diagram that extends another cannot have '" + key +
                              "'; it may set only name, duration, solver, parameters and log");
        fail(it->first, "unknown section '" + key + "'" + did_you_mean(key, kTopLevelKeys));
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
    collect([&] { spec.name = root["name"] ? scalar(root["name"], "name") : "diagram"; });
    collect([&] {
      if (!root["rate"]) return;
      spec.rate = positive(root["rate"], "rate");
      const double step = 1.0 / spec.rate;
      if (!std::isfinite(step)) fail(root["rate"], "rate must be a positive number of Hz");
    });
    collect([&] {
      if (!root["duration"]) return;
      spec.duration = number(root["duration"], "duration");
      spec.duration_location = location_of(file_, root["duration"]);
      if (spec.duration < 0) fail(root["duration"], "duration must not be negative");
    });
    collect([&] {
      if (root["solver"]) spec.solver = read_solver(root["solver"]);
    });
    collect([&] {
      if (root["parameters"]) spec.parameters = read_parameters(root["parameters"]);
    });
    collect([&] {
      if (!root["blocks"]) fail(root, "the diagram has no 'blocks:' section");
      spec.blocks = read_blocks(root["blocks"]);
      spec.block_index.reserve(spec.blocks.size());
      for (std::size_t b = 0; b < spec.blocks.size(); ++b)
        spec.block_index.emplace(spec.blocks[b].name, b);
    });
    collect([&] {
      if (root["wires"]) spec.wires = read_wires(root["wires"]);
    });
    collect([&] {
      if (root["log"]) spec.log = read_log(root["log"]);
    });
    collect([&] {
      if (root["metrics"]) spec.metrics = read_metrics(root["metrics"]);
    });
    collect([&] {
      if (root["plugins"]) spec.plugins = read_plugins(root["plugins"]);
    });
    collect([&] {
      if (root["inputs"]) spec.inputs = read_exposed(root["inputs"], "inputs", true);
    });
    collect([&] {
      if (root["outputs"]) spec.outputs = read_exposed(root["outputs"], "outputs", false);
    });
    throw_collected();
    return spec;
  }

 private:
  /// A diagram that takes another's blocks and wires and overrides some of its settings.
  DiagramSpec read_extension(const YAML::Node& root) {
    const std::string base = scalar(root["extends"], "extends");
    const std::filesystem::path base_path =
        std::filesystem::path(file_).parent_path() / std::filesystem::path(base);
    const std::string base_file = base_path.lexically_normal().string();
    for (const auto& seen : chain_)
      if (seen == base_file) {
        std::string cycle;
        for (const auto& link : chain_) cycle += link + " -> ";
        fail(root["extends"], "diagrams extend each other in a cycle: " + cycle + base_file);
      }
    // The overload that does not throw: a path the system cannot look up (a name longer than
    // NAME_MAX, say) threw std::filesystem::filesystem_error past every handler (fuzzing).
    std::error_code error;
    if (!std::filesystem::exists(base_path, error))
      fail(root["extends"], "cannot open the extended diagram '" + base_file + "'" +
                                (error ? ": " + error.message() : ""));
    DiagramSpec spec = load_chain(base_file, chain_);
    if (root["name"]) spec.name = scalar(root["name"], "name");
    if (root["duration"]) {
      spec.duration = number(root["duration"], "duration");
      spec.duration_location = location_of(file_, root["duration"]);
      if (spec.duration < 0) fail(root["duration"], "duration must not be negative");
    }
    if (root["solver"]) spec.solver = read_solver(root["solver"]);
    if (root["log"]) spec.log = read_log(root["log"]);
    if (root["metrics"])
      for (auto& metric : read_metrics(root["metrics"])) spec.metrics.push_back(std::move(metric));
    if (root["parameters"]) {
      for (const auto& parameter : read_parameters(root["parameters"])) {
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
    return spec;
  }

  /// Runs `read`, keeping a DiagramError it throws for throw_collected().
  template <class Read>
  void collect(Read read) const {
    try {
      read();
    } catch (const DiagramError& e) {
      errors_.push_back(e);
    } catch (const YAML::Exception& e) {
      // e.g. a key that is a list where a name is expected
      errors_.emplace_back(location_of(file_, e.mark), "unexpected YAML here: " + e.msg);
    }
  }

  /// Throws every error collected so far, sorted by location, as one DiagramError.
  void throw_collected() const {
    if (!errors_.empty()) throw DiagramError(errors_);
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw DiagramError(location_of(file_, node), message);
  }

  std::string scalar(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, "'" + what + "' must be a single value");
    return node.Scalar();
  }

  double number(const YAML::Node& node, const std::string& what) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
      fail(node, "'" + what + "' must be a number");
    return value;
  }

  double positive(const YAML::Node& node, const std::string& what) const {
    const double value = number(node, what);
    if (value <= 0) fail(node, "'" + what + "' must be positive");
    return value;
  }

  int integer(const YAML::Node& node, const std::string& what) const {
    const double value = number(node, what);
    if (value != std::floor(value)) fail(node, "'" + what + "' must be an integer");
    // A double outside int's range does not convert (undefined behaviour; `order: 444...4` in
    // fuzzing): refused like any other bad setting.
    if (std::abs(value) > std::numeric_limits<int>::max())
      fail(node, "'" + what + "' must be an integer between -" +
                     std::to_string(std::numeric_limits<int>::max()) + " and " +
                     std::to_string(std::numeric_limits<int>::max()));
    return static_cast<int>(value);
  }

  SolverSpec read_solver(const YAML::Node& node) const {
    if (!node.IsMap()) fail(node, "'solver' must be a map such as {method: cvode-bdf}");
    SolverSpec solver;
    solver.location = location_of(file_, node);
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (std::find(kSolverKeys.begin(), kSolverKeys.end(), key) == kSolverKeys.end())
        fail(it->first, "unknown solver setting '" + key + "'" + did_you_mean(key, kSolverKeys));
    }
    if (node["method"]) {
      solver.method = scalar(node["method"], "method");
      if (std::find(kSolverMethods.begin(), kSolverMethods.end(), solver.method) ==
          kSolverMethods.end())
        fail(node["method"], "unknown solver method '" + solver.method +
                                 "', expected one of ode1, ode2, ode3, ode4, ode5, arkode-erk, "
                                 "arkode-esdirk, cvode-bdf" +
                                 did_you_mean(solver.method, kSolverMethods));
    }
    if (node["rtol"]) solver.rtol = positive(node["rtol"], "rtol");
    if (node["atol"]) solver.atol = positive(node["atol"], "atol");
    if (node["order"]) {
      solver.order = integer(node["order"], "order");
      if (solver.method == "arkode-esdirk") {
        if (solver.order < 2 || solver.order > 5)
          fail(node["order"], "arkode-esdirk order must be 2, 3, 4 or 5");
      } else if (solver.order < 2 || solver.order > 8 || solver.order == 7) {
        fail(node["order"], "arkode-erk order must be 2, 3, 4, 5, 6 or 8");
      }
    }
    if (node["substeps"]) {
      solver.substeps = integer(node["substeps"], "substeps");
      if (solver.substeps < 1) fail(node["substeps"], "'substeps' must be at least 1");
    }
    if (node["max_steps"]) {
      solver.max_steps = integer(node["max_steps"], "max_steps");
      if (solver.max_steps < 1) fail(node["max_steps"], "'max_steps' must be at least 1");
    }
    return solver;
  }

  std::vector<DiagramParameter> read_parameters(const YAML::Node& node) const {
    if (!node.IsMap()) fail(node, "'parameters' must be a map of names to values");
    std::vector<DiagramParameter> parameters;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      if (!is_identifier(name))
        fail(it->first, "parameter name '" + name + "' is not an identifier");
      parameters.push_back({name, it->second, location_of(file_, it->first)});
    }
    return parameters;
  }

  std::vector<BlockSpec> read_blocks(const YAML::Node& node) const {
    if (!node.IsMap()) fail(node, "'blocks' must be a map of block names to {type: ...}");
    std::vector<BlockSpec> blocks;
    blocks.reserve(node.size());
    std::unordered_set<std::string> names;
    names.reserve(node.size());
    for (auto it = node.begin(); it != node.end(); ++it) {
      collect([&] { blocks.push_back(read_block(it, names)); });
    }
    return blocks;
  }

  BlockSpec read_block(const YAML::const_iterator& it,
                       std::unordered_set<std::string>& names) const {
    {
      BlockSpec block;
      block.name = it->first.as<std::string>();
      block.location = location_of(file_, it->first);
      if (!is_identifier(block.name))
        fail(it->first, "block name '" + block.name +
                            "' must be an identifier (letters, digits, underscores)");
      if (!names.insert(block.name).second)
        fail(it->first, "block '" + block.name + "' is defined twice");
      const YAML::Node body = it->second;
      const YAML::Node type = body.IsMap() ? body["type"] : YAML::Node();
      if (!body.IsMap() || !type)
        fail(body.IsNull() ? it->first : body, "block '" + block.name + "' needs a 'type:'");
      block.type = scalar(type, "type");
      block.type_location = location_of(file_, type);
      block.parameters = body;  // keeps source marks; `type` is skipped by the compiler
      if (block.type == "subsystem") block.subsystem.push_back(read_subsystem(block, body));
      return block;
    }
  }

  std::vector<PluginSpec> read_plugins(const YAML::Node& node) const {
    if (!node.IsSequence()) fail(node, "'plugins' must be a list of shared-library paths");
    std::vector<PluginSpec> plugins;
    for (const auto& entry : node)
      plugins.push_back({scalar(entry, "plugin"), location_of(file_, entry)});
    return plugins;
  }

  /// `inputs:` (name -> "block.port" or a list of them) or `outputs:` (name -> "block.port").
  std::vector<ExposedPortSpec> read_exposed(const YAML::Node& node, const std::string& section,
                                            bool many) const {
    if (!node.IsMap())
      fail(node, "'" + section + "' must be a map of port names to \"block.port\"" +
                     (many ? " (or lists of them)" : ""));
    std::vector<ExposedPortSpec> ports;
    for (auto it = node.begin(); it != node.end(); ++it) {
      ExposedPortSpec port;
      port.name = it->first.as<std::string>();
      port.location = location_of(file_, it->first);
      if (!is_identifier(port.name))
        fail(it->first, "port name '" + port.name + "' is not an identifier");
      // A copy of the value: the iterator's pair is a temporary, so a range-for over
      // `it->second` would walk a node that is already gone.
      const YAML::Node value = it->second;
      std::vector<YAML::Node> targets;
      if (value.IsSequence() && many) {
        for (const auto& target : value) targets.push_back(target);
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
  DiagramSpec read_subsystem(const BlockSpec& block, const YAML::Node& body) const {
    if (!body["file"])
      fail(body, "subsystem '" + block.name + "' needs 'file:', the diagram it includes");
    const std::string file = scalar(body["file"], "file");
    const std::filesystem::path path =
        (std::filesystem::path(file_).parent_path() / std::filesystem::path(file))
            .lexically_normal();
    const std::string inner = path.string();
    for (const auto& seen : chain_)
      if (seen == inner) {
        std::string cycle;
        for (const auto& link : chain_) cycle += link + " -> ";
        fail(body["file"], "subsystems include each other in a cycle: " + cycle + inner);
      }
    std::error_code error;  // not the throwing overload: see read_extension()
    if (!std::filesystem::exists(path, error))
      fail(body["file"], "cannot open the subsystem's diagram '" + inner + "'" +
                             (error ? ": " + error.message() : ""));
    return load_chain(inner, chain_);
  }

  WireSpec read_wire(const YAML::Node& node) const {
    const std::string text = scalar(node, "wire");
    const auto arrow = text.find("->");
    const std::string usage = "a wire is written \"block.port -> block.port\", got '" + text + "'";
    if (arrow == std::string::npos) fail(node, usage);
    const std::string from = trim(text.substr(0, arrow));
    const std::string to = trim(text.substr(arrow + 2));
    const auto from_dot = from.find('.');
    const auto to_dot = to.find('.');
    if (from_dot == std::string::npos || to_dot == std::string::npos) fail(node, usage);
    const SourceLocation where = location_of(file_, node);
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

  std::vector<WireSpec> read_wires(const YAML::Node& node) const {
    if (!node.IsSequence()) fail(node, "'wires' must be a list of \"block.port -> block.port\"");
    std::vector<WireSpec> wires;
    wires.reserve(node.size());
    for (const auto& entry : node) collect([&] { wires.push_back(read_wire(entry)); });
    return wires;
  }

 public:
  /// The metrics section on its own (a sweep file's).
  std::vector<MetricSpec> read_metrics_public(const YAML::Node& node) const {
    return read_metrics(node);
  }

 private:
  /// `metrics:` NAME: {of: block.port[i], kind: KIND, options...}; each entry on its own, so
  /// that every bad one is reported.
  std::vector<MetricSpec> read_metrics(const YAML::Node& node) const {
    if (!node.IsMap())
      fail(node, "'metrics' must be a map of names to {of: block.port, kind: ...}");
    std::vector<MetricSpec> metrics;
    std::vector<DiagramError> errors;
    for (auto it = node.begin(); it != node.end(); ++it) {
      try {
        metrics.push_back(read_metric(it));
      } catch (const DiagramError& e) {
        errors.push_back(e);
      }
    }
    if (!errors.empty()) throw DiagramError(errors);
    return metrics;
  }

  MetricSpec read_metric(const YAML::const_iterator& it) const {
    MetricSpec metric;
    metric.name = it->first.as<std::string>();
    metric.location = location_of(file_, it->first);
    if (!is_identifier(metric.name))
      fail(it->first, "metric name '" + metric.name + "' is not an identifier");
    const YAML::Node body = it->second;
    if (!body.IsMap() || !body["of"])
      fail(body.IsMap() ? body : it->first,
           "metric '" + metric.name + "' needs 'of:', the signal it measures (block.port)");
    const std::string of = scalar(body["of"], "of");
    metric.of_location = location_of(file_, body["of"]);
    std::string signal = of;
    // `x.y[1]`: element 1 of output y of block x.
    if (const auto open = of.find('['); open != std::string::npos) {
      const auto close = of.find(']', open);
      const std::string index =
          of.substr(open + 1, close == std::string::npos ? 0 : close - open - 1);
      if (close != of.size() - 1 || index.empty() ||
          index.find_first_not_of("0123456789") != std::string::npos)
        fail(body["of"],
             "a measured signal is written block.port or block.port[i], got '" + of + "'");
      const auto parsed =
          std::from_chars(index.data(), index.data() + index.size(), metric.element);
      if (parsed.ec != std::errc())
        fail(body["of"], "element " + index + " of '" + signal.substr(0, open) + "' is too large");
      signal = of.substr(0, open);
    }
    const auto dot = signal.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == signal.size())
      fail(body["of"],
           "a measured signal is written block.port or block.port[i], got '" + of + "'");
    metric.block = signal.substr(0, dot);
    metric.port = signal.substr(dot + 1);
    YAML::Node options(YAML::NodeType::Map);
    for (auto option = body.begin(); option != body.end(); ++option) {
      const std::string key = option->first.as<std::string>();
      if (key == "of") continue;
      if (key == "element" || key == "report_as")
        fail(option->first, "metric '" + metric.name + "': '" + key +
                                "' is set by the metrics section itself (write of: block.port[i])");
      options[option->first] = option->second;  // the key node keeps its location
    }
    if (!options["kind"]) fail(it->first, "metric '" + metric.name + "' needs 'kind:'");
    metric.options = options;
    return metric;
  }

  LogSpec read_log(const YAML::Node& node) const {
    if (!node.IsMap()) fail(node, "'log' must be a map {file: out.csv, signals: [block.port]}");
    LogSpec log;
    log.location = location_of(file_, node);
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (key != "file" && key != "signals")
        fail(it->first,
             "unknown log setting '" + key + "'" + did_you_mean(key, {"file", "signals"}));
    }
    if (node["file"]) log.file = scalar(node["file"], "file");
    if (node["signals"]) {
      if (!node["signals"].IsSequence()) fail(node["signals"], "'signals' must be a list");
      for (const auto& entry : node["signals"]) {
        const std::string text = scalar(entry, "signal");
        const auto dot = text.rfind('.');  // blocks in subsystems have dotted names
        if (dot == std::string::npos || dot == 0 || dot + 1 == text.size())
          fail(entry, "a logged signal is written block.port, got '" + text + "'");
        log.signals.push_back(
            {text.substr(0, dot), text.substr(dot + 1), location_of(file_, entry)});
      }
    }
    return log;
  }

  std::string file_;
  std::vector<std::string> chain_;  ///< files extended on the way here, for cycle detection
  mutable std::vector<DiagramError> errors_;  ///< collected by collect()
};

}  // namespace

std::vector<MetricSpec> read_metrics_section(const YAML::Node& node, const std::string& file) {
  return Reader(file, {}).read_metrics_public(node);
}

namespace {

DiagramSpec parse(const std::string& text, const std::string& file_name,
                  std::vector<std::string> chain, PhaseClock* clock = nullptr) {
  const YAML::Node root = load_yaml_document(text, file_name, {}, clock);
  chain.push_back(file_name);
  try {
    DiagramSpec spec = Reader(file_name, std::move(chain)).read(root);
    lap(clock, "spec: sections read");
    return spec;
  } catch (const YAML::Exception& e) {
    // e.g. a key that is a list where a name is expected
    throw DiagramError(location_of(file_name, e.mark), "unexpected YAML here: " + e.msg);
  }
}

DiagramSpec load_chain(const std::string& path, const std::vector<std::string>& chain,
                       PhaseClock* clock) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DiagramError({path, 0, 0}, "cannot open diagram file");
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
  return parse(text, path, chain, clock);
}

}  // namespace

DiagramSpec load_diagram_text(const std::string& text, const std::string& file_name) {
  return parse(text, file_name, {});
}

DiagramSpec load_diagram_file(const std::string& path, PhaseClock* clock) {
  return load_chain(std::filesystem::path(path).lexically_normal().string(), {}, clock);
}

namespace {

/// Sets `name` (a diagram parameter, `block.parameter`, or `subsystem.inner...`) to `value`.
void set_value(DiagramSpec& spec, const std::string& name, const YAML::Node& value,
               const SourceLocation& where) {
  const auto dot = name.find('.');
  if (dot == std::string::npos) {
    std::vector<std::string> names;
    for (auto& parameter : spec.parameters) {
      if (parameter.name == name) {
        parameter.value = value;
        parameter.location = where;
        return;
      }
      names.push_back(parameter.name);
    }
    throw DiagramError(where, "the diagram " + spec.file + " has no parameter '" + name + "'" +
                                  did_you_mean(name, names));
  }
  const std::string block_name = name.substr(0, dot);
  const std::string rest = name.substr(dot + 1);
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
    block.parameters[rest] = value;
    block.overridden[rest] = where;
    return;
  }
  throw DiagramError(where, "the diagram " + spec.file + " has no block '" + block_name + "'" +
                                did_you_mean(block_name, names));
}

}  // namespace

void apply_override(DiagramSpec& spec, const std::string& assignment) {
  const SourceLocation where{"--set " + assignment, 0, 0};
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw DiagramError(where, "expected NAME=VALUE or BLOCK.PARAMETER=VALUE");
  const std::string name = trim(assignment.substr(0, equals));
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(equals + 1));
  } catch (const YAML::ParserException& e) {
    throw DiagramError(where, "value is not valid YAML: " + e.msg);
  }
  set_value(spec, name, value, where);
}

}  // namespace tandem
