// A test plugin whose blocks fail on purpose, each in one hook, to check that tandem reports
// the block, its type, the hook and the time instead of terminating: `faulty` with
// `fail_in: constructor | output | update | derivatives` and `at` (s), throwing a
// std::runtime_error, or with `not_std: true` an int; `fail_in: segfault` crashes in output()
// from `at` on instead (a null pointer read), for `tandem sweep --isolate`.

#include <stdexcept>

#include "tandem/plugin.hpp"

namespace {

/// y = x, x' = u: an integrator that throws in the hook `fail_in` from time `at` on.
class Faulty final : public tandem::Block {
 public:
  static void declare(tandem::BlockDeclaration& d) {
    d.type("faulty").summary("an integrator that throws in one hook (a test plugin's block)");
    d.input("u", 1, "input").no_feedthrough();
    d.output("y", 1, "the state");
    d.parameter("fail_in", &Faulty::fail_in_)
        .one_of({"constructor", "output", "update", "derivatives", "segfault"})
        .doc("the hook that throws (segfault: output() dereferences a null pointer)");
    d.parameter("at", &Faulty::at_).default_value(0.0).unit("s").doc("from when it throws");
    d.parameter("not_std", &Faulty::not_std_).default_value(false).doc("throw an int");
  }

  explicit Faulty(const tandem::Parameters& p) {
    p.configure(*this);
    if (fail_in_ == "constructor") fail();
    declare_continuous_state(1);
    set_sample_time(tandem::SampleTime::continuous());
  }

  void output(const tandem::Context& c) const override {
    if (fail_in_ == "output" && c.time() >= at_) fail();
    if (fail_in_ == "segfault" && c.time() >= at_) {
      volatile int* null = nullptr;
      c.output(0)(0) = *null;  // a crash, for tandem sweep --isolate
      return;
    }
    c.output(0)(0) = c.continuous_state()(0);
  }
  void derivatives(const tandem::Context& c) const override {
    if (fail_in_ == "derivatives" && c.time() >= at_) fail();
    c.derivative()(0) = c.input(0)(0);
  }

 private:
  void fail() const {
    if (not_std_) throw 42;
    throw std::runtime_error("failing on purpose in " + fail_in_);
  }

  std::string fail_in_;
  double at_ = 0.0;
  bool not_std_ = false;
};

/// A discrete block that throws in update() from time `at` on.
class FaultyUpdate final : public tandem::Block {
 public:
  static void declare(tandem::BlockDeclaration& d) {
    d.type("faulty_update").summary("a unit delay that throws in update() (a test plugin's block)");
    d.input("u", 1, "input").no_feedthrough();
    d.output("y", 1, "the delayed input");
    d.parameter("at", &FaultyUpdate::at_).default_value(0.0).unit("s").doc("from when it throws");
  }
  explicit FaultyUpdate(const tandem::Parameters& p) {
    p.configure(*this);
    declare_discrete_state(1);
    set_sample_time(tandem::SampleTime::discrete());
  }
  void output(const tandem::Context& c) const override { c.output(0)(0) = c.discrete_state()(0); }
  void update(const tandem::Context& c) const override {
    if (c.time() >= at_) throw std::logic_error("update refused");
    c.discrete_state()(0) = c.input(0)(0);
  }

 private:
  double at_ = 0.0;
};

void register_blocks(tandem::BlockRegistry& registry) {
  tandem::register_block<Faulty>(registry);
  tandem::register_block<FaultyUpdate>(registry);
}

}  // namespace

TANDEM_PLUGIN(register_blocks)
