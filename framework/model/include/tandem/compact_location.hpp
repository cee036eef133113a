#pragma once
/// A SourceLocation in 16 bytes, for the locations a compiled diagram keeps for every block and
/// parameter: a std::string file name per location cost a heap block each (the file name of a
/// diagram is rarely short enough for the string's own buffer), the same name every time.

#include <string>

#include "tandem/error.hpp"

namespace tandem {

/// Where something was written, with its file name stored once per process (interned: the
/// names are few, the diagram files and `--set`s of a run, and are never freed). Cheap to copy;
/// expanded to a SourceLocation only for a message.
class CompactLocation {
 public:
  /// Nowhere (line 0, no file).
  CompactLocation() = default;
  /// `where`, its file name interned. Thread-safe.
  explicit CompactLocation(const SourceLocation& where);

  /// The full location, for a message or a caller that wants a SourceLocation.
  SourceLocation expanded() const;
  /// The file name ("" if none).
  const std::string& file() const;
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  const std::string* file_ = nullptr;  ///< the interned name; nullptr for ""
  int line_ = 0, column_ = 0;
};

}  // namespace tandem
