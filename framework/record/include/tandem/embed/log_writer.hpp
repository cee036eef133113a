#pragma once
/// The log of a run: one row per major step (the time, then every signal of the diagram's
/// `log:` section), written as the run goes. CsvLogger writes CSV, MatLogger a MATLAB MAT file;
/// open_log_writer() picks one by the file's extension.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tandem/embed/compiled_diagram.hpp"

namespace tandem {

/// Where the rows of a run go. write() is called once per major step and must not allocate
/// (see each implementation for what it does when its buffers fill).
class LogWriter {
 public:
  virtual ~LogWriter() = default;
  /// Appends one row at time t (s): the logged signals' values, read from the signal buffer.
  /// Throws RuntimeFailure naming the file if it cannot be written.
  virtual void write(double t, const double* signals) = 0;
  /// Writes what is pending and closes the file; safe to call twice, never throws. Returns
  /// false if the file could not be completed (disk full, I/O error).
  virtual bool close() = 0;
  /// Why close() returned false, with the system's reason where there is one ("" if it did
  /// not fail).
  virtual std::string failure() const { return ""; }
  /// The file written.
  virtual const std::string& path() const = 0;
};

/// The units of a log's columns where the blocks declare them, `t=s; table.pose[0]=rad; ...`
/// (column names as in a CSV header), or "" if no signal's unit is known: a CSV log has it as
/// its first line (`# units: ...`), a MAT log as the text variable `tandem_units`.
std::string log_units(const std::vector<LoggedSignal>& signals);

/// True if `path` names a MAT file: it ends in `.mat` (any case).
bool is_mat_log_path(const std::string& path);

/// Opens the log of `diagram` at `path`: a MatLogger if is_mat_log_path(path), else a
/// CsvLogger. `settings` are the run's (a MAT file's header names its solver and parameters).
/// `expected_rows` is the number of rows the run will write (it sizes the memory of a MAT file
/// that has to be written at the end). Throws RuntimeFailure if the file cannot be created.
std::unique_ptr<LogWriter> open_log_writer(const std::string& path, const CompiledDiagram& diagram,
                                           const DiagramSpec& settings, std::int64_t expected_rows);

}  // namespace tandem
