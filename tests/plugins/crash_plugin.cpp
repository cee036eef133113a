// A test plugin whose block crashes the process on purpose, for the fatal-signal report of
// `tandem run` (tests/test_cli_crash.cpp): `crash` with `hook: output | update | derivatives`,
// `signal: segv | bus | fpe | ill | abort | exit` (exit: _exit(3), no signal at all) and `at`
// (s), from when it crashes.

#include <unistd.h>

#include <csignal>
#include <cstdlib>

#include "tandem/plugin.hpp"

namespace {

/// A unit delay (or, with hook: derivatives, an integrator) that crashes in one hook.
class Crash final : public tandem::Block {
 public:
  static void declare(tandem::BlockDeclaration& d) {
    d.type("crash").summary("a block that crashes the process in one hook (a test plugin's)");
    d.input("u", 1, "input").no_feedthrough();
    d.output("y", 1, "the delayed (or integrated) input");
    d.parameter("hook", &Crash::hook_)
        .one_of({"initialize", "output", "update", "derivatives"})
        .default_value("output")
        .doc("the hook that crashes (derivatives: the block is continuous)");
    d.parameter("signal", &Crash::signal_)
        .one_of({"segv", "bus", "fpe", "ill", "abort", "exit"})
        .default_value("segv")
        .doc(
            "how: a null pointer read, SIGBUS, an integer division by zero, a trap, abort(), "
            "or _exit(3)");
    d.parameter("at", &Crash::at_).default_value(0.0).unit("s").doc("from when it crashes");
  }

  explicit Crash(const tandem::Parameters& p) {
    p.configure(*this);
    if (hook_ == "derivatives") {
      declare_continuous_state(1);
      set_sample_time(tandem::SampleTime::continuous());
    } else {
      declare_discrete_state(1);
      set_sample_time(tandem::SampleTime::discrete());
    }
  }

  void initialize(const tandem::Context&) const override {
    if (hook_ == "initialize") crash();
  }
  void output(const tandem::Context& c) const override {
    if (hook_ == "output" && c.time() >= at_) crash();
    c.output(0)(0) = hook_ == "derivatives" ? c.continuous_state()(0) : c.discrete_state()(0);
  }
  void update(const tandem::Context& c) const override {
    if (hook_ == "update" && c.time() >= at_) crash();
    if (hook_ != "derivatives") c.discrete_state()(0) = c.input(0)(0);
  }
  void derivatives(const tandem::Context& c) const override {
    if (hook_ == "derivatives" && c.time() >= at_) crash();
    c.derivative()(0) = c.input(0)(0);
  }

 private:
  void crash() const {
    if (signal_ == "segv") {
      volatile int* null = nullptr;
      divisor_ = *null;
    } else if (signal_ == "bus") {
      std::raise(SIGBUS);
    } else if (signal_ == "fpe") {
      volatile int seven = 7, zero = 0;  // both volatile: 1 / x compiles to no division
      divisor_ = seven / zero;
    } else if (signal_ == "ill") {
      __builtin_trap();
    } else if (signal_ == "abort") {
      std::abort();
    } else {
      ::_exit(3);
    }
  }

  std::string hook_;
  std::string signal_;
  double at_ = 0.0;
  mutable volatile int divisor_ = 0;
};

void register_blocks(tandem::BlockRegistry& registry) { tandem::register_block<Crash>(registry); }

}  // namespace

TANDEM_PLUGIN(register_blocks)
