#pragma once
// `tandem sweep`: runs a sweep file, or merges shard CSVs.

#include <string>
#include <vector>

/// Command-line options of `tandem sweep`.
struct SweepCommandOptions {
  std::string sweep_file;
  std::string out;
  int jobs = 0;                    ///< 0 = all cores
  std::string shard;               ///< "K/N", or "" for the whole sweep
  std::vector<std::string> merge;  ///< shard CSVs to merge instead of running
  std::string log_dir;             ///< each run's log to LOG_DIR/<run name>.csv, or "" for none
  std::string log_format = "csv";  ///< "csv" or "mat": the logs' format (and extension)
};

/// Runs the sweep (or the merge); prints progress to stdout. Every run's overrides are checked
/// (compiled) before the first run starts: bad ones are printed to stderr, each at its place in
/// the sweep file, and nothing runs. Returns the exit code: 0 when every run succeeded, 1 when
/// some failed (their rows say why), 2 on bad input.
int sweep_command(const SweepCommandOptions& options);
