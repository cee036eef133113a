// Minor steps (RK stages, implicit residuals) compute only the continuous blocks the
// derivatives and the zero-crossing functions depend on; the others run at the major steps.
// The results are the same bytes as when every continuous block is computed at every stage
// (SimulatorOptions::minor_steps_compute_all), and the hand-written loop of
// impedance_friction.yaml (tools/bench) follows the framework's run to rounding.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "impedance_friction_direct.hpp"
#include "signal_trajectory.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/signal_recorder.hpp"
#include "tandem/embed/simulator.hpp"
#include "tandem/registry.hpp"

namespace tandem {
namespace {

const std::string kExamples = std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/";

/// y = u, counting its output() calls in the counter its parameter `slot` names.
class CallCounter final : public Block {
 public:
  static inline int calls[4] = {0, 0, 0, 0};

  static void declare(BlockDeclaration& d) {
    d.type("test_call_counter").summary("y = u, counting output() calls");
    d.input("u", 1, "input");
    d.output("y", 1, "u");
    d.parameter("slot", &CallCounter::slot_).default_value(0).doc("counter index");
  }
  explicit CallCounter(const Parameters& p) { p.configure(*this); }
  void output(const Context& c) const override {
    ++calls[slot_];
    c.output(0)(0) = c.input(0)(0);
  }

 private:
  int slot_ = 0;
};

/// The whole signal buffer of a run of `spec`, with every continuous block on the minor steps
/// when `compute_all`.
std::vector<double> trajectory(const DiagramSpec& spec, bool compute_all, int ticks) {
  SimulatorOptions options;
  options.minor_steps_compute_all = compute_all;
  return signal_trajectory(spec, ticks, options);
}

TEST(MinorSteps, FixedStepResultsAreTheSameBytesAsComputingEveryBlock) {
  struct Case {
    std::string file, solver;
    int ticks;
  };
  const std::vector<Case> cases = {
      {kExamples + "impedance_friction.yaml", "{method: ode4}", 10000},
      {kExamples + "impedance_friction.yaml", "{method: ode2, substeps: 3}", 2000},
      {kExamples + "impedance_friction.yaml", "{method: arkode-esdirk, order: 3}", 500},
      {kExamples + "mass_spring_damper.yaml", "{method: ode5}", 3000},
      {kExamples + "bouncing_ball.yaml", "{method: ode4}", 2500},  // Zeno at 2.5586 s
      {std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_wpra.yaml", "{method: ode4}", 2000},
  };
  for (const auto& c : cases) {
    const DiagramSpec spec = with_solver(load_diagram_file(c.file), c.solver);
    const auto pruned = trajectory(spec, false, c.ticks);
    const auto all = trajectory(spec, true, c.ticks);
    ASSERT_FALSE(pruned.empty()) << c.file;
    EXPECT_TRUE(same_bytes(pruned, all)) << c.file << " with " << c.solver;
  }
}

/// on_path is between the state and its derivative; off_path only feeds a sampled block and
/// the log; after_hold is continuous but reads only a held output (and feeds nothing the
/// derivatives need). x' = -2 x, x(0) = 1.
const char* const kCounters = R"(
rate: 1000
duration: 0.01
solver: {method: ode4}
blocks:
  x: {type: integrator, x0: 1.0}
  on_path: {type: test_call_counter, slot: 0}
  decay: {type: gain, k: -2.0}
  off_path: {type: test_call_counter, slot: 1}
  hold: {type: zero_order_hold, period: 0.002}
  wave: {type: sine}
  after_hold: {type: sum, signs: "++"}
  sink: {type: test_call_counter, slot: 2}
wires:
  - x.y -> on_path.u
  - on_path.y -> decay.u
  - decay.y -> x.u
  - x.y -> off_path.u
  - off_path.y -> hold.u
  - hold.y -> after_hold.u1
  - wave.y -> after_hold.u2
  - after_hold.y -> sink.u
log: {signals: [sink.y]}
)";

/// `spec` compiled with `registry` (the call counters'), run for ten ticks.
std::unique_ptr<Simulator> ten_ticks(const DiagramSpec& spec, BlockRegistry& registry,
                                     bool compute_all) {
  SimulatorOptions options;
  options.write_log = false;
  options.minor_steps_compute_all = compute_all;
  auto sim = std::make_unique<Simulator>(compile(spec, registry), options);
  sim->initialize();
  for (int tick = 0; tick < 10; ++tick) sim->step();
  return sim;
}

TEST(MinorSteps, BlocksOffTheDerivativePathRunOncePerTick) {
  BlockRegistry registry = BlockRegistry::instance();
  register_block<CallCounter>(registry);
  const DiagramSpec spec = load_diagram_text(kCounters, "counters.yaml");
  for (bool compute_all : {false, true}) {
    std::fill(std::begin(CallCounter::calls), std::end(CallCounter::calls), 0);
    const auto run = ten_ticks(spec, registry, compute_all);
    const Simulator& sim = *run;
    // t = 0 and 10 major steps; RK4 adds 4 stages per tick where the derivatives need it, of
    // which the first is at the major step's time and state, whose outputs it reuses.
    EXPECT_EQ(CallCounter::calls[0], compute_all ? 11 + 40 : 11 + 30) << compute_all;
    EXPECT_EQ(CallCounter::calls[1], compute_all ? 51 : 11);
    EXPECT_EQ(CallCounter::calls[2], compute_all ? 51 : 11);
    EXPECT_NEAR(sim.signal("x.y")(0), std::exp(-2.0 * 0.01), 1e-12);
  }
}

/// y_path = u and y_side = 2 u; computes y_side only when Context::output_needed says it is
/// read, and counts the output() calls in which each port was not.
class PortProbe final : public Block {
 public:
  static inline int calls = 0, path_unneeded = 0, side_unneeded = 0;

  static void declare(BlockDeclaration& d) {
    d.type("test_port_probe").summary("y_path = u, y_side = 2 u");
    d.input("u", 1, "input");
    d.output("y_path", 1, "u");
    d.output("y_side", 1, "2 u");
  }
  explicit PortProbe(const Parameters& p) { p.configure(*this); }
  void output(const Context& c) const override {
    ++calls;
    if (!c.output_needed(0)) ++path_unneeded;
    c.scalar_output(0) = c.scalar_input(0);
    if (!c.output_needed(1)) {
      ++side_unneeded;
      return;
    }
    c.scalar_output(1) = 2.0 * c.scalar_input(0);
  }
};

TEST(MinorSteps, AnOutputNoBlockOfTheMinorStepsReadsIsNotNeededThere) {
  // y_path feeds the derivative; y_side only a sampled block and the log. x' = -2 x.
  const char* const diagram = R"(
rate: 1000
duration: 0.01
solver: {method: ode4}
blocks:
  x: {type: integrator, x0: 1.0}
  probe: {type: test_port_probe}
  decay: {type: gain, k: -2.0}
  hold: {type: zero_order_hold, period: 0.001}
wires:
  - x.y -> probe.u
  - probe.y_path -> decay.u
  - decay.y -> x.u
  - probe.y_side -> hold.u
)";
  BlockRegistry registry = BlockRegistry::instance();
  register_block<PortProbe>(registry);
  const DiagramSpec spec = load_diagram_text(diagram, "probe.yaml");
  for (bool compute_all : {false, true}) {
    PortProbe::calls = PortProbe::path_unneeded = PortProbe::side_unneeded = 0;
    const auto run = ten_ticks(spec, registry, compute_all);
    const Simulator& sim = *run;
    // t = 0, 10 major steps, and 3 stages of RK4 a tick (the first reuses the major step's
    // outputs, except when every block is computed at every stage).
    EXPECT_EQ(PortProbe::calls, compute_all ? 11 + 40 : 11 + 30) << compute_all;
    EXPECT_EQ(PortProbe::path_unneeded, 0) << compute_all;
    EXPECT_EQ(PortProbe::side_unneeded, compute_all ? 0 : 30);
    // What the hold sampled and what the major step left are the values of that time.
    const double x = sim.signal("x.y")(0);
    EXPECT_NEAR(x, std::exp(-2.0 * 0.01), 1e-12);
    EXPECT_EQ(sim.signal("probe.y_side")(0), 2.0 * x);
  }
}

TEST(MinorSteps, CvodeRestartsOnlyForHeldOutputsTheDerivativesRead) {
  // The hold's output changes every second tick; only after_hold reads it, and nothing the
  // derivatives need reads after_hold: CVODE keeps its history, and x stays on exp(-2 t).
  BlockRegistry registry = BlockRegistry::instance();
  register_block<CallCounter>(registry);
  DiagramSpec spec = load_diagram_text(kCounters, "counters.yaml");
  spec.solver = with_solver(spec, "{method: cvode-bdf, rtol: 1.0e-10, atol: 1.0e-12}").solver;
  for (bool compute_all : {false, true}) {
    const auto run = ten_ticks(spec, registry, compute_all);
    const Simulator& sim = *run;
    // Held anew at ticks 2, 4, 6 and 8 of the ten (tick 0 is where CVODE starts).
    EXPECT_EQ(sim.solver_resets(), compute_all ? 4 : 0);
    EXPECT_NEAR(sim.signal("x.y")(0), std::exp(-2.0 * 0.01), 1e-9);
  }
}

TEST(MinorSteps, TheHandWrittenImpedanceLoopFollowsTheDiagram) {
  // The loop is RK4, as the benchmark runs the diagram (its own solver is ode2).
  const DiagramSpec spec =
      with_solver(load_diagram_file(kExamples + "impedance_friction.yaml"), "{method: ode4}");
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(compile(spec), options);
  sim.initialize();
  bench::ImpedanceFrictionDirect direct(spec);
  direct.initialize();
  double worst = 0.0;
  for (int tick = 1; tick <= 10000; ++tick) {
    sim.step();
    direct.step();
    ASSERT_DOUBLE_EQ(direct.time(), sim.time());
    worst = std::max({worst, std::abs(direct.position() - sim.signal("x.y")(0)),
                      std::abs(direct.velocity() - sim.signal("v.y")(0))});
  }
  // The same operations up to the order RK4's weights are summed in: rounding, not a
  // different equation (a parameter off in its last digit moves x by more than 1e-9).
  EXPECT_LT(worst, 1e-11);
  // And the controller tracks: within 5 mm of the reference after the push.
  EXPECT_LT(std::abs(sim.signal("tracking_error.y")(0)), 5e-3);
}

}  // namespace
}  // namespace tandem
