#pragma once
// What the calling thread's simulator is running, for the fatal-signal handler
// (crash_report.cpp) to name the block, the hook and the time of a crash. The step loop keeps
// only a pointer to the current ScheduledCall here, in a thread-local of the static TLS block
// (one store per call, readable from a signal handler); the hook's name and the simulator are
// set once per loop.

#include "tick_schedule.hpp"

namespace tandem {

class Simulator;

/// The thread's current block call (all nullptr: none).
struct RunningCallSite {
  const Simulator* simulator = nullptr;
  const ScheduledCall* call = nullptr;  ///< nullptr between calls
  const char* const* hook = nullptr;    ///< the hook's name: "output", "update", ...
};

/// The calling thread's site. constinit: read without the call to a thread-local initialiser
/// that an `extern thread_local` of a class type costs at every access.
extern thread_local constinit RunningCallSite running_call_site
    __attribute__((tls_model("initial-exec")));

/// The hooks' names, for the loops whose hook does not change.
inline constexpr const char* kOutputHook = "output";
inline constexpr const char* kUpdateHook = "update";

/// Stands in a loop for its `current` call pointer: assigning a call records it in the thread's
/// site, `->` reads it back (for the loop's error messages); the destructor puts back the site
/// as it was (loops nest: a solver's derivatives inside a step).
class RunningCall {
 public:
  /// A loop of `simulator` whose hook's name `*hook` is (it may change as the loop goes).
  RunningCall(const Simulator* simulator, const char* const* hook) noexcept
      : saved_(running_call_site) {
    running_call_site = {simulator, nullptr, hook};
  }
  ~RunningCall() { running_call_site = saved_; }
  RunningCall(const RunningCall&) = delete;
  RunningCall& operator=(const RunningCall&) = delete;

  RunningCall& operator=(const ScheduledCall* call) noexcept {
    running_call_site.call = call;
    return *this;
  }
  const ScheduledCall* operator->() const noexcept { return running_call_site.call; }

 private:
  RunningCallSite saved_;
};

}  // namespace tandem
