#pragma once
/// Writes logged signals to CSV as the run goes: header `t`, then `block.port` (width 1) or
/// `block.port[i]`. Numbers are printed in their shortest round-trip form, so the same run
/// gives the same bytes. The step loop only copies a row of raw doubles into a preallocated
/// queue (RowQueue, at most kQueueBytes); a writer thread formats the rows and writes them. If
/// the writer falls behind, the loop waits for room; rows are never dropped. Rows reach the
/// file only whole, through a DurableFile: an interrupted or killed run leaves no torn row,
/// and the file takes its name only when closed. Whenever it has nothing queued, the writer
/// hands the rows it formatted to the kernel, so that a crash of the process (a plugin's
/// segfault) keeps every row up to the last whole step: the fatal-signal handler waits for the
/// writer to catch up and renames the partial file (open_logs.hpp).

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "tandem/embed/compiled_diagram.hpp"
#include "tandem/embed/durable_file.hpp"
#include "tandem/embed/log_writer.hpp"
#include "tandem/embed/open_logs.hpp"

namespace tandem {

/// A CSV file of logged signals.
class CsvLogger final : public LogWriter {
 public:
  /// Opens `path` and writes the header. Throws RuntimeFailure if it cannot be opened.
  CsvLogger(const std::string& path, const std::vector<LoggedSignal>& signals);
  ~CsvLogger() override;
  CsvLogger(const CsvLogger&) = delete;
  CsvLogger& operator=(const CsvLogger&) = delete;

  /// Memory of the queue between the step loop and the writer thread (at least 256 rows).
  static constexpr std::size_t kQueueBytes = 4 << 20;

  /// Queues one row at time t (s) from the signal buffer; waits if the queue is full. Throws
  /// RuntimeFailure naming the file if the writer thread could not write.
  void write(double t, const double* signals) override;
  /// Flushes and closes; safe to call twice. Returns false if the file could not be completed
  /// (disk full, I/O error).
  bool close() override;
  std::string failure() const override { return failure_; }
  /// The file written.
  const std::string& path() const override { return path_; }

 private:
  /// The writer thread: formats queued rows until the queue is empty and closing_ is set.
  void write_rows();
  /// Writes the rows formatted so far (pending_) to the file and counts them in open_log_.
  void write_pending();
  /// Formats one queued row (t, then the logged values) into row_; returns its length.
  std::size_t format_row(const double* row);

  std::string path_;
  std::vector<LoggedSignal> signals_;
  std::vector<char> row_;
  std::vector<char> pending_;  ///< whole rows not yet written (preallocated)
  std::size_t pending_size_ = 0;
  std::size_t pending_rows_ = 0;    ///< rows in pending_
  double pending_last_time_ = 0.0;  ///< t of the last of them
  std::unique_ptr<DurableFile> file_;
  std::unique_ptr<OpenLog> open_log_;  ///< what a fatal-signal handler sees of this log
  std::unique_ptr<class RowQueue> queue_;
  std::atomic<bool> closing_{false};
  std::atomic<bool> failed_{false};  ///< the writer could not write; failure_ says why
  std::string failure_;
  std::thread writer_;
};

}  // namespace tandem
