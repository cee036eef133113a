#pragma once
// `tandem sweep`: runs a sweep file, or merges shard CSVs.

#include <string>
#include <vector>

/// Command-line options of `tandem sweep`.
struct SweepCommandOptions {
  std::string sweep_file;
  std::string out;
  int jobs = 0;                    ///< 0 = all cores
  std::string shard;               ///< "K/N", "slurm", or "" for the whole sweep
  int shards = 0;                  ///< N of --shard slurm (--shards N)
  int shard_base = 0;              ///< the first task id of --shard slurm (0 or 1)
  bool resume = false;             ///< keep the finished rows of an interrupted sweep
  bool isolate = false;            ///< each run in a child process
  std::vector<std::string> merge;  ///< shard CSVs to merge instead of running
  std::string log_dir;             ///< each run's log to LOG_DIR/<run name>.csv, or "" for none
  std::string log_format = "csv";  ///< "csv" or "mat": the logs' format (and extension)
};

/// Runs the sweep (or the merge); prints progress to stdout. Every run's overrides are checked
/// (compiled) before the first run starts: bad ones are printed to stderr, each at its place in
/// the sweep file, and nothing runs. Returns the exit code: 0 when every run succeeded, 1 when
/// some failed (their rows say why), 2 on bad input, 130/143 when SIGINT/SIGTERM interrupted it
/// (the finished rows stay in OUT.partial; --resume runs the others).
int sweep_command(const SweepCommandOptions& options);
