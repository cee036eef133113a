// The fatal-signal handler (crash_report.hpp). It runs on the thread that crashed, in a
// process whose heap may be broken: it formats into a fixed buffer, writes with write(2),
// reads the thread's running call (running_call.hpp) and the open logs' fixed records
// (open_logs.hpp), and ends by raising the signal again with its default action.

#include "tandem/embed/crash_report.hpp"

#include <unistd.h>

#include <atomic>
#include <charconv>
#include <csignal>
#include <cstring>

#include "running_call.hpp"
#include "tandem/embed/open_logs.hpp"
#include "tandem/embed/simulator.hpp"

namespace tandem {

constinit thread_local RunningCallSite running_call_site __attribute__((tls_model("initial-exec")));

namespace {

/// A line being formatted in a fixed buffer (async-signal-safe: no allocation, no locale).
class Line {
 public:
  Line& add(const char* text) { return add(text, std::strlen(text)); }
  Line& add(const char* text, std::size_t size) {
    const std::size_t room = sizeof data_ - 1 - size_;
    if (size > room) size = room;
    std::memcpy(data_ + size_, text, size);
    size_ += size;
    return *this;
  }
  Line& add(const std::string& text) { return add(text.data(), text.size()); }
  /// The shortest text that reads back as `value` (std::to_chars: no allocation, no locale).
  Line& number(double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    return add(text, static_cast<std::size_t>(end - text));
  }
  Line& number(std::uint64_t value) {
    char text[24];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    return add(text, static_cast<std::size_t>(end - text));
  }
  /// Writes the line to stderr, with its line break.
  void say() {
    data_[size_++] = '\n';
    for (std::size_t done = 0; done < size_;) {
      const ssize_t wrote = ::write(STDERR_FILENO, data_ + done, size_ - done);
      if (wrote <= 0) return;
      done += static_cast<std::size_t>(wrote);
    }
  }

 private:
  char data_[8192];
  std::size_t size_ = 0;
};

const char* signal_name(int signal) {
  switch (signal) {
    case SIGSEGV:
      return "SIGSEGV (invalid memory access)";
    case SIGBUS:
      return "SIGBUS (bus error)";
    case SIGFPE:
      return "SIGFPE (arithmetic error)";
    case SIGILL:
      return "SIGILL (illegal instruction)";
    case SIGABRT:
      return "SIGABRT (aborted)";
  }
  return "?";
}

/// One line per open log: how many rows it keeps, up to when, and where.
void report_log(void*, const OpenLog& log, const char* where, bool whole) {
  Line line;
  const std::uint64_t rows = log.written.load();
  line.add("tandem: the log keeps ");
  if (rows == 0) {
    line.add("no row (its header at most)");
  } else {
    line.add(whole ? "its " : "the ").number(rows).add(rows == 1 ? " row" : " rows");
    line.add(whole ? " of whole steps" : " written before the crash");
    line.add(", up to t = ").number(log.last_time.load()).add(" s");
  }
  line.add(", in ").add(where);
  if (!whole) line.add(" (the rows still queued were lost)");
  line.say();
}

extern "C" void on_fatal_signal(int signal, siginfo_t*, void*) {
  // A crash inside the report itself ends the process as the first one would have.
  static std::atomic<bool> reporting{false};
  if (!reporting.exchange(true)) {
    const RunningCallSite site = running_call_site;
    Line line;
    line.add("tandem: fatal signal ").add(signal_name(signal));
    if (site.simulator != nullptr) {
      const CompiledDiagram& diagram = site.simulator->diagram();
      if (site.call != nullptr && site.hook != nullptr && site.call->index >= 0 &&
          static_cast<std::size_t>(site.call->index) < diagram.blocks.size()) {
        const auto& block = diagram.blocks[static_cast<std::size_t>(site.call->index)];
        line.add(" in block '").add(block.name).add("' (").add(block.type).add("), in its ");
        line.add(*site.hook).add("()");
      } else {
        line.add(" in the simulator, outside the blocks' output, update and derivatives calls");
      }
      line.add(" at t = ").number(site.simulator->time()).add(" s");
    } else {
      line.add(
          " outside the simulation steps (loading, compiling, a block's constructor or "
          "initialize(), the summary)");
    }
    line.say();
    save_open_logs_after_crash(2000, report_log, nullptr);
  }
  // The default action now (SA_RESETHAND restored it): the process ends by this signal, as it
  // would have without the report (a fault returns to its instruction and faults again).
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  sigaction(signal, &action, nullptr);
  ::raise(signal);
}

}  // namespace

void install_crash_handlers() {
  // An alternate stack, so that a stack overflow can be reported too.
  static char stack[64 * 1024];
  stack_t alternate{};
  alternate.ss_sp = stack;
  alternate.ss_size = sizeof stack;
  sigaltstack(&alternate, nullptr);
  struct sigaction action {};
  action.sa_sigaction = on_fatal_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_SIGINFO | SA_ONSTACK | SA_RESETHAND;
  for (int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(signal, &action, nullptr);
}

}  // namespace tandem
