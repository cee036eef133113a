#pragma once
/// The CSV logs being written in the process, as a fatal-signal handler sees them: after a
/// crash (a plugin's segfault) it waits for their writer threads to write every row queued to
/// them, renames each partial file to its crash name and says where the rows are. Everything
/// here that the handler calls is async-signal-safe: atomics, nanosleep, rename(2) and fixed
/// buffers filled when the log was opened.

#include <atomic>
#include <cstdint>
#include <string>

namespace tandem {

/// One open log, registered while its writer runs (at most kMaxOpenLogs at once; more are
/// written all the same, without a crash report).
struct OpenLog {
  static constexpr int kPathBytes = 4096;
  char partial[kPathBytes] = {};  ///< where the rows are written (FILE.partial)
  char crashed[kPathBytes] = {};  ///< where a crash leaves them: FILE with `.crashed` before its
                                  ///< extension (run.csv -> run.crashed.csv)
  /// Rows published by the step loop (the queue's count), and rows handed to write(2) by the
  /// writer thread: equal once every row queued has reached the kernel (a crash keeps them).
  const std::atomic<std::uint64_t>* published = nullptr;
  std::atomic<std::uint64_t> written{0};
  std::atomic<double> last_time{0.0};  ///< t of the last row written (s)
  std::atomic<bool> failed{false};     ///< the writer could not write: no more rows come
};

/// Registers and unregisters an open log (its writer thread's lifetime).
void register_open_log(OpenLog* log) noexcept;
void unregister_open_log(OpenLog* log) noexcept;

/// For a fatal-signal handler: waits (nanosleep) at most `timeout_ms` until every open log has
/// written all its published rows (or failed), then renames each log's partial file to its
/// crash name and calls `report(context, log, where, whole)`: `where` the file that holds the
/// rows (the crash name, or the partial file if it could not be renamed, or a device written
/// in place), `whole` false if its writer did not catch up in time (the rows written so far
/// are there all the same). Async-signal-safe.
void save_open_logs_after_crash(int timeout_ms,
                                void (*report)(void*, const OpenLog&, const char*, bool),
                                void* context) noexcept;

/// FILE's crash name: `.crashed` inserted before its extension (`run.csv` -> `run.crashed.csv`,
/// `logs/run` -> `logs/run.crashed`).
std::string crashed_log_name(const std::string& path);

}  // namespace tandem
