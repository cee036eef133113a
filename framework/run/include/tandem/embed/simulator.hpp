#pragma once
/// The simulator: runs a compiled diagram at its base rate. Each major step computes the
/// outputs of the blocks whose rate hits, logs, runs discrete updates, then integrates the
/// continuous states over the step with the chosen solver while discrete outputs are held.
/// Nothing is allocated on the heap after construction, except by libmatio when a MAT log
/// writes a full chunk of rows (once every kMatLogChunkRows steps).

#include <cstdint>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tandem/context.hpp"
#include "tandem/embed/compiled_diagram.hpp"
#include "tandem/embed/event_log.hpp"
#include "tandem/embed/realtime_pacer.hpp"
#include "tandem/embed/solver.hpp"
#include "tandem/report.hpp"

namespace tandem {

class LogWriter;
class ScopeBuffer;
class SignalRecorder;
class TickSchedule;
struct ScheduledCall;

/// Options of one run that are not part of the diagram.
struct SimulatorOptions {
  /// Overrides the diagram's log file when not empty. A name ending in `.mat` is a MATLAB MAT
  /// file (MatLogger), any other CSV (CsvLogger).
  std::string log_file;
  bool write_log = true;  ///< false: ignore the diagram's `log:` section
  bool realtime = false;  ///< pace major steps to the wall clock (RealtimePacer)
  OverrunPolicy overrun = OverrunPolicy::kContinue;  ///< what a paced run does with a late step
  /// A live view of the run (the scope), not owned; it must outlive the run. When set, t = 0
  /// and every major step push one frame into it: t, then the values of `scope_signals` in
  /// order (so its frame width is 1 + their total width). A full buffer drops the frame and
  /// counts it; the step never waits for the reader.
  ScopeBuffer* scope = nullptr;
  std::vector<LoggedSignal> scope_signals;  ///< what a scope frame holds (find_signal())
  /// Each scope frame ends with two more values: the number of events so far and the located
  /// time of the latest (s; 0 before the first), for the scope to mark them.
  bool scope_events = false;
  /// Rows kept in memory as well as (or instead of) a log, for an embedder (not owned; it must
  /// outlive the run): t = 0 and every major step write one row of its signals into it.
  SignalRecorder* recorder = nullptr;
  /// An embedder's own interruption (Python's Ctrl-C): run() calls it with
  /// `stop_check_context` before every `stop_check_interval`-th step; a non-zero result, the
  /// signal it stands for (SIGINT), ends the run there as interruption_signal() would.
  int (*stop_check)(void* context) = nullptr;
  void* stop_check_context = nullptr;
  int stop_check_interval = 256;
  /// Minor steps (RK stages, implicit residuals) compute every continuous block, not only
  /// those the derivatives and zero-crossing functions depend on, and a multistep solver
  /// restarts at every change of a held output. The results of a fixed-step solver are the
  /// same bytes either way; this is the reference the tests compare the pruned schedule with.
  bool minor_steps_compute_all = false;
  /// Runs of scalar gains, signed sums and functions of one variable (Block::scalar_operation)
  /// are computed by one kernel, a call of the step loop instead of one per block, which keeps
  /// the value flowing down a chain of them in a register: the same operations in the same
  /// order, so the same bytes. False: every block is called; the reference the tests compare
  /// the kernels with.
  bool fuse_scalar_blocks = true;
};

/// Runs one compiled diagram. Construction allocates everything; initialize() and step()
/// do not allocate (but see MatLogger for a MAT log). Compile once, run many: a compiled
/// diagram may be shared by any number of runs, on any threads, each Simulator owning its
/// blocks, context, solver, log and metrics.
class Simulator final : public ContinuousSystem {
 public:
  /// A run of `diagram`, which it owns, with the blocks the compiler built.
  explicit Simulator(CompiledDiagram diagram, SimulatorOptions options = {});
  /// A run of a diagram shared with other runs: with `run`'s blocks and settings (a run with
  /// overrides, instantiate()), else with blocks of its own built as the diagram was compiled.
  explicit Simulator(std::shared_ptr<const CompiledDiagram> diagram, SimulatorOptions options = {},
                     std::optional<RunInstance> run = std::nullopt);
  ~Simulator() override;
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Sets initial states, computes the outputs at t = 0 and logs them.
  void initialize();
  /// Advances one base step: discrete updates, integration, then outputs and log at the new
  /// time. Throws RuntimeFailure on a solver failure or a non-finite signal.
  void step();
  /// initialize() (if not done) and step() until the diagram's duration is reached.
  void run();
  /// Steps until time() >= t (s).
  void advance_to(double t);
  /// Flushes and closes the log; throws RuntimeFailure if it could not be written completely.
  /// The destructor closes it too (without throwing).
  void finish();

  /// Current time, s.
  double time() const { return point_.time; }
  /// Current major step index.
  std::int64_t tick() const { return tick_; }
  /// Number of major steps for the diagram's duration.
  std::int64_t total_ticks() const { return total_ticks_; }
  /// Value of output `block.port`; throws DiagramError if there is no such output.
  Context::ConstVector signal(const std::string& block_port) const;
  /// Current value of a logged signal.
  Context::ConstVector value(const LoggedSignal& signal) const {
    return {signals_.data() + signal.offset, signal.width};
  }
  /// Whether the run is paced to the wall clock (SimulatorOptions::realtime).
  bool paced() const { return pacer_ != nullptr; }
  /// The log file the run writes ("" if it writes none).
  const std::string& log_path() const { return log_path_; }
  /// Pacing figures; all zero unless the run is paced (SimulatorOptions::realtime).
  PacingStatistics pacing() const { return pacer_ ? pacer_->statistics() : PacingStatistics{}; }
  /// True if a block asked to end the run before its duration.
  bool stopped_early() const { return point_.stop_requested; }
  /// Whether run() ended early because the process was asked to stop (interruption.hpp).
  bool interrupted() const { return interruption_ != 0; }
  /// The signal that interrupted run() (SIGINT, SIGTERM), 0 if it was not interrupted.
  int interruption() const { return interruption_; }
  /// The results blocks report (Block::report), collected now. A name reported by two blocks
  /// is prefixed with each block's name.
  Report report() const;
  /// Number of times the solver was reset at a discontinuity of held inputs.
  std::int64_t solver_resets() const { return solver_resets_; }
  /// What the solver did so far (all zero without continuous states).
  SolverStatistics solver_statistics() const {
    return solver_ ? solver_->statistics() : SolverStatistics{};
  }
  const CompiledDiagram& diagram() const { return diagram_; }
  /// The settings this run was made with (the diagram's, or the run's with its overrides).
  const DiagramSpec& settings() const { return *settings_; }

  /// The events (located zero crossings) of the run so far.
  const EventLog& events() const { return events_; }

  /// Evaluates the continuous part at (t, x) and writes xdot; called by the solver.
  /// Returns false if a derivative is not finite.
  bool evaluate_derivatives(double t, const double* x, double* xdot) override;
  /// Computes the continuous outputs at (t, x) and the blocks' zero-crossing functions into g.
  bool evaluate_crossings(double t, const double* x, double* g) override;

 private:
  /// Everything the constructors share, once blocks_ and settings_ are set.
  void set_up();
  /// Rethrows the exception being handled as a RuntimeFailure naming block `b`, its type, the
  /// hook (`output`, `update`, ...) and the simulated time: a block's code, a plugin's say, may
  /// throw anything.
  [[noreturn]] void block_failed(int b, const char* hook) const;
  /// Rethrows a failure of the solver over a step that began at t (s): as the failure of the
  /// block whose code threw or whose value was not finite inside it, else at t.
  [[noreturn]] void solver_failed(const RuntimeFailure& failure, double t) const;
  /// Runs the output() of every call in `calls` that hits the current tick.
  void compute_outputs(const std::vector<ScheduledCall>& calls);
  void push_scope_frame();
  void check_finite() const;
  /// The block whose output holds signal-buffer element `offset`.
  int block_of_signal(int offset) const;
  bool held_inputs_changed();
  /// Integrates the continuous states to t_next, finding and handling the events on the way.
  void integrate_with_events(double t_next);
  /// The crossings between the functions' values `before` and `after` into crossed_; returns
  /// whether there is one.
  bool find_crossings(const double* before, const double* after);
  /// Handles the crossings in crossed_ at time t (the state is there): the blocks' handlers,
  /// the event log, the chattering bound, and the solver restarted.
  void apply_events(double t, int& events_in_tick);
  /// Block::settle of every block with zero crossings, the continuous outputs computed first.
  void settle_modes();

  std::shared_ptr<const CompiledDiagram> shared_;
  const CompiledDiagram& diagram_;
  SimulatorOptions options_;
  BlockInstances own_blocks_;         ///< the run's own blocks, unless it uses the prototypes
  std::vector<const Block*> blocks_;  ///< the blocks run, as CompiledDiagram::blocks
  std::optional<DiagramSpec> own_settings_;
  const DiagramSpec* settings_ = nullptr;
  std::vector<double> signals_;
  std::vector<double> state_;
  std::vector<double> derivative_;
  std::vector<double> discrete_state_;
  std::vector<double> held_snapshot_;
  std::vector<Span> spans_;
  std::vector<Context> contexts_;
  std::unique_ptr<TickSchedule> schedule_;        ///< what runs at each tick
  std::vector<std::pair<int, int>> held_ranges_;  ///< (offset, width) of discrete outputs
  /// Whether the solver must be restarted when held inputs jump (then they are compared).
  bool compare_held_inputs_ = false;
  /// The first derivative evaluation of a step reuses the continuous outputs of the major step
  /// before it (a fixed-step solver's first stage is at that time and state, the held inputs
  /// are the same): when no block on the minor steps keeps a mode (update()) and no events are
  /// watched. The same bytes either way; one stage's outputs fewer per step.
  bool reuse_major_outputs_ = false;
  bool major_outputs_current_ = false;  ///< the outputs are those of the state at major_time_
  double major_time_ = 0.0;
  int nonfinite_block_ = -1;
  int interruption_ = 0;  ///< the signal that ended run(), or 0
  /// A block whose code threw inside the solver's callback, and what it threw (rethrown once
  /// the solver has returned).
  int throwing_block_ = -1;
  std::exception_ptr block_exception_;
  EvaluationPoint point_;
  std::unique_ptr<Solver> solver_;
  std::unique_ptr<LogWriter> logger_;
  std::string log_path_;
  std::int64_t tick_ = 0;
  std::int64_t total_ticks_ = 0;
  std::int64_t solver_resets_ = 0;
  bool initialized_ = false;
  std::unique_ptr<RealtimePacer> pacer_;  ///< set when the run is paced

  /// A block with zero-crossing functions: its index, and where its functions are in g.
  struct EventBlock {
    int index = 0;
    int offset = 0;
    int count = 0;
  };
  std::vector<EventBlock> event_blocks_;
  int crossing_count_ = 0;                         ///< functions of all event blocks
  std::vector<CrossingDirection> directions_;      ///< of each function
  std::vector<int> function_block_;                ///< index into event_blocks_ of each function
  std::vector<double> g_start_, g_end_, g_trial_;  ///< the functions at a step's ends, a trial
  std::vector<double> g_last_;                     ///< at the end of the previous tick
  bool g_last_valid_ = false;
  std::vector<int> crossed_;     ///< +1/-1/0 per function, for the handlers
  std::vector<double> x_start_;  ///< the state where the step began, for re-integration
  EventLog events_;
};

}  // namespace tandem
