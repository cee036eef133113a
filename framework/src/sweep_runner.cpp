// Running a sweep: runs on worker threads, rows written in run order, shards, merging.

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "tandem/compiler.hpp"
#include "tandem/loader.hpp"
#include "tandem/simulator.hpp"
#include "tandem/sweep.hpp"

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

}  // namespace

SweepResult run_sweep_entry(const SweepSpec& sweep, const SweepRun& run) {
  SweepResult result;
  const auto start = std::chrono::steady_clock::now();
  try {
    // Each run loads its own copy: no YAML node is shared between threads.
    DiagramSpec spec = load_diagram_file(sweep.diagram);
    for (const auto& key : sweep.solver_keys) {
      if (key == "method") spec.solver.method = sweep.solver.method;
      if (key == "rtol") spec.solver.rtol = sweep.solver.rtol;
      if (key == "atol") spec.solver.atol = sweep.solver.atol;
      if (key == "order") spec.solver.order = sweep.solver.order;
      if (key == "substeps") spec.solver.substeps = sweep.solver.substeps;
      if (key == "max_steps") spec.solver.max_steps = sweep.solver.max_steps;
    }
    for (const auto& [name, value] : run.overrides) apply_override(spec, name + "=" + value);
    if (!sweep.seed_parameter.empty())
      apply_override(spec, sweep.seed_parameter + "=" + std::to_string(run.seed));
    SimulatorOptions options;
    options.write_log = false;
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
    SimulatorOptions quiet;
    quiet.write_log = false;
    Simulator probe(compile(base), quiet);
    probe.initialize();
    metrics = metric_columns(probe.report());
  }
  std::vector<const SweepRun*> mine;
  for (const auto& run : sweep.runs)
    if (run.index % options.shards == options.shard - 1) mine.push_back(&run);
  std::vector<SweepResult> results(mine.size());
  std::atomic<std::size_t> next{0};
  std::mutex report_mutex;
  int done = 0;
  auto worker = [&] {
    for (std::size_t i = next++; i < mine.size(); i = next++) {
      results[i] = run_sweep_entry(sweep, *mine[i]);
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
