#include "sweep_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <thread>

#include "output_guard.hpp"
#include "tandem/embed/interruption.hpp"
#include "tandem/embed/sweep.hpp"
#include "tandem/error.hpp"

namespace {

/// "12:34" for a number of seconds.
std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return fmt::format("{}:{:02d}", s / 60, s % 60);
}

}  // namespace

int sweep_command(const SweepCommandOptions& options) {
  if (options.out.empty())
    throw tandem::DiagramError({"tandem sweep", 0, 0}, "--out FILE.csv is required");
  if (!options.merge.empty()) {
    // Written whole (a signal is answered once it is): a merge is short.
    const tandem::InterruptionPhase merging(nullptr);
    tandem::merge_sweep_csv(options.merge, options.out);
    fmt::print("merged {} files into {}\n", options.merge.size(), options.out);
    const int signal = tandem::interruption_signal();
    return signal == 0 ? 0 : tandem::interruption_exit_code(signal);
  }
  // Loading the sweep and checking every run write nothing: a signal ends the process at once.
  std::optional<tandem::InterruptionPhase> loading(
      std::in_place, "loading and checking the sweep; nothing was written");
  if (options.sweep_file.empty())
    throw tandem::DiagramError({"tandem sweep", 0, 0}, "give a sweep file, or --merge FILES");
  const tandem::SweepSpec sweep = tandem::load_sweep(options.sweep_file);
  tandem::refuse_overwrite({options.out, "--out"}, {{options.sweep_file, "the sweep file"},
                                                    {sweep.diagram, "the sweep's diagram"}});
  tandem::SweepOptions run_options;
  run_options.jobs =
      options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  if (options.shard == "slurm") {
    // K from the job array's task id (SLURM_ARRAY_TASK_ID = K - 1 + --shard-base), N from
    // --shards: a task resubmitted alone (sbatch --array=5) still knows the sweep's N.
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    char* end = nullptr;
    const long task = id == nullptr ? -1 : std::strtol(id, &end, 10);
    if (id == nullptr || *id == 0 || *end != 0)
      throw tandem::DiagramError({"--shard slurm", 0, 0},
                                 "SLURM_ARRAY_TASK_ID is not set (not a task of a job array: "
                                 "sbatch --array=0-N-1)");
    if (options.shards < 1)
      throw tandem::DiagramError({"--shard slurm", 0, 0},
                                 "give the sweep's shard count with --shards N");
    const long k = task - options.shard_base + 1;
    if (k < 1 || k > options.shards)
      throw tandem::DiagramError(
          {"--shard slurm", 0, 0},
          fmt::format("SLURM_ARRAY_TASK_ID={} is not a shard of --shards {} (task ids {}..{})",
                      task, options.shards, options.shard_base,
                      options.shards - 1 + options.shard_base));
    run_options.shard = static_cast<int>(k);
    run_options.shards = options.shards;
  } else if (!options.shard.empty()) {
    int k = 0, n = 0;
    char extra = 0;
    if (std::sscanf(options.shard.c_str(), "%d/%d%c", &k, &n, &extra) != 2 || n < 1 || k < 1 ||
        k > n)
      throw tandem::DiagramError({"--shard " + options.shard, 0, 0},
                                 "expected K/N with 1 <= K <= N, e.g. --shard 2/8");
    run_options.shard = k;
    run_options.shards = n;
  }
  run_options.log_dir = options.log_dir;
  // A --log-dir that is a file (or under one) is bad input, found before any run.
  if (!options.log_dir.empty()) {
    std::error_code error;
    for (std::filesystem::path folder = options.log_dir; !folder.empty();
         folder = folder.parent_path()) {
      if (std::filesystem::exists(folder, error) && !std::filesystem::is_directory(folder, error))
        throw tandem::DiagramError({"--log-dir " + options.log_dir, 0, 0},
                                   "'" + folder.string() + "' is a file, not a folder");
      if (folder == folder.parent_path()) break;
    }
  }
  run_options.log_format = options.log_format;
  run_options.resume = options.resume;
  run_options.isolate = options.isolate;
  // Every run's overrides, compiled before anything runs: a misspelt name or a bad value is
  // bad input of the sweep file, not a failed run.
  const std::vector<tandem::DiagramError> errors = tandem::check_sweep(sweep, run_options);
  if (!errors.empty()) {
    for (const auto& error : errors) fmt::print(stderr, "{}\n", error.what());
    return 2;
  }
  const bool terminal = isatty(STDOUT_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  int failed_so_far = 0;
  // Runs done, failed so far, elapsed and remaining time: a bar redrawn in place on a terminal,
  // a line per run otherwise (logs of batch jobs).
  run_options.on_done = [&](const tandem::SweepRun& run, const tandem::SweepResult& result,
                            int done, int total) {
    // An interrupted run is not a failed one: it is run again by --resume.
    failed_so_far += result.ok || result.interrupted ? 0 : 1;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double left = elapsed / done * (total - done);
    const std::string status = fmt::format("{}/{}  {} failed  {} elapsed, {} left", done, total,
                                           failed_so_far, clock_text(elapsed), clock_text(left));
    if (terminal) {
      const int width = 30, filled = width * done / total;
      fmt::print("\r[{}{}] {}  ", std::string(filled, '#'), std::string(width - filled, ' '),
                 status);
      if (done == total) fmt::print("\n");
    } else {
      fmt::print("run {}  {} {} ({:.2f} s){}\n", status, run.name,
                 result.ok            ? "ok"
                 : result.interrupted ? "interrupted"
                                      : "failed",
                 result.wall_time, result.ok || result.interrupted ? "" : ": " + result.error);
    }
    std::fflush(stdout);
  };
  tandem::SweepOutcome outcome;
  // From OUT.partial's creation on, a signal only asks: no new run starts, the rows are kept.
  loading.emplace(nullptr);
  const int failed = tandem::run_sweep(sweep, run_options, options.out, &outcome);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Resuming a sweep that had finished runs nothing: say so, not "interrupted".
  const std::string kept =
      outcome.kept == 0 ? ""
      : outcome.ran == 0
          ? fmt::format(" (all {} kept from the earlier sweep: nothing was left to run)",
                        outcome.kept)
          : fmt::format(" ({} kept from the interrupted sweep)", outcome.kept);
  if (outcome.interrupted > 0) {
    if (terminal) fmt::print("\n");
    const int signal = outcome.signal != 0 ? outcome.signal : SIGINT;
    fmt::print(stderr,
               "tandem: sweep interrupted by {}: {} finished rows kept in {}.partial{}, {} runs "
               "left; run the same command with --resume to run only those\n",
               signal == SIGTERM ? "SIGTERM" : "SIGINT", outcome.complete, options.out, kept,
               outcome.interrupted);
    return tandem::interruption_exit_code(signal);
  }
  fmt::print("{}: {} runs{}, {} failed, {:.1f} s on {} jobs; rows in {}\n", options.sweep_file,
             outcome.complete, kept, failed, wall, run_options.jobs, options.out);
  if (outcome.signal != 0) return tandem::interruption_exit_code(outcome.signal);
  return failed == 0 ? 0 : 1;
}
