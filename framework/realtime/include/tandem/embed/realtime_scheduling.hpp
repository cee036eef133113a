#pragma once
/// Real-time scheduling of the calling thread: SCHED_FIFO at a priority, all memory locked
/// (mlockall) and the stack prefaulted, so that the paced loop is neither preempted by normal
/// tasks nor stalled by a page fault. Each part may be refused by the system; the result says
/// which and why, in words, so that the command line can go on at normal priority or stop.

#include <cstddef>
#include <string>
#include <vector>

namespace tandem {

/// What was asked of the system and what it granted.
struct RealtimeScheduling {
  int priority = 0;                  ///< SCHED_FIFO priority asked for (1..99)
  bool priority_granted = false;     ///< the calling thread now runs SCHED_FIFO at `priority`
  bool memory_locked = false;        ///< mlockall(MCL_CURRENT | MCL_FUTURE) succeeded
  std::size_t stack_prefaulted = 0;  ///< bytes of stack touched (and locked with the memory)
  bool realtime_kernel = false;      ///< the kernel is PREEMPT_RT (/sys/kernel/realtime is 1)
  std::string kernel;                ///< the kernel's release and version (uname -r, -v)
  /// One sentence per refused part ("SCHED_FIFO priority 80 refused: ..."); empty if all granted.
  std::vector<std::string> refusals;

  /// True if SCHED_FIFO and the memory lock were granted (a kernel without PREEMPT_RT is
  /// noted, not a refusal: SCHED_FIFO works there, with a higher latency floor).
  bool granted() const { return priority_granted && memory_locked; }
  /// One line: what was granted, the kernel, and each refusal.
  std::string summary() const;
};

/// Bytes of stack request_realtime_scheduling() prefaults (the step loop's own frames are far
/// smaller; the default thread stack is 8 MiB).
inline constexpr std::size_t kStackPrefaultBytes = 512 * 1024;

/// Asks for SCHED_FIFO at `priority` (1..99) for the calling thread, locks the process's memory
/// and prefaults kStackPrefaultBytes of the calling thread's stack. Never throws for a refusal:
/// the thread stays at its normal priority and the result says what was refused.
RealtimeScheduling request_realtime_scheduling(int priority);

}  // namespace tandem
