#include "tandem/durable_file.hpp"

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

DurableFile::DurableFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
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
  fd_ = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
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
