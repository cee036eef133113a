// Running a sweep: the shard's runs on worker threads, each finished row appended and synced to
// OUT.partial as it comes (so that a crash loses no finished run), and the rows in run order in
// OUT once all are done. The functions of sweep.hpp are documented there.

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "isolated_run.hpp"
#include "sweep_detail.hpp"
#include "sweep_fingerprint.hpp"
#include "sweep_resume.hpp"
#include "sweep_table.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/durable_file.hpp"
#include "tandem/embed/interruption.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/simulator.hpp"
#include "tandem/embed/sweep.hpp"
#include "tandem/embed/sweep_model.hpp"

namespace tandem {
namespace {

/// Lower case, for names that must differ on case-insensitive file systems too.
std::string folded(std::string text) {
  for (char& ch : text)
    if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
  return text;
}

}  // namespace

std::vector<const SweepRun*> sweep_detail::shard_runs(const SweepSpec& sweep,
                                                      const SweepOptions& options) {
  std::vector<const SweepRun*> mine;
  for (const auto& run : sweep.runs)
    if (run.index % options.shards == options.shard - 1) mine.push_back(&run);
  return mine;
}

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

SweepResult run_sweep_entry(const SweepSpec& sweep, const SweepRun& run,
                            const std::string& log_file) {
  return SweepModel(sweep).run(run, log_file);
}

int run_sweep(const SweepSpec& sweep, const SweepOptions& options, const std::string& out,
              SweepOutcome* outcome_out) {
  // Compile once here first: it reports a broken base diagram before any thread starts, and
  // loads the diagram's plugins into the registry while nothing else reads it.
  // The metric columns come from the base diagram's report, so that every shard writes the
  // same header even when all of its runs fail.
  sweep_detail::Columns columns;
  sweep_detail::SweepFingerprint fingerprint;
  {
    // Nothing is written yet, and nothing polls while a large diagram compiles: the tandem
    // command's signal handlers end the process at once.
    const InterruptionPhase compiling("compiling the sweep's diagram; nothing was written");
    DiagramSpec base = load_diagram_file(sweep.diagram);
    fingerprint = sweep_detail::sweep_fingerprint(sweep, base);
    apply_sweep_settings(base, sweep);
    SimulatorOptions quiet;
    quiet.write_log = false;
    Simulator probe(compile(base), quiet);
    probe.initialize();
    columns.metrics = sweep_detail::metric_columns(probe.report());
  }
  for (const auto& run : sweep.runs)
    for (const auto& [name, value] : run.overrides)
      if (std::find(columns.overrides.begin(), columns.overrides.end(), name) ==
          columns.overrides.end())
        columns.overrides.push_back(name);
  const std::vector<const SweepRun*> mine = sweep_detail::shard_runs(sweep, options);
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

  // A shard's CSV starts with the line that tells --merge which sweep and shard it is.
  const std::string header =
      (options.shards > 1 ? sweep_shard_line(sweep, options.shard, options.shards) + "\n" : "") +
      sweep_detail::header_text(sweep, columns);
  const std::size_t status_field = 3 + sweep.label_columns.size();

  SweepOutcome outcome;
  DurableFile file(out,
                   options.resume ? DurableFile::Existing::keep : DurableFile::Existing::discard);
  sweep_detail::FinishedRows finished =
      options.resume && !file.in_place()
          ? sweep_detail::read_finished_rows(
                file, out, {sweep, columns, fingerprint, header, status_field, mine})
          : sweep_detail::FinishedRows(mine.size());
  outcome.kept = finished.kept;
  std::vector<std::optional<std::string>>& rows = finished.rows;  // finished rows (ok or failed)
  std::vector<bool>& failed = finished.failed;
  if (finished.partial_end == 0) {
    file.truncate(0);
    // OUT.partial starts with what its rows are of, for a later --resume to check; OUT is
    // written without it (plain CSV).
    if (!file.in_place()) {
      const std::string line = fingerprint.line();
      file.write(line.data(), line.size());
    }
    file.write(header.data(), header.size());
    for (const auto& row : rows)
      if (row) file.write(row->data(), row->size());
  } else {
    file.truncate(finished.partial_end);  // a row cut short by a crash goes
  }
  file.sync();

  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < mine.size(); ++i)
    if (!rows[i]) todo.push_back(i);
  // Loaded once, compiled once per structure and shared by the threads (a forked child of
  // --isolate compiles in its own process: what it compiles dies with it).
  const SweepModel model(sweep);
  std::atomic<std::size_t> next{0};
  std::mutex report_mutex;
  std::exception_ptr write_failure;
  std::atomic<bool> stop{false};
  int done = 0;
  auto worker = [&] {
    for (std::size_t t = next++; t < todo.size(); t = next++) {
      if (stop || interruption_signal() != 0) break;
      const std::size_t i = todo[t];
      const std::string& log = logs[static_cast<std::size_t>(mine[i] - sweep.runs.data())];
      const SweepResult result = options.isolate ? sweep_detail::run_isolated(model, *mine[i], log)
                                                 : model.run(*mine[i], log);
      std::string row = sweep_detail::row_text(sweep, columns, *mine[i], result);
      const std::lock_guard<std::mutex> lock(report_mutex);
      ++outcome.ran;
      if (!file.in_place() && !stop) {
        // Whole and synced: a crash from now on keeps this row.
        try {
          file.write(row.data(), row.size());
          file.sync();
        } catch (...) {
          write_failure = std::current_exception();
          stop = true;
        }
      }
      if (result.interrupted) {
        ++outcome.interrupted;
      } else {
        rows[i] = std::move(row);
        failed[i] = !result.ok;
      }
      ++done;
      if (options.on_done) options.on_done(*mine[i], result, done, static_cast<int>(todo.size()));
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& thread : threads) thread.join();
  if (write_failure) {
    file.keep_partial();
    std::rethrow_exception(write_failure);
  }

  for (std::size_t i = 0; i < mine.size(); ++i) {
    outcome.complete += rows[i] ? 1 : 0;
    outcome.failed += rows[i] && failed[i] ? 1 : 0;
  }
  outcome.signal = interruption_signal();
  if (outcome.complete < static_cast<int>(mine.size())) {
    // Interrupted: the finished rows stay in OUT.partial for --resume.
    outcome.interrupted = static_cast<int>(mine.size()) - outcome.complete;
    file.keep_partial();
  } else {
    std::string content = file.in_place() ? "" : header;
    for (const auto& row : rows) content += *row;
    file.commit_replacing(content);
  }
  if (outcome_out != nullptr) *outcome_out = outcome;
  return outcome.failed;
}

}  // namespace tandem
