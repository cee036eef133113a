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

#include "tandem/embed/diagram_spec.hpp"
#include "tandem/embed/sweep_spec.hpp"
#include "tandem/report.hpp"

namespace tandem {

/// The outcome of one run.
struct SweepResult {
  bool ok = false;
  bool interrupted = false;  ///< stopped by SIGINT/SIGTERM (interruption.hpp): row `interrupted`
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
  /// Keep the rows of runs that an earlier, interrupted sweep with the same `out` finished (in
  /// OUT.partial, or in a complete OUT) and run only the others. They must be this sweep's:
  /// OUT.partial's first line its fingerprint (the sweep file's and the diagram's bytes), a
  /// complete OUT newer than those files, and every row with this sweep's header, run names,
  /// seeds and overrides (else DiagramError saying what differs; nothing is written).
  bool resume = false;
  /// Each run in a child process of its own (fork), its row sent back through a pipe: a run
  /// that crashes (a plugin's segfault) fails with "killed by SIGSEGV" and the sweep goes on.
  bool isolate = false;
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

/// What run_sweep() did.
struct SweepOutcome {
  int failed = 0;       ///< rows with status `failed` (kept ones included)
  int kept = 0;         ///< rows taken over from an earlier sweep (--resume)
  int ran = 0;          ///< runs run now (finished or interrupted)
  int interrupted = 0;  ///< runs stopped by a signal, and runs not started because of it
  int complete = 0;     ///< finished rows (ok or failed) of this shard in the file
  int signal = 0;       ///< the signal that interrupted the sweep, or 0
};

/// The first line of a shard's CSV (only with --shard, so that an unsharded sweep and a merge
/// write plain CSV): `# tandem sweep FINGERPRINT runs=N shard=K/M`, FINGERPRINT the FNV-1a hash
/// of the sweep file's bytes (16 hex digits), N the sweep's run count.
std::string sweep_shard_line(const SweepSpec& sweep, int shard, int shards);

/// Runs the runs of `options`' shard on `jobs` threads and writes the CSV to `out`: each
/// finished run's row is appended whole and synced to OUT.partial (a DurableFile: a second
/// sweep writing the same `out` is refused) as it completes; at the end the rows are written in
/// run order and renamed to `out`. Interrupted by SIGINT/SIGTERM, no new run starts, the runs
/// under way stop at their step (rows `interrupted`) and OUT.partial stays, for --resume.
/// Returns the number of failed runs.
int run_sweep(const SweepSpec& sweep, const SweepOptions& options, const std::string& out,
              SweepOutcome* outcome = nullptr);

/// Joins shard CSVs into one, rows in run order, written durably. Checks that the shards are
/// of one sweep (same `# tandem sweep` line but the shard, same header), that every run of
/// the sweep is there exactly once and that every row is whole; else DiagramError naming each
/// missing run (`run 17 is missing (shard 5/18)`) or bad row (`shard.csv:12: a row cut short`).
/// Throws RuntimeFailure when `out` cannot be written.
void merge_sweep_csv(const std::vector<std::string>& inputs, const std::string& out);

}  // namespace tandem
