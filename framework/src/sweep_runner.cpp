// Running a sweep: runs on worker threads, rows written in run order, shards, merging.

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "tandem/compiler.hpp"
#include "tandem/loader.hpp"
#include "tandem/simulator.hpp"
#include "tandem/sweep.hpp"
#include "yaml_document.hpp"

namespace tandem {
namespace {

std::string number_text(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

/// A CSV field, quoted when it holds a separator, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

/// Column names of a report: a list value becomes name[0], name[1], ...
std::vector<std::string> metric_columns(const Report& report) {
  std::vector<std::string> columns;
  for (const auto& entry : report) {
    if (entry.values.size() == 1) {
      columns.push_back(entry.name);
    } else {
      for (std::size_t i = 0; i < entry.values.size(); ++i)
        columns.push_back(entry.name + "[" + std::to_string(i) + "]");
    }
  }
  return columns;
}

/// The runs of `options`' shard, in run order.
std::vector<const SweepRun*> shard_runs(const SweepSpec& sweep, const SweepOptions& options) {
  std::vector<const SweepRun*> mine;
  for (const auto& run : sweep.runs)
    if (run.index % options.shards == options.shard - 1) mine.push_back(&run);
  return mine;
}

/// One `--set` of a run, NAME=VALUE, and where it comes from in the sweep file.
struct Assignment {
  std::string text;
  OverrideSource source;
};

/// A run's overrides and then its seed, in the order run_sweep_entry() applies them.
std::vector<Assignment> assignments_of(const SweepSpec& sweep, const SweepRun& run) {
  std::vector<Assignment> list;
  for (std::size_t i = 0; i < run.overrides.size(); ++i) {
    const auto& [name, value] = run.overrides[i];
    list.push_back({name + "=" + value, i < run.sources.size()
                                            ? run.sources[i]
                                            : OverrideSource{run.location, run.location}});
  }
  if (!sweep.seed_parameter.empty())
    list.push_back({sweep.seed_parameter + "=" + std::to_string(run.seed),
                    {sweep.seed_parameter_location, sweep.seed_parameter_location}});
  return list;
}

/// The sweep file's settings on top of the diagram's: its solver keys and its `metrics:`
/// (a name the diagram has already is an error at the sweep file's entry).
void apply_sweep_settings(DiagramSpec& spec, const SweepSpec& sweep) {
  // The sweep's metrics read afresh from its file: YAML nodes must not be shared between the
  // threads of a sweep (yaml-cpp's node memory is not thread-safe), and a fresh read keeps
  // their places in the file for messages.
  std::vector<MetricSpec> metrics;
  if (!sweep.metrics.empty()) {
    std::ifstream in(sweep.file);
    std::stringstream text;
    text << in.rdbuf();
    metrics =
        read_metrics_section(load_yaml_document(text.str(), sweep.file)["metrics"], sweep.file);
  }
  for (const auto& metric : metrics) {
    for (const auto& existing : spec.metrics)
      if (existing.name == metric.name)
        throw DiagramError(metric.location, "the diagram has a metric '" + metric.name +
                                                "' already (at " + existing.location.str() +
                                                "); give this one another name");
    spec.metrics.push_back(metric);
  }
  for (const auto& key : sweep.solver_keys) {
    if (key == "method") spec.solver.method = sweep.solver.method;
    if (key == "rtol") spec.solver.rtol = sweep.solver.rtol;
    if (key == "atol") spec.solver.atol = sweep.solver.atol;
    if (key == "order") spec.solver.order = sweep.solver.order;
    if (key == "substeps") spec.solver.substeps = sweep.solver.substeps;
    if (key == "max_steps") spec.solver.max_steps = sweep.solver.max_steps;
  }
}

/// Gives `spec` YAML nodes of its own. A copied DiagramSpec shares its nodes with the original,
/// and apply_override() assigns to them, which yaml-cpp carries through to every handle of the
/// node. (Clone() drops the nodes' marks: compiler messages stay the same, but a location the
/// compiler takes from a node of the copy points at line 1.)
void unshare(DiagramSpec& spec) {
  for (auto& parameter : spec.parameters) parameter.value.reset(YAML::Clone(parameter.value));
  for (auto& block : spec.blocks) {
    block.parameters.reset(YAML::Clone(block.parameters));
    for (auto& inner : block.subsystem) unshare(inner);
  }
}

/// The bad input compiling `spec` reports, if any. Other failures are left to the run.
std::optional<DiagramError> compile_error(const DiagramSpec& spec) {
  try {
    compile(spec);
  } catch (const DiagramError& e) {
    return e;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

/// True if `message` says that the name of `assignment` does not exist (as opposed to a bad
/// value): the compiler reports a block parameter that is not declared as "... has no parameter
/// 'NAME'" (apply_override() reports unknown diagram parameters and blocks itself).
bool names_nothing(const std::string& message, const std::string& assignment) {
  const std::string name = assignment.substr(0, assignment.find('='));
  return message.find("no parameter '" + name.substr(name.rfind('.') + 1) + "'") !=
         std::string::npos;
}

using LocatedMessage = std::pair<SourceLocation, std::string>;

/// The bad overrides of one run, located in the sweep file. `base` is the loaded diagram; it is
/// not changed. Without errors this is one copy, the overrides and one compile; each error costs
/// a few compiles more, to find the override that caused it and then look past it.
std::vector<LocatedMessage> check_run(const DiagramSpec& base, const SweepSpec& sweep,
                                      const SweepRun& run) {
  const std::vector<Assignment> list = assignments_of(sweep, run);
  std::vector<bool> active(list.size(), true);
  std::vector<LocatedMessage> errors;
  // The base with the sweep's solver and the active overrides among the first `count`; an
  // override that apply_override() refuses is an error and is left out from then on.
  auto build = [&](std::size_t count) {
    DiagramSpec spec = base;
    unshare(spec);
    apply_sweep_settings(spec, sweep);
    for (std::size_t i = 0; i < count; ++i) {
      if (!active[i]) continue;
      try {
        apply_override(spec, list[i].text);
      } catch (const DiagramError& e) {
        errors.emplace_back(list[i].source.name, e.message());
        active[i] = false;
      }
    }
    return spec;
  };
  for (std::size_t attempt = 0; attempt <= list.size(); ++attempt) {
    std::optional<DiagramError> error = compile_error(build(list.size()));
    if (!error) break;
    // The compiler locates an error in an overridden value at its --set ...
    std::optional<std::size_t> culprit;
    for (std::size_t i = 0; i < list.size() && !culprit; ++i)
      if (active[i] && error->where().line == 0 && error->where().file == "--set " + list[i].text)
        culprit = i;
    // ... or in the diagram (where a `$name` refers to an overridden diagram parameter): then
    // it is the override whose addition makes the compile fail.
    if (!culprit && !compile_error(build(0))) {
      for (std::size_t k = 0; k < list.size() && !culprit; ++k) {
        if (!active[k]) continue;
        if (auto first = compile_error(build(k + 1))) {
          culprit = k;
          error = first;
        }
      }
    }
    if (!culprit) {
      errors.emplace_back(run.location, error->message());
      break;
    }
    const OverrideSource& source = list[*culprit].source;
    errors.emplace_back(
        names_nothing(error->message(), list[*culprit].text) ? source.name : source.value,
        error->message());
    active[*culprit] = false;
  }
  return errors;
}

/// Lower case, for names that must differ on case-insensitive file systems too.
std::string folded(std::string text) {
  for (char& ch : text)
    if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
  return text;
}

}  // namespace

std::vector<std::string> sweep_log_names(const SweepSpec& sweep) {
  std::vector<std::string> wanted;
  std::set<std::string> wanted_folded;
  for (const auto& run : sweep.runs) {
    std::string name = run.name;
    for (char& ch : name) {
      const bool kept = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') ||
                        (ch >= '0' && ch <= '9') || ch == '_' || ch == '.' || ch == '-';
      if (!kept) ch = '_';
    }
    if (name.empty()) name = "run" + std::to_string(run.index);
    wanted_folded.insert(folded(name));
    wanted.push_back(std::move(name));
  }
  // The first run of a name keeps it; later ones get the first free NAME_2, NAME_3, ... that
  // is no other run's name either.
  std::set<std::string> taken;
  std::vector<std::string> names;
  for (const auto& name : wanted) {
    std::string unique = name;
    for (int n = 2; taken.count(folded(unique)) > 0; ++n) {
      unique = name + "_" + std::to_string(n);
      if (wanted_folded.count(folded(unique)) > 0) unique = name;  // keep counting
    }
    taken.insert(folded(unique));
    names.push_back(std::move(unique));
  }
  return names;
}

std::vector<DiagramError> check_sweep(const SweepSpec& sweep, const SweepOptions& options) {
  // Loaded once; compiled here first, so that a broken base diagram is reported as itself.
  const DiagramSpec base = load_diagram_file(sweep.diagram);
  compile(base);
  std::vector<DiagramError> errors;
  std::set<std::string> seen;
  for (const SweepRun* run : shard_runs(sweep, options)) {
    for (const auto& [where, message] : check_run(base, sweep, *run))
      if (seen.insert(where.str() + "\n" + message).second)
        errors.emplace_back(where, "run " + run->name + ": " + message);
  }
  return errors;
}

SweepResult run_sweep_entry(const SweepSpec& sweep, const SweepRun& run,
                            const std::string& log_file) {
  SweepResult result;
  const auto start = std::chrono::steady_clock::now();
  try {
    // Each run loads its own copy: no YAML node is shared between threads.
    DiagramSpec spec = load_diagram_file(sweep.diagram);
    apply_sweep_settings(spec, sweep);
    for (const auto& assignment : assignments_of(sweep, run)) apply_override(spec, assignment.text);
    SimulatorOptions options;
    options.write_log = !log_file.empty();
    options.log_file = log_file;
    Simulator simulator(compile(spec), options);
    simulator.run();
    result.metrics = simulator.report();
    result.simulated_time = simulator.time();
    result.ok = true;
  } catch (const std::exception& e) {
    result.error = e.what();
  } catch (...) {
    result.error = "unknown exception";
  }
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

int run_sweep(const SweepSpec& sweep, const SweepOptions& options, const std::string& out) {
  // Compile once here first: it reports a broken base diagram before any thread starts, and
  // loads the diagram's plugins into the registry while nothing else reads it.
  // The metric columns come from the base diagram's report, so that every shard writes the
  // same header even when all of its runs fail.
  std::vector<std::string> metrics;
  {
    DiagramSpec base = load_diagram_file(sweep.diagram);
    apply_sweep_settings(base, sweep);
    SimulatorOptions quiet;
    quiet.write_log = false;
    Simulator probe(compile(base), quiet);
    probe.initialize();
    metrics = metric_columns(probe.report());
  }
  const std::vector<const SweepRun*> mine = shard_runs(sweep, options);
  // Each run's log has a file of its own, named the same whatever the jobs or shard.
  std::vector<std::string> logs(sweep.runs.size());
  if (options.log_format != "csv" && options.log_format != "mat")
    throw DiagramError({"--log-format " + options.log_format, 0, 0},
                       "the log format is csv or mat");
  if (!options.log_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options.log_dir, error);
    if (error)
      throw RuntimeFailure("cannot create the log directory '" + options.log_dir +
                           "': " + error.message());
    const std::vector<std::string> names = sweep_log_names(sweep);
    for (std::size_t i = 0; i < sweep.runs.size(); ++i)
      logs[i] =
          (std::filesystem::path(options.log_dir) / (names[i] + "." + options.log_format)).string();
  }
  std::vector<SweepResult> results(mine.size());
  std::atomic<std::size_t> next{0};
  std::mutex report_mutex;
  int done = 0;
  auto worker = [&] {
    for (std::size_t i = next++; i < mine.size(); i = next++) {
      results[i] = run_sweep_entry(sweep, *mine[i],
                                   logs[static_cast<std::size_t>(mine[i] - sweep.runs.data())]);
      const std::lock_guard<std::mutex> lock(report_mutex);
      ++done;
      if (options.on_done)
        options.on_done(*mine[i], results[i], done, static_cast<int>(mine.size()));
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(mine.size())));
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& thread : threads) thread.join();

  // Columns: the same for every shard, from the sweep file (overrides) and the base diagram
  // (metrics).
  std::vector<std::string> overrides;
  for (const auto& run : sweep.runs)
    for (const auto& [name, value] : run.overrides)
      if (std::find(overrides.begin(), overrides.end(), name) == overrides.end())
        overrides.push_back(name);
  std::ofstream csv(out, std::ios::binary);
  if (!csv) throw RuntimeFailure("cannot write '" + out + "'");
  csv << "run,name";
  for (const auto& label : sweep.label_columns) csv << "," << label;
  csv << ",seed,status,error,simulated_time";
  for (const auto& name : overrides) csv << "," << csv_field(name);
  for (const auto& name : metrics) csv << "," << csv_field(name);
  csv << "\n";
  int failed = 0;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const SweepRun& run = *mine[i];
    const SweepResult& result = results[i];
    failed += result.ok ? 0 : 1;
    csv << run.index << "," << csv_field(run.name);
    for (const auto& label : sweep.label_columns) {
      const auto it = run.labels.find(label);
      csv << "," << csv_field(it == run.labels.end() ? "" : it->second);
    }
    csv << "," << run.seed << "," << (result.ok ? "ok" : "failed") << "," << csv_field(result.error)
        << "," << (result.ok ? number_text(result.simulated_time) : "");
    for (const auto& name : overrides) {
      const auto it = std::find_if(run.overrides.begin(), run.overrides.end(),
                                   [&](const auto& o) { return o.first == name; });
      csv << "," << csv_field(it == run.overrides.end() ? "" : it->second);
    }
    std::vector<double> values;
    for (const auto& entry : result.metrics)
      values.insert(values.end(), entry.values.begin(), entry.values.end());
    for (std::size_t m = 0; m < metrics.size(); ++m)
      csv << "," << (result.ok && m < values.size() ? number_text(values[m]) : "");
    csv << "\n";
  }
  if (!csv) throw RuntimeFailure("cannot write '" + out + "'");
  return failed;
}

void merge_sweep_csv(const std::vector<std::string>& inputs, const std::string& out) {
  std::string header;
  std::vector<std::pair<long, std::string>> rows;
  for (const auto& input : inputs) {
    std::ifstream in(input, std::ios::binary);
    if (!in) throw DiagramError({input, 0, 0}, "cannot open the shard CSV");
    std::string first;
    std::getline(in, first);
    if (header.empty()) header = first;
    if (first != header)
      throw RuntimeFailure("'" + input + "' has other columns than '" + inputs.front() + "'");
    int number = 1;
    for (std::string line; std::getline(in, line);) {
      ++number;
      if (line.empty()) continue;
      long run = 0;
      const auto comma = line.find(',');
      const auto [end, error] = std::from_chars(line.data(), line.data() + comma, run);
      if (error != std::errc() || end != line.data() + comma)
        throw DiagramError({input, number, 1}, "not a row of a sweep CSV (no run number)");
      rows.emplace_back(run, line);
    }
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].first == rows[i - 1].first)
      throw RuntimeFailure("run " + std::to_string(rows[i].first) + " appears in two shards");
  std::ofstream csv(out, std::ios::binary);
  csv << header << "\n";
  for (const auto& row : rows) csv << row.second << "\n";
  if (!csv) throw RuntimeFailure("cannot write '" + out + "'");
}

}  // namespace tandem
