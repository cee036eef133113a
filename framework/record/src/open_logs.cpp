// The registry of open CSV logs for a fatal-signal handler (open_logs.hpp): a fixed table of
// atomic pointers, so that the handler reads it without a lock and without allocating.

#include "tandem/embed/open_logs.hpp"

#include <cstdio>
#include <ctime>
#include <filesystem>

namespace tandem {
namespace {

constexpr int kMaxOpenLogs = 64;
std::atomic<OpenLog*> open_logs[kMaxOpenLogs];

bool caught_up(const OpenLog& log) {
  return log.failed.load() ||
         (log.published != nullptr && log.written.load() == log.published->load());
}

}  // namespace

void register_open_log(OpenLog* log) noexcept {
  for (auto& slot : open_logs) {
    OpenLog* empty = nullptr;
    if (slot.compare_exchange_strong(empty, log)) return;
  }
}

void unregister_open_log(OpenLog* log) noexcept {
  for (auto& slot : open_logs) {
    OpenLog* mine = log;
    if (slot.compare_exchange_strong(mine, nullptr)) return;
  }
}

void save_open_logs_after_crash(int timeout_ms,
                                void (*report)(void*, const OpenLog&, const char*, bool),
                                void* context) noexcept {
  // The crashed thread publishes no more rows; the writer threads still run and drain theirs.
  for (int waited = 0; waited < timeout_ms; ++waited) {
    bool all = true;
    for (auto& slot : open_logs)
      if (const OpenLog* log = slot.load(); log != nullptr && !caught_up(*log)) all = false;
    if (all) break;
    const timespec millisecond{0, 1000000};
    nanosleep(&millisecond, nullptr);
  }
  for (auto& slot : open_logs) {
    const OpenLog* log = slot.load();
    if (log == nullptr) continue;
    // Under a name of its own: the next run of the same log would start its partial file anew.
    const bool renamed = log->crashed[0] != 0 && std::rename(log->partial, log->crashed) == 0;
    report(context, *log, renamed ? log->crashed : log->partial, caught_up(*log));
  }
}

std::string crashed_log_name(const std::string& path) {
  const std::filesystem::path file(path);
  const std::string extension = file.extension().string();
  std::filesystem::path crashed = file;
  crashed.replace_filename(file.stem().string() + ".crashed" + extension);
  return crashed.string();
}

}  // namespace tandem
