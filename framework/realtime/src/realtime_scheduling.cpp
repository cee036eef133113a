#include "tandem/embed/realtime_scheduling.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/utsname.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace tandem {

namespace {

/// Why a call failed, in words a user acts on.
std::string reason(int error) {
  switch (error) {
    case EPERM:
      return "no privilege (EPERM: needs root or CAP_SYS_NICE / CAP_IPC_LOCK, or an rtprio / "
             "memlock limit in /etc/security/limits.conf)";
    case ENOMEM:
      return "not enough lockable memory (ENOMEM: raise the memlock limit, ulimit -l)";
    case EAGAIN:
      return "the system could not lock the memory now (EAGAIN)";
    case EINVAL:
      return "not a valid priority for SCHED_FIFO (EINVAL)";
    default:
      return std::strerror(error);
  }
}

/// Touches kStackPrefaultBytes of stack below this frame, so that the pages exist (and, locked,
/// stay). Not inlined, and the buffer volatile, so that the compiler keeps it.
[[gnu::noinline]] std::size_t prefault_stack() {
  volatile unsigned char buffer[kStackPrefaultBytes];
  std::size_t touched = 0;
  for (std::size_t i = 0; i < kStackPrefaultBytes; i += 4096) {
    buffer[i] = 0;
    touched += buffer[i] == 0 ? 4096 : 0;  // read back: a volatile store and load are kept
  }
  return touched;
}

}  // namespace

std::string RealtimeScheduling::summary() const {
  std::string text;
  if (priority_granted) {
    text = "SCHED_FIFO priority " + std::to_string(priority) + " granted";
  } else {
    text = "normal priority (SCHED_FIFO " + std::to_string(priority) + " refused)";
  }
  text += memory_locked ? ", memory locked" : ", memory not locked";
  text += ", " + std::to_string(stack_prefaulted / 1024) + " KiB of stack prefaulted";
  text += realtime_kernel ? "; kernel PREEMPT_RT (" + kernel + ")"
                          : "; kernel not PREEMPT_RT (" + kernel + ")";
  return text;
}

RealtimeScheduling request_realtime_scheduling(int priority) {
  RealtimeScheduling result;
  result.priority = priority;

  utsname name{};
  if (uname(&name) == 0) result.kernel = std::string(name.release) + " " + name.version;
  std::ifstream realtime("/sys/kernel/realtime");
  int flag = 0;
  result.realtime_kernel = (realtime >> flag) && flag == 1;

  // Memory first: the stack pages touched next are then locked as they appear.
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    result.memory_locked = true;
  } else {
    result.refusals.push_back("mlockall refused: " + reason(errno));
  }
  result.stack_prefaulted = prefault_stack();

  const int lowest = sched_get_priority_min(SCHED_FIFO);
  const int highest = sched_get_priority_max(SCHED_FIFO);
  if (priority < lowest || priority > highest) {
    result.refusals.push_back("SCHED_FIFO priority " + std::to_string(priority) +
                              " refused: outside " + std::to_string(lowest) + ".." +
                              std::to_string(highest));
  } else {
    sched_param parameter{};
    parameter.sched_priority = priority;
    // pthread_setschedparam returns the error rather than setting errno.
    const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &parameter);
    if (error == 0) {
      result.priority_granted = true;
    } else {
      result.refusals.push_back("SCHED_FIFO priority " + std::to_string(priority) +
                                " refused: " + reason(error));
    }
  }
  return result;
}

}  // namespace tandem
