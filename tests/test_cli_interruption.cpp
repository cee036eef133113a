// SIGTERM and SIGINT end `tandem` promptly in every phase, also while a large diagram is being
// loaded and compiled (seconds for 10^5 blocks): exit 143 / 130, one line on stderr, nothing
// written. The latency is measured from the signal to the exit.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "harness.hpp"

namespace {

namespace fs = std::filesystem;

/// A chain of `blocks` gains after a constant: a diagram that takes seconds to load and compile.
std::string large_diagram(int blocks) {
  const fs::path path = tandem::testing::scratch_folder() / "large.yaml";
  std::ofstream out(path);
  out << "duration: 0.01\nlog: {file: large.csv, signals: [b0.y]}\nblocks:\n"
      << "  b0: {type: constant, value: 1}\n";
  for (int b = 1; b < blocks; ++b) out << "  b" << b << ": {type: gain, k: 1}\n";
  out << "wires:\n";
  for (int b = 1; b < blocks; ++b) out << "  - b" << b - 1 << ".y -> b" << b << ".u\n";
  return path.string();
}

/// What one interrupted command did: its exit code, stderr, and the seconds from the signal to
/// its exit (-1 if it had ended before the signal was sent).
struct Interrupted {
  int code = -1;
  std::string err;
  double latency = -1.0;
};

/// Starts `tandem ARGUMENTS` in the scratch folder, sends `signal` after `delay`, waits.
Interrupted interrupt(const std::vector<std::string>& arguments, int signal,
                      std::chrono::milliseconds delay) {
  const pid_t child = tandem::testing::start_tandem(arguments);
  Interrupted result;
  std::this_thread::sleep_for(delay);
  int status = 0;
  const bool running = waitpid(child, &status, WNOHANG) == 0;
  const auto sent = std::chrono::steady_clock::now();
  if (running) {
    kill(child, signal);
    waitpid(child, &status, 0);
    result.latency = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  }
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = tandem::testing::read_file(tandem::testing::stderr_path_of_started());
  return result;
}

/// The files of the scratch folder other than the diagram and the sweep file and stderr.
std::vector<std::string> written_files() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(tandem::testing::scratch_folder())) {
    const std::string name = entry.path().filename();
    if (name != "large.yaml" && name != "sweep.yaml" && name != "err.txt") names.push_back(name);
  }
  return names;
}

constexpr int kBlocks = 100000;
// Loading and compiling 10^5 blocks takes about 2 s here; the signal comes well inside that.
constexpr std::chrono::milliseconds kDelay{300};
// The bound asserted: generous for a loaded CI machine (the latency measured is milliseconds).
constexpr double kBound = 1.0;

TEST(CliInterruption, SigtermWhileARunLoadsAndCompilesEndsItAtOnce) {
  const std::string diagram = large_diagram(kBlocks);
  const Interrupted r = interrupt({"run", diagram}, SIGTERM, kDelay);
  ASSERT_GE(r.latency, 0.0) << "tandem run ended before the signal: " << r.err;
  std::cout << "SIGTERM while loading: tandem run ended in " << r.latency * 1000 << " ms\n";
  RecordProperty("latency_ms", static_cast<int>(r.latency * 1000));
  EXPECT_EQ(r.code, 143) << r.err;
  EXPECT_LT(r.latency, kBound);
  EXPECT_EQ(r.err,
            "tandem: interrupted by SIGTERM while loading and compiling the diagram; nothing was "
            "written\n");
  EXPECT_TRUE(written_files().empty()) << ::testing::PrintToString(written_files());
}

TEST(CliInterruption, SigintWhileCheckingEndsItAtOnce) {
  const std::string diagram = large_diagram(kBlocks);
  const Interrupted r = interrupt({"check", diagram}, SIGINT, kDelay);
  ASSERT_GE(r.latency, 0.0) << "tandem check ended before the signal: " << r.err;
  std::cout << "SIGINT while checking: tandem check ended in " << r.latency * 1000 << " ms\n";
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_LT(r.latency, kBound);
  EXPECT_EQ(r.err,
            "tandem: interrupted by SIGINT while checking the diagram; nothing was written\n");
}

TEST(CliInterruption, SigtermWhileASweepIsCheckedEndsItAtOnceWithoutAPartialFile) {
  large_diagram(kBlocks);
  tandem::testing::write_scratch_file("sweep.yaml", "diagram: large.yaml\ngrid: {b1.k: [1, 2]}\n");
  const Interrupted r = interrupt({"sweep", "sweep.yaml", "--out", "rows.csv"}, SIGTERM, kDelay);
  ASSERT_GE(r.latency, 0.0) << "tandem sweep ended before the signal: " << r.err;
  std::cout << "SIGTERM while checking a sweep: tandem sweep ended in " << r.latency * 1000
            << " ms\n";
  EXPECT_EQ(r.code, 143) << r.err;
  EXPECT_LT(r.latency, kBound);
  EXPECT_EQ(r.err.rfind("tandem: interrupted by SIGTERM while ", 0), 0u) << r.err;
  EXPECT_TRUE(written_files().empty()) << ::testing::PrintToString(written_files());
}

TEST(CliInterruption, SigtermWhileRunningStopsAtTheStepWithTheLogWhole) {
  // The running phase polls: the run stops at its step, its log keeps whole rows.
  const std::string diagram = tandem::testing::write_scratch_file(
      "large.yaml",
      "duration: 100000\nrate: 1000\nblocks:\n  c: {type: clock}\n"
      "log: {file: slow.csv, signals: [c.y]}\n");
  const Interrupted r = interrupt({"run", diagram, "--realtime"}, SIGTERM, kDelay);
  ASSERT_GE(r.latency, 0.0) << r.err;
  EXPECT_EQ(r.code, 143) << r.err;
  EXPECT_LT(r.latency, kBound);
  EXPECT_NE(r.err.find("tandem: interrupted by SIGTERM at t = "), std::string::npos) << r.err;
  const std::string log =
      tandem::testing::read_file(tandem::testing::scratch_folder() / "slow.csv");
  EXPECT_EQ(log.rfind("t,c.y\n", 0), 0u) << log.substr(0, 100);
  EXPECT_EQ(log.back(), '\n');
}

}  // namespace
