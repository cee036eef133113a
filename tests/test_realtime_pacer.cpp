// The pacing of --realtime: the latency histogram's percentiles against counted samples, the
// pacer's deadlines against the wall clock, and its overrun policies on a step made late on
// purpose.

#include <gtest/gtest.h>
#include <time.h>

#include <chrono>
#include <string>

#include "tandem/embed/latency_histogram.hpp"
#include "tandem/embed/realtime_pacer.hpp"
#include "tandem/error.hpp"

namespace {

using tandem::LatencyHistogram;
using tandem::OverrunPolicy;
using tandem::RealtimePacer;

void busy_for(std::chrono::microseconds duration) {
  const auto until = std::chrono::steady_clock::now() + duration;
  while (std::chrono::steady_clock::now() < until) {
  }
}

TEST(LatencyHistogram, PercentilesAreTheUpperEdgesOfTheBinsOfTheRankedSamples) {
  LatencyHistogram histogram(100, 1000);  // 1 us bins to 100 us
  for (int us = 0; us < 1000; ++us) histogram.record(us < 990 ? 10500 : 20500);  // 10.5, 20.5 us
  EXPECT_EQ(histogram.count(), 1000);
  EXPECT_DOUBLE_EQ(histogram.percentile(0.5), 11e-6);      // the bin [10, 11) us
  EXPECT_DOUBLE_EQ(histogram.percentile(0.99), 11e-6);     // the 990th sample is the last at 10.5
  EXPECT_DOUBLE_EQ(histogram.percentile(0.999), 20.5e-6);  // bin [20, 21), capped at the max
  EXPECT_DOUBLE_EQ(histogram.max(), 20.5e-6);
  histogram.record(5'000'000);  // 5 ms: past the last bin
  EXPECT_EQ(histogram.overflow(), 1);
  EXPECT_DOUBLE_EQ(histogram.percentile(1.0), 5e-3);
  histogram.clear();
  EXPECT_EQ(histogram.count(), 0);
  EXPECT_EQ(histogram.percentile(0.5), 0.0);
}

TEST(RealtimePacer, StepsAreDueAtTheirSimulatedTimeOnTheWallClock) {
  RealtimePacer pacer(1e-3, OverrunPolicy::kContinue);
  const auto start = std::chrono::steady_clock::now();
  pacer.start();
  for (int k = 1; k <= 100; ++k) {
    pacer.begin_step();
    pacer.end_step(1e-3 * k);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto s = pacer.statistics();
  EXPECT_GE(wall, 0.1);  // the last step was due at 100 ms
  EXPECT_EQ(s.steps, 100);
  EXPECT_EQ(s.wakeups + s.overruns, 100);
  EXPECT_LE(s.wake_p50, s.wake_p99);
  EXPECT_LE(s.wake_p99, s.wake_p999);
  EXPECT_LE(s.wake_p999, s.max_wake_jitter);
  EXPECT_GT(s.max_wake_jitter, 0.0);  // clock_nanosleep never wakes before the deadline
}

TEST(RealtimePacer, SkipDropsTheMissedPeriodsInsteadOfCatchingUp) {
  for (const auto policy : {OverrunPolicy::kContinue, OverrunPolicy::kSkip}) {
    RealtimePacer pacer(1e-3, policy);
    pacer.start();
    pacer.begin_step();
    busy_for(std::chrono::microseconds(3500));  // the step to 1 ms ends at 3.5 ms
    pacer.end_step(1e-3);
    const auto s = pacer.statistics();
    EXPECT_EQ(s.overruns, 1);
    EXPECT_GE(s.max_lateness, 2.5e-3);
    if (policy == OverrunPolicy::kContinue) {
      EXPECT_EQ(s.skipped_periods, 0);
      EXPECT_EQ(s.wakeups, 0);  // no sleep: the next steps catch up
    } else {
      // Late by 2.5 ms (or somewhat more): 3 periods dropped, then a sleep to the 4 ms boundary.
      EXPECT_GE(s.skipped_periods, 3);
      EXPECT_EQ(s.wakeups, 1);
    }
  }
}

TEST(RealtimePacer, AbortFailsTheRunAtTheFirstOverrun) {
  RealtimePacer pacer(1e-3, OverrunPolicy::kAbort);
  pacer.start();
  pacer.begin_step();
  busy_for(std::chrono::microseconds(2500));
  try {
    pacer.end_step(1e-3);
    FAIL() << "no failure";
  } catch (const tandem::RuntimeFailure& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("the step to t = 0.001 s was computed ", 0), 0u) << message;
    EXPECT_NE(message.find(" us after it was due (overrun policy abort)"), std::string::npos);
  }
}

TEST(RealtimePacer, PolicyNamesRoundTripAndAnUnknownOneIsRefused) {
  for (const auto policy : {OverrunPolicy::kContinue, OverrunPolicy::kSkip, OverrunPolicy::kAbort})
    EXPECT_EQ(tandem::overrun_policy_from_name(tandem::overrun_policy_name(policy)), policy);
  EXPECT_THROW(tandem::overrun_policy_from_name("retry"), std::invalid_argument);
}

}  // namespace
