// The interruption handlers: the first SIGINT/SIGTERM is a request to stop at the end of the
// step, the second ends the process at once with 128 + signal.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include "harness.hpp"
#include "tandem/embed/interruption.hpp"

namespace tandem {
namespace {

TEST(Interruption, FirstSignalAsksSecondEndsAtOnce) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    install_interruption_handlers();
    std::raise(SIGTERM);
    if (interruption_signal() != SIGTERM) _exit(1);  // the first only asks
    std::raise(SIGINT);                              // the second ends the process here
    _exit(2);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  EXPECT_EQ(interruption_exit_code(SIGINT), 130);
  EXPECT_EQ(interruption_exit_code(SIGTERM), 143);
}

TEST(Interruption, InAnImmediatePhaseTheFirstSignalEndsTheProcess) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    install_interruption_handlers();
    const InterruptionPhase loading("loading; nothing was written");
    {
      const InterruptionPhase polled(nullptr);  // nested: only asks
      std::raise(SIGTERM);
      if (interruption_signal() != SIGTERM) _exit(1);
    }
    request_interruption(0);
    std::raise(SIGINT);  // back in the immediate phase: ends here
    _exit(2);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
}

TEST(Interruption, ASignalBeforeAnImmediatePhaseEndsTheProcessAtItsStart) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    install_interruption_handlers();
    std::raise(SIGTERM);  // asks only: nothing is immediate yet
    const InterruptionPhase compiling("compiling; nothing was written");
    _exit(2);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
}

TEST(Interruption, ARequestStopsARunAtTheEndOfAStep) {
  auto sim = testing::simulate("duration: 10\nblocks:\n  c: {type: clock}\n");
  request_interruption(SIGINT);
  sim->run();
  request_interruption(0);
  EXPECT_TRUE(sim->interrupted());
  EXPECT_EQ(sim->tick(), 0);  // asked before the first step: none taken
}

}  // namespace
}  // namespace tandem
