#include "tandem/embed/durable_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "tandem/error.hpp"

namespace tandem {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path, int error) {
  throw RuntimeFailure("cannot " + what + " '" + path + "': " + std::strerror(error));
}

}  // namespace

DurableFile::DurableFile(std::string path) : DurableFile(std::move(path), Existing::discard) {}

DurableFile::DurableFile(std::string path, Existing existing)
    : path_(std::move(path)), partial_(path_ + ".partial") {
  struct stat target {};
  if (::stat(path_.c_str(), &target) == 0 && !S_ISREG(target.st_mode)) {
    // A device, a pipe or a terminal (/dev/stdout, /dev/full, a FIFO): written in place, never
    // replaced by a rename; its errors are still every write's.
    in_place_ = true;
    partial_ = path_;
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) fail("write", path_, errno);
    return;
  }
  fd_ = ::open(partial_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("write", path_, errno);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw RuntimeFailure("'" + path_ + "' is being written by another run (its partial file '" +
                           partial_ + "' is locked); give this run another file");
    fail("lock", partial_, error);
  }
  if (existing == Existing::keep) {
    if (::lseek(fd_, 0, SEEK_END) < 0) fail("write", path_, errno);
    return;
  }
  // Ours now: whatever an earlier, interrupted writer left in it goes.
  if (::ftruncate(fd_, 0) != 0) fail("write", path_, errno);
}

DurableFile::~DurableFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    if (!committed_ && !in_place_) ::unlink(partial_.c_str());
  }
}

void DurableFile::write(const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd_, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      fail("write", path_, errno);
    }
    data += written;
    size -= static_cast<std::size_t>(written);
    written_ += static_cast<std::uint64_t>(written);
  }
  // A large file (a Figure 8 log is 27 MB) goes to the disk while it is written: the kernel is
  // asked to start writing out each 1 MiB as it fills, without waiting for it, so that the
  // fsync of commit() waits only for the last part instead of the whole file.
  constexpr std::uint64_t kWritebackBytes = 1u << 20;  // a 60 s log of 3 MB: fsync 2 -> 0.5 ms
  if (!in_place_ && written_ - written_back_ >= kWritebackBytes) {
    ::sync_file_range(fd_, 0, 0, SYNC_FILE_RANGE_WRITE);  // every dirty page, not waiting
    written_back_ = written_;
  }
}

void DurableFile::commit() {
  if (committed_) return;
  if (in_place_) {
    committed_ = true;
    const int closed = ::close(fd_);
    fd_ = -1;
    if (closed != 0) fail("write", path_, errno);
    return;
  }
  if (::fsync(fd_) != 0) fail("write", path_, errno);
  if (::rename(partial_.c_str(), path_.c_str()) != 0) fail("write", path_, errno);
  committed_ = true;
  // The rename itself is durable only once the folder is synced.
  std::string folder = std::filesystem::path(path_).parent_path().string();
  if (folder.empty()) folder = ".";
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  ::close(fd_);
  fd_ = -1;
}

void DurableFile::sync() {
  if (!in_place_ && fd_ >= 0 && ::fsync(fd_) != 0) fail("write", path_, errno);
}

std::string DurableFile::contents() const {
  std::string text;
  if (in_place_ || fd_ < 0) return text;
  char buffer[65536];
  for (off_t offset = 0;;) {
    const ssize_t got = ::pread(fd_, buffer, sizeof buffer, offset);
    if (got < 0) {
      if (errno == EINTR) continue;
      fail("read", partial_, errno);
    }
    if (got == 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
    offset += got;
  }
  return text;
}

void DurableFile::truncate(std::size_t size) {
  if (in_place_) return;
  if (::ftruncate(fd_, static_cast<off_t>(size)) != 0 ||
      ::lseek(fd_, static_cast<off_t>(size), SEEK_SET) < 0)
    fail("write", path_, errno);
}

void DurableFile::commit_replacing(const std::string& content) {
  if (committed_) return;
  if (in_place_) {
    write(content.data(), content.size());
    commit();
    return;
  }
  const std::string final_path = partial_ + ".final";
  const int fd = ::open(final_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("write", path_, errno);
  const char* data = content.data();
  std::size_t size = content.size();
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      ::unlink(final_path.c_str());
      fail("write", path_, error);
    }
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int error = errno;
    ::unlink(final_path.c_str());
    fail("write", path_, error);
  }
  if (::rename(final_path.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    ::unlink(final_path.c_str());
    fail("write", path_, error);
  }
  committed_ = true;
  std::string folder = std::filesystem::path(path_).parent_path().string();
  if (folder.empty()) folder = ".";
  ::unlink(partial_.c_str());
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  ::close(fd_);
  fd_ = -1;
}

void DurableFile::keep_partial() noexcept {
  if (fd_ < 0 || committed_) return;
  ::fsync(fd_);
  ::close(fd_);
  fd_ = -1;
}

bool DurableFile::try_commit() noexcept {
  try {
    commit();
    return true;
  } catch (...) {
    return false;
  }
}

void write_file_durably(const std::string& path, const std::string& content) {
  DurableFile file(path);
  file.write(content.data(), content.size());
  file.commit();
}

}  // namespace tandem
