#pragma once
/// Files written so that nothing half-written ever stands under the target's name, and so that
/// every failure of the system (a full disk, an I/O error) is reported with the path and the
/// system's reason: the bytes go to `PATH.partial` beside the target, which is locked while it
/// is written (a second writer of the same file is refused), and commit() flushes, fsyncs and
/// renames it over the target. A target that exists and is not a regular file (a device such
/// as /dev/stdout, a pipe) is written in place instead, its errors reported all the same.

#include <cstddef>
#include <cstdint>
#include <string>

namespace tandem {

/// One file being written (a log, a sweep's rows). Not copyable; not thread-safe.
class DurableFile {
 public:
  /// Creates and locks `path`.partial. Throws RuntimeFailure naming the file if it cannot be
  /// created, or if another process holds the lock (another run writing the same file).
  explicit DurableFile(std::string path);
  /// How the constructor treats what an earlier writer left in `path`.partial.
  enum class Existing { discard, keep };
  /// As above; with Existing::keep, the partial file's bytes stay and writes append to them
  /// (a resumed sweep: contents() reads them, truncate() cuts a torn tail).
  DurableFile(std::string path, Existing existing);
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
  /// Flushes what was written so far to the disk (fsync). Throws RuntimeFailure.
  void sync();
  /// The bytes of the partial file as they are now ("" for a target written in place).
  std::string contents() const;
  /// Cuts the partial file to `size` bytes; writes go on from there.
  void truncate(std::size_t size);
  /// Commits `content` instead of what was written: it goes to `PATH.partial.final`, synced
  /// and renamed over the target, and only then is the partial file removed, so that a crash
  /// leaves either the partial file as it was or the complete target. For a target written in
  /// place, `content` is written after what was written already.
  void commit_replacing(const std::string& content);
  /// Closes without committing and leaves the partial file on disk (with what was written), for
  /// an interrupted sweep to resume from. Safe after commit() (does nothing).
  void keep_partial() noexcept;
  /// True if the target is a device or a pipe, written in place (no partial file).
  bool in_place() const { return in_place_; }

  const std::string& path() const { return path_; }
  const std::string& partial_path() const { return partial_; }

 private:
  std::string path_;
  std::string partial_;
  int fd_ = -1;
  bool committed_ = false;
  bool in_place_ = false;  ///< the target is not a regular file (a device, a pipe)
  /// Bytes written so far, and how many of them when the kernel was last asked to write out.
  std::uint64_t written_ = 0, written_back_ = 0;
};

/// Writes `content` to `path` durably (a DurableFile written at once). Throws RuntimeFailure.
void write_file_durably(const std::string& path, const std::string& content);

}  // namespace tandem
