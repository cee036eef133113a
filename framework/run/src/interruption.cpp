#include "tandem/embed/interruption.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>

namespace tandem {
namespace {

std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "read and written from a signal handler");

extern "C" void on_interruption(int signal) {
  if (requested.exchange(signal) != 0) {
    // The second signal: end now. Only async-signal-safe calls here.
    const char message[] = "tandem: interrupted again, ending at once\n";
    [[maybe_unused]] const auto ignored = ::write(STDERR_FILENO, message, sizeof message - 1);
    ::_exit(128 + signal);
  }
}

}  // namespace

void install_interruption_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interruption;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a waiting sleep returns early
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interruption_signal() { return requested.load(std::memory_order_relaxed); }

void request_interruption(int signal) { requested.store(signal, std::memory_order_relaxed); }

int interruption_exit_code(int signal) { return 128 + signal; }

}  // namespace tandem
