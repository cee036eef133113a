#pragma once
/// Pacing of a run to the wall clock: each major step is due when the wall clock, counted from
/// the start of the run, reaches the step's simulated time. The pacer sleeps until then
/// (clock_nanosleep on CLOCK_MONOTONIC, an absolute deadline), measures how late it woke, and
/// applies an overrun policy to a step computed after it was due. Nothing allocates after
/// construction.

#include <cstdint>
#include <string>

#include "tandem/embed/latency_histogram.hpp"

namespace tandem {

/// What the pacer does with a step that was computed after it was due.
enum class OverrunPolicy {
  kContinue,  ///< run the next steps without sleeping until the run has caught up (a burst)
  kSkip,      ///< drop the missed periods: sleep to the next period boundary, later by as many
              ///< whole periods as were missed (simulated time then lags the wall clock)
  kAbort,     ///< end the run with a RuntimeFailure
};

/// "continue", "skip" or "abort".
const char* overrun_policy_name(OverrunPolicy policy);
/// The policy named `name` ("continue", "skip", "abort"); throws std::invalid_argument otherwise.
OverrunPolicy overrun_policy_from_name(const std::string& name);

/// How well a paced run kept to the wall clock (durations in s). A step is due when the wall
/// clock reaches its simulated time (plus the periods skipped); computing it later is an
/// overrun. The wake-up latency is how long after its deadline the sleeping loop woke.
struct PacingStatistics {
  std::int64_t steps = 0;
  std::int64_t overruns = 0;         ///< steps computed after they were due
  std::int64_t skipped_periods = 0;  ///< periods dropped by OverrunPolicy::kSkip
  double max_lateness = 0.0;         ///< how late the latest overrun was
  double max_compute = 0.0;          ///< longest computation of one step
  double max_wake_jitter = 0.0;      ///< latest wake-up after a deadline (the maximum latency)
  std::int64_t wakeups = 0;  ///< steps that slept to a deadline (kSkip: overruns too): the samples
  double wake_p50 = 0.0;     ///< wake-up latency percentiles (1 µs resolution)
  double wake_p99 = 0.0;
  double wake_p999 = 0.0;
  OverrunPolicy policy = OverrunPolicy::kContinue;
};

/// Paces major steps of base period `step` (s) to CLOCK_MONOTONIC. Call start() when
/// simulated time 0 is now, begin_step() before computing a step and end_step() after, with the
/// simulated time the step reached.
class RealtimePacer {
 public:
  RealtimePacer(double step, OverrunPolicy policy);

  /// Anchors simulated time 0 to the wall clock now and forgets earlier statistics.
  void start();
  /// Notes the wall-clock start of a step's computation.
  void begin_step();
  /// Counts the step that reached simulated time `time` (s) and sleeps until it is due; on an
  /// overrun applies the policy (kAbort throws RuntimeFailure, naming the time and lateness).
  void end_step(double time);

  /// The figures so far, percentiles included (computed from the histogram when called).
  PacingStatistics statistics() const;

 private:
  std::int64_t period_ns_;
  OverrunPolicy policy_;
  std::int64_t start_ns_ = 0;
  std::int64_t step_start_ns_ = 0;
  PacingStatistics statistics_;
  LatencyHistogram wake_latency_;
};

}  // namespace tandem
