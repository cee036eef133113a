// Scalar blocks (gains, signed sums, functions of one variable) computed by one kernel
// (framework/run/src/scalar_kernel.hpp): the kernel performs the blocks' own
// operations in their order, so a run gives the same bytes as calling every block; the fused
// blocks' output() then runs only for the outputs at t = 0.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#if defined(__SSE3__) || defined(__x86_64__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

#include "scalar_kernel.hpp"
#include "signal_trajectory.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/signal_recorder.hpp"
#include "tandem/embed/simulator.hpp"
#include "tandem/registry.hpp"

namespace tandem {
namespace {

/// y = k u that describes itself as a scale, counting its output() calls by `slot`.
class CountingGain final : public Block {
 public:
  static inline int calls[3] = {0, 0, 0};

  static void declare(BlockDeclaration& d) {
    d.type("test_counting_gain").summary("y = k u, counting output() calls");
    d.input("u", 1, "input");
    d.output("y", 1, "k u");
    d.parameter("k", &CountingGain::k_).doc("gain");
    d.parameter("slot", &CountingGain::slot_).default_value(0).doc("counter index");
  }
  explicit CountingGain(const Parameters& p) { p.configure(*this); }
  void output(const Context& c) const override {
    ++calls[slot_];
    c.scalar_output(0) = k_ * c.scalar_input(0);
  }
  bool scalar_operation(ScalarOperation& operation) const override {
    operation.kind = ScalarOperation::Kind::kScale;
    operation.factor = k_;
    return true;
  }

 private:
  double k_ = 1.0;
  int slot_ = 0;
};

/// The whole signal buffer of a run of `spec`, its scalar blocks fused into kernels or not.
std::vector<double> trajectory(const DiagramSpec& spec, bool fuse, int ticks) {
  SimulatorOptions options;
  options.fuse_scalar_blocks = fuse;
  return signal_trajectory(spec, ticks, options);
}

/// An oscillator with friction and drag whose acceleration is a chain with the carried value at
/// every kind of place: the first and the middle input of a sum and of a product, a function,
/// gains; `probe` reads the chain's middle (so the chain must end before it), `branch` reads v
/// twice (x' = v), and a sampled part runs every third tick.
const char* const kChains = R"(
rate: 1000
duration: 1
solver: {method: ode4}
blocks:
  x: {type: integrator, x0: 0.2}
  v: {type: integrator, x0: 0.0}
  drive: {type: sine, amplitude: 0.5, frequency: 2}
  spring: {type: gain, k: -40.0}
  slip: {type: gain, k: 50.0}
  slip_tanh: {type: math_function, function: tanh}
  friction: {type: gain, k: -0.8}
  forces: {type: sum, signs: "+-+++"}
  held: {type: zero_order_hold, period: 0.003}
  held_gain: {type: gain, k: 3.0}
  held_sum: {type: sum, signs: "+-"}
  viscous: {type: gain, k: 0.3}
  probe: {type: sum, signs: "+-"}
  probe_scaled: {type: gain, k: 2.0}
  drag_abs: {type: math_function, function: abs}
  drag: {type: product, count: 3}
  drag_gain: {type: gain, k: 0.05}
  accel: {type: gain, k: 0.5}
  branch: {type: sum, signs: "++"}
  branch_half: {type: gain, k: 0.5}
wires:
  - x.y -> spring.u
  - v.y -> slip.u
  - slip.y -> slip_tanh.u
  - slip_tanh.y -> friction.u
  - spring.y -> forces.u1
  - viscous.y -> forces.u2
  - friction.y -> forces.u3
  - drive.y -> forces.u4
  - x.y -> held.u
  - held.y -> held_gain.u
  - held_gain.y -> held_sum.u1
  - drive.y -> held_sum.u2
  - held_sum.y -> forces.u5
  - drag.y -> viscous.u
  - forces.y -> accel.u
  - forces.y -> probe.u1
  - slip.y -> probe.u2
  - probe.y -> probe_scaled.u
  - v.y -> drag_abs.u
  - drag_gain.y -> drag.u1
  - drag_abs.y -> drag.u2
  - v.y -> drag.u3
  - x.y -> drag_gain.u
  - accel.y -> v.u
  - v.y -> branch.u1
  - v.y -> branch.u2
  - branch.y -> branch_half.u
  - branch_half.y -> x.u
)";

TEST(ScalarKernels, RunsGiveTheSameBytesAsCallingEveryBlock) {
  struct Case {
    std::string name;
    DiagramSpec spec;
    int ticks;
  };
  const std::string examples = std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/";
  const DiagramSpec chains = load_diagram_text(kChains, "chains.yaml");
  const DiagramSpec impedance = load_diagram_file(examples + "impedance_friction.yaml");
  // With a relay on the velocity (it switches on at 0.74 s): its zero crossings are located
  // with the kernels' outputs.
  std::string relay_text = kChains;
  relay_text.replace(
      relay_text.find("  held: "), 0,
      "  relay: {type: relay, on: 0.02, off: -0.02, on_value: 0.4, off_value: -0.4}\n");
  relay_text.replace(relay_text.find("forces: {type: sum, signs: \"+-+++\"}"),
                     std::string("forces: {type: sum, signs: \"+-+++\"}").size(),
                     "forces: {type: sum, signs: \"+-+++-\"}");
  relay_text += "  - v.y -> relay.u\n  - relay.y -> forces.u6\n";
  const DiagramSpec relay = load_diagram_text(relay_text, "relay.yaml");
  const std::vector<Case> cases = {
      {"chains ode4", chains, 1000},
      {"chains with a relay ode4", relay, 1000},
      {"chains with a relay cvode-bdf", with_solver(relay, "{method: cvode-bdf}"), 1000},
      {"chains ode2", with_solver(chains, "{method: ode2}"), 1000},
      {"chains cvode-bdf", with_solver(chains, "{method: cvode-bdf}"), 300},
      {"chains arkode-esdirk", with_solver(chains, "{method: arkode-esdirk}"), 300},
      {"impedance ode4", with_solver(impedance, "{method: ode4}"), 6000},
      {"impedance as written", impedance, 6000},
  };
  for (const Case& c : cases) {
    const auto fused = trajectory(c.spec, true, c.ticks);
    const auto called = trajectory(c.spec, false, c.ticks);
    EXPECT_TRUE(same_bytes(fused, called)) << c.name;
    EXPECT_GT(fused.size(), 100u) << c.name;
  }
}

TEST(ScalarKernels, AChainLongerThanOneKernelChainGivesTheSameBytes) {
  // x' = -x through 300 gains of 1 and one of -1, with a side sum every 7 gains that reads the
  // chain from memory: chains end at 64 blocks, and the ones that follow share the kernel.
  std::string text =
      "rate: 1000\nsolver: {method: ode4}\nblocks:\n  x: {type: integrator, x0: 1.0}\n";
  std::string wires = "wires:\n  - x.y -> g0.u\n";
  for (int i = 0; i < 300; ++i) {
    text += "  g" + std::to_string(i) + ": {type: gain, k: " + (i == 150 ? "-1.0" : "1.0") + "}\n";
    if (i > 0) wires += "  - g" + std::to_string(i - 1) + ".y -> g" + std::to_string(i) + ".u\n";
    if (i % 7 == 3) {
      text += "  side" + std::to_string(i) + ": {type: sum, signs: \"+-\"}\n";
      wires += "  - g" + std::to_string(i) + ".y -> side" + std::to_string(i) + ".u1\n";
      wires += "  - x.y -> side" + std::to_string(i) + ".u2\n";
    }
  }
  wires += "  - g299.y -> x.u\n";
  const DiagramSpec spec = load_diagram_text(text + wires, "long.yaml");
  EXPECT_TRUE(same_bytes(trajectory(spec, true, 200), trajectory(spec, false, 200)));
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(compile(spec), options);
  sim.initialize();
  for (int tick = 0; tick < 200; ++tick) sim.step();
  EXPECT_NEAR(sim.signal("x.y")(0), std::exp(-0.2), 1e-10);
}

TEST(ScalarKernels, FusedBlocksAreCalledOnlyForTheFirstOutputs) {
  BlockRegistry registry = BlockRegistry::instance();
  register_block<CountingGain>(registry);
  // x' = -2 x through two counting gains, and a third off the derivatives' path.
  const DiagramSpec spec = load_diagram_text(R"(
rate: 1000
solver: {method: ode4}
blocks:
  x: {type: integrator, x0: 1.0}
  negate: {type: test_counting_gain, k: -1.0, slot: 0}
  twice: {type: test_counting_gain, k: 2.0, slot: 1}
wires:
  - x.y -> negate.u
  - negate.y -> twice.u
  - twice.y -> x.u
)",
                                             "counted.yaml");
  for (bool fuse : {true, false}) {
    std::fill(std::begin(CountingGain::calls), std::end(CountingGain::calls), 0);
    SimulatorOptions options;
    options.write_log = false;
    options.fuse_scalar_blocks = fuse;
    Simulator sim(compile(spec, registry), options);
    sim.initialize();
    for (int tick = 0; tick < 10; ++tick) sim.step();
    // Unfused: t = 0, 10 major steps and RK4's other 3 stages of each tick. Fused: only the
    // outputs at t = 0, which call every block.
    EXPECT_EQ(CountingGain::calls[0], fuse ? 1 : 11 + 30) << fuse;
    EXPECT_EQ(CountingGain::calls[1], fuse ? 1 : 11 + 30) << fuse;
    EXPECT_NEAR(sim.signal("x.y")(0), std::exp(-2.0 * 0.01), 1e-12);
  }
}

TEST(ScalarKernels, TheKernelPerformsTheBlocksOperationsInTheirOrder) {
  // y1 = 3 u, y2 = tanh(y1), y3 = a - y2 + b (the carried value at the middle input),
  // y4 = -0.25 y3: the same expressions evaluated here give the same bits.
  double u = 0.37, a = 1.0e16, b = -1.0e16 + 4.0;
  double y1 = 0, y2 = 0, y3 = 0, y4 = 0;
  const double signs[] = {1.0, -1.0, 1.0};
  ScalarKernel chain;
  ScalarOperation scale{ScalarOperation::Kind::kScale, 3.0, nullptr, nullptr, 1};
  ScalarOperation function{ScalarOperation::Kind::kFunction, 1.0,
                           [](double x) { return std::tanh(x); }, nullptr, 1};
  ScalarOperation sum{ScalarOperation::Kind::kSignedSum, 1.0, nullptr, signs, 3};
  ScalarOperation quarter{ScalarOperation::Kind::kScale, -0.25, nullptr, nullptr, 1};
  const double* in1[] = {&u};
  const double* in2[] = {&y1};
  const double* in3[] = {&a, &y2, &b};
  const double* in4[] = {&y3};
  chain.add(scale, in1, &y1, -1);
  chain.add(function, in2, &y2, 0);
  chain.add(sum, in3, &y3, 1);
  chain.add(quarter, in4, &y4, 0);
  chain.compute();
  const double e1 = 3.0 * u, e2 = std::tanh(e1);
  double e3 = 1.0 * a;
  e3 += -1.0 * e2;
  e3 += 1.0 * b;
  const double e4 = -0.25 * e3;
  EXPECT_EQ(y1, e1);
  EXPECT_EQ(y2, e2);
  EXPECT_EQ(y3, e3);
  EXPECT_EQ(y4, e4);
}

/// As trajectory(), with every continuous block on the minor steps when `compute_all`.
std::vector<double> trajectory_all(const DiagramSpec& spec, bool fuse, int ticks,
                                   bool compute_all) {
  SimulatorOptions options;
  options.fuse_scalar_blocks = fuse;
  options.minor_steps_compute_all = compute_all;
  return signal_trajectory(spec, ticks, options);
}

/// What a run of `ticks` steps reports when it fails ("" if it does not).
std::string failure_of(const DiagramSpec& spec, bool fuse, int ticks) {
  SimulatorOptions options;
  options.write_log = false;
  options.fuse_scalar_blocks = fuse;
  try {
    Simulator sim(compile(spec), options);
    sim.initialize();
    for (int tick = 0; tick < ticks; ++tick) sim.step();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

/// A saturation (not fusable) and a unit delay (no feed-through) read a chain's middle, a sum
/// reads a chain's first member at its last input, a sum of ten (the block's vector path), a
/// product of one and a sum of one "-"; an integrator's input is another integrator's output,
/// two integrators read one gain, and one integrator reads a sum read by another chain.
const char* const kBarriers = R"(
rate: 1000
duration: 1
solver: {method: ode4}
blocks:
  x: {type: integrator, x0: 0.3}
  v: {type: integrator, x0: -0.1}
  w: {type: integrator, x0: 0.0}
  z: {type: integrator, x0: 0.0}
  a: {type: gain, k: -3.0}
  b: {type: math_function, function: sin}
  clip: {type: saturation, lower: -0.2, upper: 0.2}
  delayed: {type: unit_delay}
  c: {type: sum, signs: "+-+"}
  d: {type: gain, k: 1.5}
  e: {type: product, count: 1}
  f: {type: sum, signs: "-"}
  many: {type: sum, signs: "+-+-+-+-+-"}
  g: {type: gain, k: 0.25}
wires:
  - x.y -> a.u
  - a.y -> b.u
  - b.y -> clip.u
  - b.y -> delayed.u
  - clip.y -> c.u1
  - b.y -> c.u2
  - a.y -> c.u3
  - c.y -> d.u
  - d.y -> e.u1
  - e.y -> f.u1
  - f.y -> many.u1
  - x.y -> many.u2
  - v.y -> many.u3
  - delayed.y -> many.u4
  - b.y -> many.u5
  - e.y -> many.u6
  - a.y -> many.u7
  - w.y -> many.u8
  - z.y -> many.u9
  - c.y -> many.u10
  - many.y -> g.u
  - g.y -> v.u
  - v.y -> x.u
  - x.y -> w.u
  - g.y -> z.u
)";

TEST(ScalarKernels, BlocksBetweenChainMembersThatReadThemGiveTheSameBytes) {
  const DiagramSpec spec = load_diagram_text(kBarriers, "barriers.yaml");
  for (const std::string solver :
       {"{method: ode4}", "{method: ode1}", "{method: ode5}", "{method: cvode-bdf}",
        "{method: arkode-esdirk}", "{method: arkode-erk}"}) {
    const DiagramSpec run = with_solver(spec, solver);
    for (bool all : {false, true})
      EXPECT_TRUE(
          same_bytes(trajectory_all(run, true, 500, all), trajectory_all(run, false, 500, all)))
          << solver << " compute_all " << all;
  }
}

TEST(ScalarKernels, MultirateListsGiveTheSameBytes) {
  // Holds every 2nd and 3rd tick (six per-tick lists) and, with periods of 509 and 521
  // ticks (too many calls for the lists: the periods are tested per call), the same chains.
  const std::string text = R"(
rate: 1000
duration: 2
solver: {method: ode4}
blocks:
  x: {type: integrator, x0: 0.3}
  v: {type: integrator, x0: 0.0}
  s1: {type: zero_order_hold, period: P1}
  s2: {type: zero_order_hold, period: P2}
  k1: {type: gain, k: -2.0}
  k2: {type: gain, k: 0.5}
  mix: {type: sum, signs: "+-"}
  hold_mix: {type: zero_order_hold, period: P1}
  spring: {type: gain, k: -10.0}
  force: {type: sum, signs: "++-"}
  damp: {type: gain, k: 0.2}
wires:
  - x.y -> s1.u
  - v.y -> s2.u
  - s1.y -> k1.u
  - s2.y -> k2.u
  - k1.y -> mix.u1
  - k2.y -> mix.u2
  - mix.y -> hold_mix.u
  - x.y -> spring.u
  - spring.y -> force.u1
  - hold_mix.y -> force.u2
  - damp.y -> force.u3
  - v.y -> damp.u
  - force.y -> v.u
  - v.y -> x.u
)";
  for (const auto& [p1, p2] :
       {std::pair<std::string, std::string>{"0.002", "0.003"}, {"0.509", "0.521"}}) {
    std::string t = text;
    while (t.find("P1") != std::string::npos) t.replace(t.find("P1"), 2, p1);
    while (t.find("P2") != std::string::npos) t.replace(t.find("P2"), 2, p2);
    const DiagramSpec spec = load_diagram_text(t, "multirate.yaml");
    for (const std::string solver : {"{method: ode4}", "{method: cvode-bdf}"}) {
      const DiagramSpec run = with_solver(spec, solver);
      EXPECT_TRUE(same_bytes(trajectory(run, true, 2000), trajectory(run, false, 2000)))
          << p1 << " " << p2 << " " << solver;
    }
  }
}

TEST(ScalarKernels, TheBarriersDiagramIsFusedNotLeftAsItIs) {
  // The chain through d still fuses (its kernel computes d after t = 0) in every list, so
  // that the comparisons above compare kernels, not the lists left as they were.
  BlockRegistry registry = BlockRegistry::instance();
  register_block<CountingGain>(registry);
  std::string text = kBarriers;
  text.replace(text.find("d: {type: gain, k: 1.5}"), std::string("d: {type: gain, k: 1.5}").size(),
               "d: {type: test_counting_gain, k: 1.5, slot: 2}");
  for (bool all : {false, true}) {
    CountingGain::calls[2] = 0;
    SimulatorOptions options;
    options.write_log = false;
    options.minor_steps_compute_all = all;
    Simulator sim(compile(load_diagram_text(text, "barriers.yaml"), registry), options);
    sim.initialize();
    for (int tick = 0; tick < 20; ++tick) sim.step();
    EXPECT_EQ(CountingGain::calls[2], 1) << all;
  }
}

TEST(ScalarKernels, ANotANumberThroughANegatedInputFailsAsCallingEveryBlock) {
  // x goes below 0 at the second tick: sqrt gives NaN, which the sum subtracts. The block's
  // -1 * NaN keeps the NaN's sign; the run fails naming the same signal with the same value.
  const DiagramSpec spec = load_diagram_text(R"(
rate: 1000
solver: {method: ode4}
blocks:
  diff: {type: sum, signs: "+-"}
  x: {type: integrator, x0: 0.0015}
  slope: {type: constant, value: -1.0}
  zero: {type: constant, value: 0.0}
  root: {type: math_function, function: sqrt}
wires:
  - slope.y -> x.u
  - x.y -> root.u
  - zero.y -> diff.u1
  - root.y -> diff.u2
)",
                                             "nan.yaml");
  const std::string called = failure_of(spec, false, 5);
  EXPECT_NE(called, "");
  EXPECT_EQ(failure_of(spec, true, 5), called);
}

TEST(ScalarKernels, EventsLocatedWithTheKernelsGiveTheSameBytes) {
  // The barriers diagram with a relay on x: its crossings are evaluated with the minor steps'
  // kernels (which write derivatives to a scratch buffer there), by each kind of solver.
  std::string text = kBarriers;
  text.replace(text.find("  g: {type: gain, k: 0.25}"), 0,
               "  relay: {type: relay, on: 0.05, off: -0.05, on_value: 0.3, off_value: -0.3}\n"
               "  push: {type: sum, signs: \"++\"}\n");
  text.replace(text.find("  - many.y -> g.u"), std::string("  - many.y -> g.u").size(),
               "  - many.y -> push.u1\n  - relay.y -> push.u2\n  - push.y -> g.u\n"
               "  - x.y -> relay.u");
  const DiagramSpec spec = load_diagram_text(text, "relay_barriers.yaml");
  for (const std::string solver : {"{method: ode4}", "{method: cvode-bdf}",
                                   "{method: arkode-esdirk}", "{method: arkode-erk}"}) {
    const DiagramSpec run = with_solver(spec, solver);
    for (bool all : {false, true})
      EXPECT_TRUE(
          same_bytes(trajectory_all(run, true, 1000, all), trajectory_all(run, false, 1000, all)))
          << solver << " compute_all " << all;
  }
}

#if defined(__x86_64__)
/// The first element where `fused` and `called` differ in their bits, or "".
std::string first_difference(const std::vector<double>& fused, const std::vector<double>& called) {
  for (std::size_t i = 0; i < fused.size() && i < called.size(); ++i)
    if (std::memcmp(&fused[i], &called[i], sizeof(double)) != 0) {
      char text[160];
      std::snprintf(text, sizeof text, "element %zu: fused %.17g, called %.17g", i, fused[i],
                    called[i]);
      return text;
    }
  return "";
}

TEST(ScalarKernels, DenormalsTreatedAsZeroGiveTheSameBytes) {
  // With the MXCSR's flush-to-zero and denormals-are-zero bits (which a library built with
  // -ffast-math sets when it is loaded, an FMU's or a plugin's): the sum's -1 * u reads a
  // denormal u as 0 and gives -0 (u with its sign bit flipped would be -u), and the hold copies
  // u (1 * u would give 0). The kernel performs the blocks' own operations, so it agrees.
  const char* const negated = R"(
rate: 1000
solver: {method: ode4}
blocks:
  tiny: {type: step, time: 0.0, before: 0.0, after: 1.0e-310}
  negated: {type: sum, signs: "-"}
  one: {type: gain, k: 1.0}
  x: {type: integrator, x0: 0.0}
wires:
  - tiny.y -> negated.u1
  - negated.y -> one.u
  - one.y -> x.u
)";
  const char* const held = R"(
rate: 1000
solver: {method: ode4}
blocks:
  tiny: {type: step, time: 0.0, before: 0.0, after: 1.0e-310}
  held: {type: zero_order_hold}
  one: {type: gain, k: 1.0}
wires:
  - tiny.y -> held.u
  - held.y -> one.u
)";
  // And a denormal subtracted from a chain's value (the kernel's y - u for the sum's y + -1 * u).
  const char* const subtracted = R"(
rate: 1000
solver: {method: ode4}
blocks:
  tiny: {type: step, time: 0.0, before: 0.0, after: 1.0e-310}
  x: {type: integrator, x0: 0.0}
  twice: {type: gain, k: 2.0}
  less: {type: sum, signs: "+-"}
  one: {type: gain, k: 1.0}
wires:
  - x.y -> twice.u
  - twice.y -> less.u1
  - tiny.y -> less.u2
  - less.y -> one.u
  - one.y -> x.u
)";
  for (const char* text : {negated, held, subtracted}) {
    const DiagramSpec spec = load_diagram_text(text, "denormal.yaml");
    const unsigned int mxcsr = _mm_getcsr();
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    const auto fused = trajectory(spec, true, 10);
    const auto called = trajectory(spec, false, 10);
    _mm_setcsr(mxcsr);
    EXPECT_EQ(first_difference(fused, called), "") << text;
  }
}
#endif
}  // namespace
}  // namespace tandem
