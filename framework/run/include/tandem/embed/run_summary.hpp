#pragma once
/// What one run did, gathered once by the framework and rendered two ways: as the lines
/// `tandem run` prints and as the JSON of `tandem run --summary`. Each figure is written here
/// and nowhere else.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tandem/embed/compiled_diagram.hpp"
#include "tandem/embed/realtime_pacer.hpp"
#include "tandem/embed/realtime_scheduling.hpp"
#include "tandem/embed/solver.hpp"
#include "tandem/report.hpp"

namespace tandem {

class Simulator;

/// What the live scope sent (tandem run --scope), counted by its server.
struct ScopeFigures {
  std::int64_t samples = 0;  ///< frames the run pushed
  std::int64_t sent = 0;     ///< points sent to pages
  std::int64_t batches = 0;
  std::int64_t pages = 0;
  std::int64_t dropped = 0;  ///< frames dropped because the buffer was full
};

/// One event of the run as the summary lists it.
struct EventSummary {
  std::string block;      ///< the block's name
  std::string function;   ///< its zero-crossing function's name
  double time = 0.0;      ///< s, as located
  std::string direction;  ///< "rising" or "falling"
};

/// The summary of one run (see the file comment).
struct RunSummary {
  std::string diagram;  ///< the diagram's name
  std::string file;     ///< its file
  std::int64_t steps = 0;
  double simulated_time = 0.0;  ///< s
  double wall_time = 0.0;       ///< s
  double duration = 0.0;        ///< the diagram's duration, s
  std::string solver;           ///< the method
  int continuous_states = 0;
  std::int64_t solver_restarts = 0;  ///< at held-input changes
  SolverStatistics solver_work;
  std::string log_file;  ///< the log written, "" for none
  std::size_t logged_signals = 0;
  std::optional<PacingStatistics> pacing;        ///< a paced run's
  std::optional<RealtimeScheduling> scheduling;  ///< with --rt-priority
  std::optional<ScopeFigures> scope;             ///< with --scope
  bool stopped_early = false;                    ///< a block ended the run
  std::string interrupted;                       ///< "SIGINT" or "SIGTERM" if it was
  Report metrics;
  std::vector<std::pair<std::string, std::vector<double>>> final_values;  ///< logged signals
  std::int64_t event_count = 0;      ///< events of the run (located zero crossings)
  std::vector<EventSummary> events;  ///< the first EventLog::kCapacity of them
  /// The diagram and block parameters the run had, evaluated (evaluated_parameters.hpp): in
  /// the JSON only (`diagram_parameters`, `block_parameters`, `formulas`). Empty for a run
  /// with blocks of its own on a shared compiled diagram (a sweep's), whose values are its own.
  std::vector<EvaluatedParameter> parameters;

  /// Simulated time over wall time (0 when no time passed).
  double realtime_factor() const { return wall_time > 0 ? simulated_time / wall_time : 0.0; }
  /// The lines `tandem run` prints, each ending in a line break.
  std::string text() const;
  /// The JSON object of `--summary`, indented by two, with a final line break.
  std::string json() const;
};

/// The summary of the run `simulator` made in `wall_time` s; `log_written` whether its log was
/// written (not --no-log).
RunSummary summarize(const Simulator& simulator, double wall_time, bool log_written);

/// The log file a run of `settings` writes: `given` (--log) if not empty, else the diagram's
/// `log: file:`, else `NAME.csv`.
std::string log_file_of(const std::string& diagram_name, const std::string& diagram_log_file,
                        const std::string& given = "");

}  // namespace tandem
