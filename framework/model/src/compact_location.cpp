#include "tandem/compact_location.hpp"

#include <mutex>
#include <unordered_set>

namespace tandem {

namespace {

/// The process's file names: an element of an unordered_set keeps its address when the set
/// grows, so a CompactLocation may point at it for good.
const std::string* interned(const std::string& name) {
  // A compile interns the same name for every block: the last one found is kept per thread,
  // which spares the lock and the hash (a compile is one thread; runs of a sweep are several).
  thread_local const std::string* last = nullptr;
  if (last != nullptr && *last == name) return last;
  static std::mutex mutex;
  // Never destroyed, so that a location expanded during the exit is still good.
  static auto* const names = new std::unordered_set<std::string>;
  const std::lock_guard<std::mutex> lock(mutex);
  last = &*names->insert(name).first;
  return last;
}

const std::string kNoFile;

}  // namespace

CompactLocation::CompactLocation(const SourceLocation& where)
    : file_(where.file.empty() ? nullptr : interned(where.file)),
      line_(where.line),
      column_(where.column) {}

SourceLocation CompactLocation::expanded() const { return {file(), line_, column_}; }

const std::string& CompactLocation::file() const { return file_ != nullptr ? *file_ : kNoFile; }

}  // namespace tandem
