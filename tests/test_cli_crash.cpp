// A plugin block that crashes `tandem run` (tests/plugins/crash_plugin.cpp): the process still
// ends by the signal (its exit status honest), after one line naming the block, its hook and
// the simulated time, and the log's rows up to the last whole step kept under LOG.crashed.csv,
// said where. A plugin's _exit leaves a stale LOG.partial that the next run replaces.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <sstream>

#include "harness.hpp"

namespace {

namespace fs = std::filesystem;

/// How `tandem ARGUMENTS` ended: by a signal (0 if it exited) or its exit code, and stderr.
struct Ended {
  int signal = 0;
  int code = -1;
  std::string err;
};

Ended tandem_run(const std::vector<std::string>& arguments) {
  const pid_t child = tandem::testing::start_tandem(arguments);
  int status = 0;
  waitpid(child, &status, 0);
  Ended ended;
  if (WIFSIGNALED(status)) ended.signal = WTERMSIG(status);
  if (WIFEXITED(status)) ended.code = WEXITSTATUS(status);
  ended.err = tandem::testing::read_file(tandem::testing::stderr_path_of_started());
  return ended;
}

/// A 1 kHz diagram whose `boom` block crashes in `hook` by `how` from t = 0.25 s on.
std::string crash_diagram(const std::string& hook, const std::string& how) {
  // The scratch folder outlives a test: nothing of an earlier run stays.
  for (const char* name : {"crash.csv", "crash.csv.partial", "crash.crashed.csv"})
    fs::remove(tandem::testing::scratch_folder() / name);
  return tandem::testing::write_scratch_file(
      "crash.yaml", "duration: 1\nplugins: [" + std::string(TANDEM_TEST_PLUGIN_DIR) +
                        "/libtandem_test_plugin_crash.so]\nblocks:\n"
                        "  c: {type: constant, value: 1}\n"
                        "  boom: {type: crash, hook: " +
                        hook + ", signal: " + how +
                        ", at: 0.25}\nwires:\n  - c.y -> boom.u\n"
                        "log: {file: crash.csv, signals: [boom.y]}\n");
}

fs::path scratch(const std::string& name) { return tandem::testing::scratch_folder() / name; }

/// Every line has the header's two fields and ends with a line break; returns the row count.
int whole_rows(const std::string& csv) {
  std::istringstream lines(csv);
  std::string line;
  int rows = -1;
  while (std::getline(lines, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 1) << line;
    ++rows;
  }
  EXPECT_EQ(csv.back(), '\n');
  return rows;
}

TEST(CliCrash, SegfaultInOutputNamesBlockHookAndTimeAndKeepsTheWholeRows) {
  const Ended r = tandem_run({"run", crash_diagram("output", "segv")});
  EXPECT_EQ(r.signal, SIGSEGV) << r.code << r.err;  // ended by the signal, as without a report
  EXPECT_NE(r.err.find("tandem: fatal signal SIGSEGV (invalid memory access) in block 'boom' "
                       "(crash), in its output() at t = 0.25 s\n"),
            std::string::npos)
      << r.err;
  // Rows at t = 0, 0.001, ..., 0.249: the step at 0.25 crashed before its row.
  EXPECT_NE(r.err.find("tandem: the log keeps its 250 rows of whole steps, up to t = 0.249 s, "
                       "in crash.crashed.csv\n"),
            std::string::npos)
      << r.err;
  const std::string kept = tandem::testing::read_file(scratch("crash.crashed.csv"));
  EXPECT_EQ(kept.rfind("t,boom.y\n0,0\n0.001,1\n", 0), 0u) << kept.substr(0, 40);
  EXPECT_EQ(whole_rows(kept), 250);
  EXPECT_NE(kept.find("\n0.249,1\n"), std::string::npos);
  EXPECT_FALSE(fs::exists(scratch("crash.csv")));
  EXPECT_FALSE(fs::exists(scratch("crash.csv.partial")));
  // The next run writes its log as usual; the crash's rows stay beside it.
  const Ended next = tandem_run({"run", scratch("crash.yaml").string(), "--set", "boom.at=5"});
  EXPECT_EQ(next.code, 0) << next.err;
  EXPECT_EQ(whole_rows(tandem::testing::read_file(scratch("crash.csv"))), 1001);
  EXPECT_FALSE(fs::exists(scratch("crash.csv.partial")));
  EXPECT_TRUE(fs::exists(scratch("crash.crashed.csv")));
}

TEST(CliCrash, EveryFatalSignalInEveryHookIsReported) {
  struct Case {
    std::string hook, how;
    int signal;
    const char* name;
  };
  for (const Case& c : {Case{"update", "bus", SIGBUS, "SIGBUS (bus error)"},
                        Case{"derivatives", "fpe", SIGFPE, "SIGFPE (arithmetic error)"},
                        Case{"output", "ill", SIGILL, "SIGILL (illegal instruction)"},
                        Case{"update", "abort", SIGABRT, "SIGABRT (aborted)"}}) {
    fs::remove(scratch("crash.crashed.csv"));
    const Ended r = tandem_run({"run", crash_diagram(c.hook, c.how)});
    EXPECT_EQ(r.signal, c.signal) << c.how << ": " << r.err;
    // The derivatives are evaluated inside the step, at times the solver picks.
    const std::string line = std::string("tandem: fatal signal ") + c.name +
                             " in block 'boom' (crash), in its " + c.hook + "() at t = 0.25";
    EXPECT_NE(r.err.find(line), std::string::npos) << line << "\n" << r.err;
    EXPECT_NE(r.err.find("tandem: the log keeps its "), std::string::npos) << r.err;
    EXPECT_GT(whole_rows(tandem::testing::read_file(scratch("crash.crashed.csv"))), 240);
  }
}

TEST(CliCrash, ACrashInInitializeNamesTheBlock) {
  const Ended r = tandem_run({"run", crash_diagram("initialize", "segv")});
  EXPECT_EQ(r.signal, SIGSEGV) << r.err;
  const std::string line =
      "tandem: fatal signal SIGSEGV (invalid memory access) in block 'boom' (crash), in its "
      "initialize() at t = 0";
  EXPECT_NE(r.err.find(line), std::string::npos) << line << "\n" << r.err;
}

TEST(CliCrash, APluginsExitLeavesAPartialFileTheNextRunReplaces) {
  const Ended r = tandem_run({"run", crash_diagram("output", "exit")});
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_FALSE(fs::exists(scratch("crash.csv")));  // nothing half-written under the log's name
  EXPECT_TRUE(fs::exists(scratch("crash.csv.partial")));
  const Ended next = tandem_run({"run", scratch("crash.yaml").string(), "--set", "boom.at=5"});
  EXPECT_EQ(next.code, 0) << next.err;
  EXPECT_EQ(whole_rows(tandem::testing::read_file(scratch("crash.csv"))), 1001);
  EXPECT_FALSE(fs::exists(scratch("crash.csv.partial")));
}

}  // namespace
