// Reading a sweep file and expanding it into runs (grid, list, or study).

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "tandem/loader.hpp"
#include "tandem/suggest.hpp"
#include "tandem/sweep.hpp"
#include "yaml_document.hpp"
#include "yaml_location.hpp"

namespace tandem {
namespace {

/// Mixes bits (splitmix64's finaliser): derives independent seeds from (seed, indices).
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// A run's seed: 31 bits, so that it fits any integer parameter.
std::uint64_t seed_of(std::uint64_t bits) { return bits & 0x7fffffffULL; }

std::string number_text(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

std::string yaml_text(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

/// Uniform on [0, 1) and standard normal draws that are the same on every platform.
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : generator_(seed) {}
  double uniform() { return static_cast<double>(generator_() >> 11) * 0x1.0p-53; }
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 generator_;
};

/// Balanced Latin square (Williams design) of n conditions: n sequences for even n, 2n for odd
/// n, each condition preceding every other equally often.
std::vector<std::vector<int>> balanced_latin_square(int n) {
  std::vector<int> first;
  for (int i = 0, low = 0, high = n - 1; i < n; ++i) first.push_back(i % 2 == 0 ? low++ : high--);
  std::vector<std::vector<int>> rows;
  for (int r = 0; r < n; ++r) {
    std::vector<int> row;
    for (int c : first) row.push_back((c + r) % n);
    rows.push_back(row);
  }
  if (n % 2 == 1)
    for (int r = 0; r < n; ++r) rows.emplace_back(rows[r].rbegin(), rows[r].rend());
  return rows;
}

/// The most runs one sweep file may describe.
constexpr std::size_t kMaxSweepRuns = 1000000;

class SweepReader {
 public:
  explicit SweepReader(std::string file) : file_(std::move(file)) {}

  SweepSpec read(const YAML::Node& root) {
    if (!root.IsMap()) fail(root, "a sweep file must be a map with 'diagram:'");
    const std::vector<std::string> keys = {"diagram", "seed_parameter", "solver", "metrics",
                                           "seed",    "grid",           "runs",   "study"};
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (std::find(keys.begin(), keys.end(), key) == keys.end())
        fail(it->first, "unknown sweep setting '" + key + "'" + did_you_mean(key, keys));
    }
    SweepSpec sweep;
    sweep.file = file_;
    if (!root["diagram"]) fail(root, "the sweep names no 'diagram:'");
    const std::filesystem::path diagram =
        std::filesystem::path(file_).parent_path() / root["diagram"].as<std::string>();
    sweep.diagram = diagram.lexically_normal().string();
    // Not the throwing overload: a name too long for the system threw filesystem_error (the
    // same bug fuzzing found in the diagram loader's `extends:`).
    std::error_code error;
    if (!std::filesystem::exists(diagram, error))
      fail(root["diagram"], "cannot open the sweep's diagram '" + sweep.diagram + "'" +
                                (error ? ": " + error.message() : ""));
    if (root["seed_parameter"]) {
      sweep.seed_parameter = root["seed_parameter"].as<std::string>();
      sweep.seed_parameter_location = location_of(file_, root["seed_parameter"]);
    }
    if (root["solver"]) {
      // The diagram loader knows the solver section; reuse it on a one-section diagram.
      YAML::Node wrapper;
      wrapper["blocks"] = YAML::Node(YAML::NodeType::Map);
      wrapper["solver"] = root["solver"];
      sweep.solver = load_diagram_text(yaml_text(wrapper), file_).solver;
      for (auto it = root["solver"].begin(); it != root["solver"].end(); ++it)
        sweep.solver_keys.push_back(it->first.as<std::string>());
    }
    if (root["metrics"]) sweep.metrics = read_metrics_section(root["metrics"], file_);
    const std::uint64_t seed = root["seed"] ? root["seed"].as<std::uint64_t>() : 1;
    const int forms = (root["grid"] ? 1 : 0) + (root["runs"] ? 1 : 0) + (root["study"] ? 1 : 0);
    if (forms != 1) fail(root, "a sweep has exactly one of 'grid:', 'runs:' or 'study:'");
    if (root["grid"]) read_grid(root["grid"], seed, sweep);
    if (root["runs"]) read_runs(root["runs"], sweep);
    if (root["study"]) read_study(root["study"], sweep);
    return sweep;
  }

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw DiagramError(location_of(file_, node), message);
  }

  /// The key and value locations of a map entry.
  OverrideSource sources_of(const YAML::const_iterator& it) const {
    return {location_of(file_, it->first), location_of(file_, it->second)};
  }

  /// The overrides of a map `{NAME: VALUE, ...}` (YAML text) and where each comes from.
  struct Overrides {
    std::vector<std::pair<std::string, std::string>> values;
    std::vector<OverrideSource> sources;
  };
  Overrides overrides_of(const YAML::Node& map) const {
    Overrides set;
    if (!map || map.IsNull()) return set;
    if (!map.IsMap()) fail(map, "expected a map of names to values");
    for (auto it = map.begin(); it != map.end(); ++it) {
      set.values.emplace_back(it->first.as<std::string>(), yaml_text(it->second));
      set.sources.push_back(sources_of(it));
    }
    return set;
  }

  void read_grid(const YAML::Node& grid, std::uint64_t seed, SweepSpec& sweep) const {
    if (!grid.IsMap() || grid.size() == 0) fail(grid, "'grid' maps parameter names to lists");
    struct Axis {
      std::string name;
      SourceLocation where;
      std::vector<std::string> values;
      std::vector<SourceLocation> value_locations;
    };
    std::vector<Axis> axes;
    for (auto it = grid.begin(); it != grid.end(); ++it) {
      if (!it->second.IsSequence() || it->second.size() == 0)
        fail(it->second, "grid values of '" + it->first.as<std::string>() + "' must be a list");
      Axis axis{it->first.as<std::string>(), location_of(file_, it->first), {}, {}};
      const YAML::Node list = it->second;  // a copy: the iterator's pair is a temporary
      for (const auto& v : list) {
        axis.values.push_back(yaml_text(v));
        axis.value_locations.push_back(location_of(file_, v));
      }
      axes.push_back(std::move(axis));
    }
    // The grid's size is refused before its runs are made, so that a grid of 10^10 runs is bad
    // input, not an exhausted memory.
    std::size_t total = 1;
    for (const auto& axis : axes) {
      total *= std::max<std::size_t>(axis.values.size(), 1);
      if (total > kMaxSweepRuns)
        fail(grid, "the grid has more than " + std::to_string(kMaxSweepRuns) +
                       " runs (the product of its axes' lengths); split it into several sweeps");
    }
    for (std::size_t i = 0; i < total; ++i) {
      SweepRun run;
      run.index = static_cast<int>(i);
      run.location = location_of(file_, grid);
      std::size_t rest = i;
      for (auto axis = axes.rbegin(); axis != axes.rend(); ++axis) {
        const std::size_t value = rest % axis->values.size();
        run.overrides.insert(run.overrides.begin(), {axis->name, axis->values[value]});
        run.sources.insert(run.sources.begin(), {axis->where, axis->value_locations[value]});
        rest /= axis->values.size();
      }
      run.seed = seed_of(mix(seed ^ mix(i)));
      // Named after its values (`kp=20_ki=0`), so that a row or a --log-dir file says which
      // point of the grid it is.
      for (const auto& [name, value] : run.overrides)
        run.name += (run.name.empty() ? "" : "_") + name + "=" + value;
      sweep.runs.push_back(std::move(run));
    }
  }

  void read_runs(const YAML::Node& runs, SweepSpec& sweep) const {
    if (!runs.IsSequence()) fail(runs, "'runs' must be a list of {name, set, seed}");
    for (const auto& entry : runs) {
      if (!entry.IsMap()) fail(entry, "a run is a map {name: ..., set: {...}, seed: N}");
      SweepRun run;
      run.index = static_cast<int>(sweep.runs.size());
      run.location = location_of(file_, entry);
      run.name =
          entry["name"] ? entry["name"].as<std::string>() : "run" + std::to_string(run.index);
      run.seed = entry["seed"] ? entry["seed"].as<std::uint64_t>() : run.index + 1;
      if (entry["set"]) {
        if (!entry["set"].IsMap()) fail(entry["set"], "'set' maps names to values");
        for (auto it = entry["set"].begin(); it != entry["set"].end(); ++it) {
          run.overrides.emplace_back(it->first.as<std::string>(), yaml_text(it->second));
          run.sources.push_back(sources_of(it));
        }
      }
      sweep.runs.push_back(std::move(run));
    }
  }

  /// A per-subject parameter: {normal: [mean, sd]} or {uniform: [low, high]}, with optional
  /// {min, max} clipping.
  double draw(const YAML::Node& spec, Draws& draws) const {
    if (!spec.IsMap()) fail(spec, "expected {normal: [mean, sd]} or {uniform: [low, high]}");
    double value = 0.0;
    if (spec["normal"] && spec["normal"].size() == 2) {
      value = spec["normal"][0].as<double>() + spec["normal"][1].as<double>() * draws.normal();
    } else if (spec["uniform"] && spec["uniform"].size() == 2) {
      const double low = spec["uniform"][0].as<double>(), high = spec["uniform"][1].as<double>();
      value = low + (high - low) * draws.uniform();
    } else {
      fail(spec, "expected {normal: [mean, sd]} or {uniform: [low, high]}");
    }
    if (spec["min"]) value = std::max(value, spec["min"].as<double>());
    if (spec["max"]) value = std::min(value, spec["max"].as<double>());
    return value;
  }

  void read_study(const YAML::Node& study, SweepSpec& sweep) const {
    if (!study.IsMap()) fail(study, "'study' is a map {subjects, trials, conditions, ...}");
    const int subjects = study["subjects"] ? study["subjects"].as<int>() : 0;
    const int trials = study["trials"] ? study["trials"].as<int>() : 1;
    const std::uint64_t seed = study["seed"] ? study["seed"].as<std::uint64_t>() : 1;
    if (subjects < 1) fail(study, "'subjects' must be at least 1");
    if (trials < 1) fail(study, "'trials' must be at least 1");
    const YAML::Node conditions = study["conditions"];
    if (!conditions || !conditions.IsMap() || conditions.size() == 0)
      fail(study, "'conditions' maps condition names to their overrides");
    std::vector<std::pair<std::string, Overrides>> list;
    for (auto it = conditions.begin(); it != conditions.end(); ++it) {
      const YAML::Node overrides = it->second;  // a copy: the iterator's pair is a temporary
      list.emplace_back(it->first.as<std::string>(), overrides_of(overrides));
    }
    const Overrides common = overrides_of(study["set"]);
    if (static_cast<double>(subjects) * trials * static_cast<double>(list.size()) >
        static_cast<double>(kMaxSweepRuns))
      fail(study, "the study has more than " + std::to_string(kMaxSweepRuns) +
                      " runs (subjects x conditions x trials)");
    const auto square = balanced_latin_square(static_cast<int>(list.size()));
    sweep.label_columns = {"subject", "condition_name", "trial", "order"};
    for (int subject = 1; subject <= subjects; ++subject) {
      // Each subject's parameters come from its own stream, independent of the others.
      Draws draws(mix(seed ^ mix(static_cast<std::uint64_t>(subject))));
      Overrides person;
      if (study["subject_parameters"])
        for (auto p = study["subject_parameters"].begin(); p != study["subject_parameters"].end();
             ++p) {
          person.values.emplace_back(p->first.as<std::string>(),
                                     number_text(draw(p->second, draws)));
          person.sources.push_back(sources_of(p));
        }
      const auto& order = square[(subject - 1) % square.size()];
      for (std::size_t position = 0; position < order.size(); ++position) {
        const auto& [condition, set] = list[order[position]];
        for (int trial = 1; trial <= trials; ++trial) {
          SweepRun run;
          run.index = static_cast<int>(sweep.runs.size());
          run.location = location_of(file_, study);
          char name[64];
          std::snprintf(name, sizeof name, "s%02d_%s_t%d", subject, condition.c_str(), trial);
          run.name = name;
          run.seed =
              seed_of(mix(seed ^ mix(subject * 1000003ULL + order[position] * 1009ULL + trial)));
          for (const Overrides* part :
               std::initializer_list<const Overrides*>{&common, &set, &person}) {
            run.overrides.insert(run.overrides.end(), part->values.begin(), part->values.end());
            run.sources.insert(run.sources.end(), part->sources.begin(), part->sources.end());
          }
          run.labels = {{"subject", std::to_string(subject)},
                        {"condition_name", condition},
                        {"trial", std::to_string(trial)},
                        {"order", std::to_string(position + 1)}};
          sweep.runs.push_back(std::move(run));
        }
      }
    }
  }

  std::string file_;
};

}  // namespace

SweepSpec load_sweep(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DiagramError({path, 0, 0}, "cannot open sweep file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const YAML::Node root = load_yaml_document(buffer.str(), path);
  try {
    return SweepReader(path).read(root);
  } catch (const YAML::Exception& e) {
    throw DiagramError(location_of(path, e.mark), "bad value: " + e.msg);
  }
}

}  // namespace tandem
