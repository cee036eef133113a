#pragma once
/// Wall-clock laps of the phases of one load or compile, for the scaling benchmark
/// (tools/bench/scale_bench.cpp): a phase that stops being linear in the diagram's size shows
/// as that phase's time. Loading and compiling take an optional PhaseClock (nullptr: untimed).

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace tandem {

/// Records, at each lap(), the time since the previous lap (or since construction or
/// restart()) under the name of the phase that just ended.
class PhaseClock {
 public:
  PhaseClock() : last_(std::chrono::steady_clock::now()) {}

  /// Starts the next phase now (time since the last lap is not counted).
  void restart() { last_ = std::chrono::steady_clock::now(); }
  /// Ends phase `name`: its duration, s, is appended to phases().
  void lap(std::string name) {
    const auto now = std::chrono::steady_clock::now();
    phases_.emplace_back(std::move(name), std::chrono::duration<double>(now - last_).count());
    last_ = now;
  }
  /// (phase, seconds) in the order the phases ended.
  const std::vector<std::pair<std::string, double>>& phases() const { return phases_; }

 private:
  std::chrono::steady_clock::time_point last_;
  std::vector<std::pair<std::string, double>> phases_;
};

/// clock->lap(name) when there is a clock.
inline void lap(PhaseClock* clock, const char* name) {
  if (clock != nullptr) clock->lap(name);
}

}  // namespace tandem
