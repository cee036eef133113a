#pragma once
/// Sweeps: many runs of one diagram, each with its own `--set` overrides and seed, run in
/// parallel and written one row per run to CSV. A sweep file names the base diagram and either
/// a grid of parameter values, a list of runs, or a study (subjects x conditions x trials with
/// per-subject parameters drawn from seeded distributions, conditions in a balanced Latin
/// square). Same sweep file: same runs, same seeds, same rows, whatever the job count or shard.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "tandem/diagram_spec.hpp"
#include "tandem/report.hpp"

namespace tandem {

/// Where one override of a run comes from in the sweep file: its name (a grid key, a key of a
/// run's or condition's `set:`, a subject parameter) and its value (the grid's list entry, the
/// `set:` value, the distribution it is drawn from).
struct OverrideSource {
  SourceLocation name;
  SourceLocation value;
};

/// One run of a sweep.
struct SweepRun {
  int index = 0;           ///< 0-based position in the sweep; rows are written in this order
  std::string name;        ///< e.g. "s03_WPRA_t2"
  std::uint64_t seed = 0;  ///< given to the diagram parameter `seed_parameter`, if any
  std::vector<std::pair<std::string, std::string>> overrides;  ///< NAME, VALUE (YAML text)
  std::vector<OverrideSource> sources;        ///< where each override comes from (as `overrides`)
  std::map<std::string, std::string> labels;  ///< study bookkeeping: subject, condition, ...
  SourceLocation location;  ///< the run's entry in `runs:`, or the `grid:` or `study:`
};

/// A sweep file, expanded into its runs.
struct SweepSpec {
  std::string file;
  std::string diagram;         ///< path of the base diagram (resolved against the sweep file)
  std::string seed_parameter;  ///< diagram parameter that receives each run's seed ("" = none)
  SourceLocation seed_parameter_location;
  SolverSpec solver;                     ///< solver settings given by the sweep file
  std::vector<std::string> solver_keys;  ///< which of them it gives (the rest stay the diagram's)
  std::vector<std::string> label_columns;
  /// The sweep file's own `metrics:`, measured in every run on top of the diagram's (as read
  /// when the sweep was loaded, to check it; each run reads them afresh from the file).
  std::vector<MetricSpec> metrics;
  std::vector<SweepRun> runs;
};

/// Loads a sweep file. Errors are DiagramErrors with file:line:col.
SweepSpec load_sweep(const std::string& path);

/// The outcome of one run.
struct SweepResult {
  bool ok = false;
  std::string error;
  Report metrics;
  double simulated_time = 0.0;  ///< s
  double wall_time = 0.0;       ///< s
};

/// Runs one run of the sweep (loads, overrides, compiles, simulates). The signals of the
/// diagram's `log:` section go to `log_file`, as `tandem run --log` writes them (a MAT file if
/// it ends in `.mat`, else CSV); no log when it is empty. Failures are returned, not thrown.
SweepResult run_sweep_entry(const SweepSpec& sweep, const SweepRun& run,
                            const std::string& log_file = "");

/// The name of each run's log (indexed like `sweep.runs`, without `.csv` or `.mat`): SweepRun::name
/// with every character outside [A-Za-z0-9_.-] replaced by '_', made unique (ignoring case) by
/// suffixes _2, _3, ... on the later runs. The same whatever the shard.
std::vector<std::string> sweep_log_names(const SweepSpec& sweep);

/// Options of a sweep execution.
struct SweepOptions {
  int jobs = 1;
  int shard = 1;        ///< K of --shard K/N (1-based)
  int shards = 1;       ///< N
  std::string log_dir;  ///< each run's log goes to LOG_DIR/<name>.csv (created); "" = no logs
  /// The logs' format: "csv" (LOG_DIR/<name>.csv) or "mat" (LOG_DIR/<name>.mat, MATLAB).
  std::string log_format = "csv";
  /// Called after each run (from the thread that finished it, serialised by the runner).
  std::function<void(const SweepRun&, const SweepResult&, int done, int total)> on_done;
};

/// Checks every run of `options`' shard without simulating it: the base diagram is loaded
/// once, and a copy of it overridden and compiled for each run as run_sweep_entry() does. Returns
/// the errors in run order, each located in the sweep file at the entry that gave the bad override
/// (its key for a name that does not exist, else its value) with the message "run NAME: <the
/// compiler's message>"; an error that several runs share (same place, same message) once, with the
/// first of them. Empty if every run compiles.
std::vector<DiagramError> check_sweep(const SweepSpec& sweep, const SweepOptions& options);

/// Runs the runs of `options`' shard on `jobs` threads and writes the CSV to `out`.
/// Returns the number of failed runs.
int run_sweep(const SweepSpec& sweep, const SweepOptions& options, const std::string& out);

/// Joins shard CSVs (same header) into one, rows in run order. Throws RuntimeFailure.
void merge_sweep_csv(const std::vector<std::string>& inputs, const std::string& out);

}  // namespace tandem
