#pragma once
/// Files written so that nothing half-written ever stands under the target's name, and so that
/// every failure of the system (a full disk, an I/O error) is reported with the path and the
/// system's reason: the bytes go to `PATH.partial` beside the target, which is locked while it
/// is written (a second writer of the same file is refused), and commit() flushes, fsyncs and
/// renames it over the target. A target that exists and is not a regular file (a device such
/// as /dev/stdout, a pipe) is written in place instead, its errors reported all the same.

#include <cstddef>
#include <string>

namespace tandem {

/// One file being written (a log, a sweep's rows). Not copyable; not thread-safe.
class DurableFile {
 public:
  /// Creates and locks `path`.partial. Throws RuntimeFailure naming the file if it cannot be
  /// created, or if another process holds the lock (another run writing the same file).
  explicit DurableFile(std::string path);
  /// Without commit(), removes the partial file: nothing of an abandoned write is left.
  ~DurableFile();
  DurableFile(const DurableFile&) = delete;
  DurableFile& operator=(const DurableFile&) = delete;

  /// Appends `size` bytes (all of them, retrying short writes). Throws RuntimeFailure with the
  /// path and the system's reason.
  void write(const char* data, std::size_t size);
  /// Flushes to the disk, renames the partial file to the target and syncs the folder. Throws
  /// RuntimeFailure on any failure (the partial file is then removed). Safe to call twice.
  void commit();
  /// Commits, or returns false instead of throwing.
  bool try_commit() noexcept;

  const std::string& path() const { return path_; }
  const std::string& partial_path() const { return partial_; }

 private:
  std::string path_;
  std::string partial_;
  int fd_ = -1;
  bool committed_ = false;
  bool in_place_ = false;  ///< the target is not a regular file (a device, a pipe)
};

/// Writes `content` to `path` durably (a DurableFile written at once). Throws RuntimeFailure.
void write_file_durably(const std::string& path, const std::string& content);

}  // namespace tandem
