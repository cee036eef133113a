#pragma once
/// Errors tandem reports to its users: bad input (exit code 2) and failures while running (1).

#include <stdexcept>
#include <string>

namespace tandem {

/// A position in a diagram file; line and column are 1-based, 0 when unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  /// "FILE:LINE:COL", or as much of it as is known.
  std::string str() const;
};

/// Bad input: a diagram, parameter or argument that cannot be accepted. The message is
/// formatted as `FILE:LINE:COL: error: MESSAGE` by `what()`.
class DiagramError : public std::runtime_error {
 public:
  DiagramError(SourceLocation where, const std::string& message);

  const SourceLocation& where() const { return where_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

/// A failure while the diagram runs: solver error, non-finite signal, I/O error of a log.
class RuntimeFailure : public std::runtime_error {
 public:
  explicit RuntimeFailure(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tandem
