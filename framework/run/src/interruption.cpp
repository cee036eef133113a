#include "tandem/embed/interruption.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace tandem {
namespace {

std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "read and written from a signal handler");
/// The phase of the innermost InterruptionPhase that ends the process at once, or nullptr.
std::atomic<const char*> immediate{nullptr};
static_assert(std::atomic<const char*>::is_always_lock_free, "read from a signal handler");

/// Writes `text` to stderr; async-signal-safe.
void say(const char* text) {
  [[maybe_unused]] const auto ignored = ::write(STDERR_FILENO, text, std::strlen(text));
}

/// Ends the process for `signal` in `phase`, with its one line. Async-signal-safe: write(2) of
/// constant strings and _exit (no destructor, no buffered stream: nothing was written).
[[noreturn]] void end_in_phase(int signal, const char* phase) {
  say("tandem: interrupted by ");
  say(signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal");
  say(" while ");
  say(phase);
  say("\n");
  ::_exit(128 + signal);
}

extern "C" void on_interruption(int signal) {
  const int before = requested.exchange(signal);
  if (const char* phase = immediate.load(); phase != nullptr) end_in_phase(signal, phase);
  if (before != 0) {
    // The second signal: end now. Only async-signal-safe calls here.
    say("tandem: interrupted again, ending at once\n");
    ::_exit(128 + signal);
  }
}

bool handlers_installed = false;

}  // namespace

void install_interruption_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interruption;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a waiting sleep returns early
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  handlers_installed = true;
}

int interruption_signal() { return requested.load(std::memory_order_relaxed); }

void request_interruption(int signal) { requested.store(signal, std::memory_order_relaxed); }

int interruption_exit_code(int signal) { return 128 + signal; }

InterruptionPhase::InterruptionPhase(const char* immediate_phase)
    : previous_(immediate.exchange(immediate_phase)) {
  // A signal that came while nothing polled it (between phases): this phase would not.
  if (immediate_phase != nullptr && handlers_installed && requested.load() != 0)
    end_in_phase(requested.load(), immediate_phase);
}

void InterruptionPhase::become(const char* immediate_phase) {
  immediate.store(immediate_phase);
  if (immediate_phase != nullptr && handlers_installed && requested.load() != 0)
    end_in_phase(requested.load(), immediate_phase);
}

InterruptionPhase::~InterruptionPhase() { immediate.store(previous_); }

}  // namespace tandem
