// Runs in a child process: the child runs the model and writes its result to a pipe, the parent
// reads it back and turns a crash, a signal or a missing result into the run's failure.

#include "isolated_run.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstring>

#include "tandem/embed/interruption.hpp"
#include "tandem/value.hpp"

namespace tandem {
namespace {

/// Appends `text` as SIZE:BYTES, so that any bytes (a message with colons or line breaks) pass.
void put_text(std::string& out, const std::string& text) {
  out += std::to_string(text.size()) + ":" + text;
}

/// Reads a text put_text() wrote at `at` and moves past it; false if the bytes are not one (a
/// child that died while writing).
bool get_text(const std::string& in, std::size_t& at, std::string& text) {
  const auto colon = in.find(':', at);
  if (colon == std::string::npos) return false;
  std::size_t size = 0;
  const auto [end, error] = std::from_chars(in.data() + at, in.data() + colon, size);
  if (error != std::errc() || end != in.data() + colon || colon + 1 + size > in.size())
    return false;
  text = in.substr(colon + 1, size);
  at = colon + 1 + size;
  return true;
}

/// Reads a number put as its text (format_number(): the shortest form that reads back exactly).
bool get_number(const std::string& in, std::size_t& at, double& value) {
  std::string text;
  if (!get_text(in, at, text)) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

/// A run's result as the bytes the child sends: status, error, simulated time, then each
/// metric's name and values. The wall time is not sent: the parent measures it, fork included.
std::string serialized(const SweepResult& result) {
  std::string out;
  put_text(out, result.ok ? "ok" : result.interrupted ? "interrupted" : "failed");
  put_text(out, result.error);
  put_text(out, format_number(result.simulated_time));
  put_text(out, std::to_string(result.metrics.size()));
  for (const auto& entry : result.metrics) {
    put_text(out, entry.name);
    put_text(out, std::to_string(entry.values.size()));
    for (double value : entry.values) put_text(out, format_number(value));
  }
  return out;
}

/// Reads serialized()'s bytes into `result`; false unless they are one whole result, nothing more.
bool deserialize(const std::string& in, SweepResult& result) {
  std::size_t at = 0;
  std::string status;
  double count = 0;
  if (!get_text(in, at, status) || !get_text(in, at, result.error) ||
      !get_number(in, at, result.simulated_time) || !get_number(in, at, count))
    return false;
  result.ok = status == "ok";
  result.interrupted = status == "interrupted";
  for (int i = 0; i < static_cast<int>(count); ++i) {
    ReportEntry entry;
    double values = 0;
    if (!get_text(in, at, entry.name) || !get_number(in, at, values)) return false;
    entry.values.resize(static_cast<std::size_t>(values));
    for (double& value : entry.values)
      if (!get_number(in, at, value)) return false;
    result.metrics.push_back(std::move(entry));
  }
  return at == in.size();
}

/// A signal's name for messages ("SIGSEGV"), or its number and description for a rarer one.
std::string signal_name(int signal) {
  switch (signal) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGABRT:
      return "SIGABRT";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    case SIGKILL:
      return "SIGKILL";
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    default:
      return "signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  }
}

}  // namespace

SweepResult sweep_detail::run_isolated(const SweepModel& model, const SweepRun& run,
                                       const std::string& log) {
  SweepResult result;
  const auto start = std::chrono::steady_clock::now();
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    result.error = std::string("cannot start the run's process: ") + std::strerror(errno);
    return result;
  }
  const pid_t child = ::fork();
  if (child < 0) {
    result.error = std::string("cannot start the run's process: ") + std::strerror(errno);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    return result;
  }
  if (child == 0) {
    ::close(pipe_fds[0]);
    const std::string bytes = serialized(model.run(run, log));
    const char* data = bytes.data();
    std::size_t size = bytes.size();
    while (size > 0) {
      const ssize_t written = ::write(pipe_fds[1], data, size);
      if (written < 0 && errno == EINTR) continue;
      if (written <= 0) ::_exit(3);
      data += written;
      size -= static_cast<std::size_t>(written);
    }
    ::_exit(0);
  }
  ::close(pipe_fds[1]);
  std::string bytes;
  bool passed_on = false;
  for (;;) {
    if (!passed_on && interruption_signal() != 0) {
      ::kill(child, interruption_signal());
      passed_on = true;
    }
    pollfd wait_for{pipe_fds[0], POLLIN, 0};
    if (::poll(&wait_for, 1, 100) <= 0) continue;
    char buffer[65536];
    const ssize_t got = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    bytes.append(buffer, static_cast<std::size_t>(got));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && deserialize(bytes, result)) {
    result.wall_time = wall;
    return result;
  }
  result = SweepResult{};
  result.wall_time = wall;
  if (WIFSIGNALED(status) && passed_on && WTERMSIG(status) == interruption_signal()) {
    result.interrupted = true;
    result.error = "interrupted by " + signal_name(WTERMSIG(status));
  } else if (WIFSIGNALED(status)) {
    result.error = "the run's process was killed by " + signal_name(WTERMSIG(status));
  } else {
    result.error = "the run's process exited with code " + std::to_string(WEXITSTATUS(status)) +
                   " without its result";
  }
  return result;
}

}  // namespace tandem
