#include "tandem/embed/realtime_pacer.hpp"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <stdexcept>

#include "tandem/error.hpp"
#include "tandem/parameter_declaration.hpp"

namespace tandem {

namespace {
std::int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1000000000LL + now.tv_nsec;
}

void sleep_until(std::int64_t deadline_ns) {
  const timespec wake{static_cast<time_t>(deadline_ns / 1000000000LL),
                      static_cast<long>(deadline_ns % 1000000000LL)};
  // Restarted after a signal handler ran (EINTR): the deadline is absolute.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
  }
}
}  // namespace

const char* overrun_policy_name(OverrunPolicy policy) {
  switch (policy) {
    case OverrunPolicy::kContinue:
      return "continue";
    case OverrunPolicy::kSkip:
      return "skip";
    case OverrunPolicy::kAbort:
      return "abort";
  }
  return "?";
}

OverrunPolicy overrun_policy_from_name(const std::string& name) {
  for (const auto policy : {OverrunPolicy::kContinue, OverrunPolicy::kSkip, OverrunPolicy::kAbort})
    if (name == overrun_policy_name(policy)) return policy;
  throw std::invalid_argument("unknown overrun policy '" + name +
                              "' (expected continue, skip or abort)");
}

RealtimePacer::RealtimePacer(double step, OverrunPolicy policy)
    : period_ns_(std::max<std::int64_t>(1, std::llround(step * 1e9))), policy_(policy) {
  statistics_.policy = policy;
}

void RealtimePacer::start() {
  statistics_ = PacingStatistics{};
  statistics_.policy = policy_;
  wake_latency_.clear();
  start_ns_ = monotonic_ns();
}

void RealtimePacer::begin_step() { step_start_ns_ = monotonic_ns(); }

void RealtimePacer::end_step(double time) {
  std::int64_t due =
      start_ns_ + std::llround(time * 1e9) + statistics_.skipped_periods * period_ns_;
  const std::int64_t computed = monotonic_ns();
  ++statistics_.steps;
  statistics_.max_compute = std::max(statistics_.max_compute, 1e-9 * (computed - step_start_ns_));
  if (computed > due) {
    ++statistics_.overruns;
    const std::int64_t late = computed - due;
    statistics_.max_lateness = std::max(statistics_.max_lateness, 1e-9 * late);
    if (policy_ == OverrunPolicy::kAbort)
      throw RuntimeFailure("the step to t = " + format_number(time) + " s was computed " +
                           format_number(std::round(1e-3 * static_cast<double>(late))) +
                           " us after it was due (overrun policy abort)");
    if (policy_ == OverrunPolicy::kContinue) return;
    // kSkip: the missed periods are dropped; this step is due at the next boundary.
    const std::int64_t missed = late / period_ns_ + 1;
    statistics_.skipped_periods += missed;
    due += missed * period_ns_;
  }
  sleep_until(due);
  const std::int64_t woke = monotonic_ns();
  ++statistics_.wakeups;
  wake_latency_.record(woke - due);
  statistics_.max_wake_jitter = std::max(statistics_.max_wake_jitter, 1e-9 * (woke - due));
}

PacingStatistics RealtimePacer::statistics() const {
  PacingStatistics result = statistics_;
  result.wake_p50 = wake_latency_.percentile(0.50);
  result.wake_p99 = wake_latency_.percentile(0.99);
  result.wake_p999 = wake_latency_.percentile(0.999);
  return result;
}

}  // namespace tandem
