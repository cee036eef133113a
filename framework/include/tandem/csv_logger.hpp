#pragma once
/// Writes logged signals to CSV as the run goes: header `t`, then `block.port` (width 1) or
/// `block.port[i]`. Numbers are printed in their shortest round-trip form, so the same run
/// gives the same bytes. Rows are formatted into a preallocated buffer (no allocation per row)
/// and reach the file only whole, through a DurableFile: an interrupted or killed run leaves
/// no torn row, and the file takes its name only when closed.

#include <memory>
#include <string>
#include <vector>

#include "tandem/compiled_diagram.hpp"
#include "tandem/durable_file.hpp"
#include "tandem/log_writer.hpp"

namespace tandem {

/// A CSV file of logged signals.
class CsvLogger final : public LogWriter {
 public:
  /// Opens `path` and writes the header. Throws RuntimeFailure if it cannot be opened.
  CsvLogger(const std::string& path, const std::vector<LoggedSignal>& signals);
  ~CsvLogger() override;
  CsvLogger(const CsvLogger&) = delete;
  CsvLogger& operator=(const CsvLogger&) = delete;

  /// Appends one row at time t (s) from the signal buffer.
  void write(double t, const double* signals) override;
  /// Flushes and closes; safe to call twice. Returns false if the file could not be completed
  /// (disk full, I/O error).
  bool close() override;
  /// The file written.
  const std::string& path() const override { return path_; }

 private:
  std::string path_;
  std::vector<LoggedSignal> signals_;
  std::vector<char> row_;
  std::vector<char> pending_;  ///< whole rows not yet written (preallocated)
  std::size_t pending_size_ = 0;
  std::unique_ptr<DurableFile> file_;
};

}  // namespace tandem
