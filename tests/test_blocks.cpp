// Tests of the generic block library: each block against its definition, run inside a small
// diagram through the real loader, compiler and simulator.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <string>

#include "harness.hpp"

namespace {

using tandem::Simulator;
using tandem::testing::compile_error;
using tandem::testing::simulate;

constexpr double kPi = std::numbers::pi;
constexpr double kStep = 1.0e-3;  // s, the base step of every diagram below (rate 1000)
const std::string kRk4 = "{method: arkode-erk, order: 4, substeps: 1}";
const std::string kBdf = "{method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-10}";

std::string diagram(std::initializer_list<std::string> blocks,
                    std::initializer_list<std::string> wires, const std::string& solver = kRk4) {
  return tandem::testing::diagram_text(blocks, wires, solver);
}

// Steps until the simulator is at major step `tick`.
void advance_to_tick(Simulator& sim, std::int64_t tick) {
  while (sim.tick() < tick) sim.step();
}

double value(const Simulator& sim, const std::string& port, int index = 0) {
  return sim.signal(port)(index);
}

// ---------------------------------------------------------------------------------------------
// sources

TEST(BlockConstant, OutputsItsVectorValueForEver) {
  auto sim = simulate(diagram({"c: {type: constant, value: [1.5, -2, 3]}"}, {}));
  ASSERT_EQ(sim->signal("c.y").size(), 3);
  EXPECT_DOUBLE_EQ(value(*sim, "c.y", 0), 1.5);
  EXPECT_DOUBLE_EQ(value(*sim, "c.y", 1), -2.0);
  EXPECT_DOUBLE_EQ(value(*sim, "c.y", 2), 3.0);
  sim->advance_to(0.25);
  EXPECT_DOUBLE_EQ(value(*sim, "c.y", 1), -2.0);
}

TEST(BlockConstant, ScalarValueHasWidthOne) {
  auto sim = simulate(diagram({"c: {type: constant, value: 4.25}"}, {}));
  ASSERT_EQ(sim->signal("c.y").size(), 1);
  EXPECT_DOUBLE_EQ(value(*sim, "c.y"), 4.25);
}

TEST(BlockStep, SwitchesAtTheTickAtTime) {
  auto sim = simulate(diagram({"s: {type: step, time: 0.5, before: 2, after: -3}"}, {}));
  EXPECT_DOUBLE_EQ(value(*sim, "s.y"), 2.0);
  advance_to_tick(*sim, 499);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y"), 2.0);
  sim->step();  // tick 500, t = 0.5
  EXPECT_DOUBLE_EQ(value(*sim, "s.y"), -3.0);
  sim->advance_to(0.9);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y"), -3.0);
}

TEST(BlockStep, SwitchesAtTheFirstTickAfterATimeBetweenTicks) {
  auto sim = simulate(diagram({"s: {type: step, time: 0.0105}"}, {}));
  advance_to_tick(*sim, 10);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y"), 0.0);
  sim->step();  // tick 11, t = 0.011
  EXPECT_DOUBLE_EQ(value(*sim, "s.y"), 1.0);
}

TEST(BlockStep, DefaultsSwitchFromZeroToOneAtOneSecond) {
  auto sim = simulate(diagram({"s: {type: step}"}, {}));
  advance_to_tick(*sim, 999);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y"), 0.0);
  sim->step();
  EXPECT_DOUBLE_EQ(value(*sim, "s.y"), 1.0);
}

TEST(BlockRamp, HoldsInitialThenRisesWithSlope) {
  auto sim = simulate(diagram({"r: {type: ramp, slope: 2, start: 0.3, initial: 1}"}, {}));
  EXPECT_DOUBLE_EQ(value(*sim, "r.y"), 1.0);
  sim->advance_to(0.2);
  EXPECT_DOUBLE_EQ(value(*sim, "r.y"), 1.0);
  sim->advance_to(0.8);
  EXPECT_NEAR(value(*sim, "r.y"), 1.0 + 2.0 * (sim->time() - 0.3), 1e-12);
  EXPECT_NEAR(value(*sim, "r.y"), 2.0, 1e-9);
}

TEST(BlockSine, MatchesItsFormula) {
  auto sim =
      simulate(diagram({"s: {type: sine, amplitude: 2, frequency: 3, phase: 0.5, bias: 1}"}, {}));
  EXPECT_NEAR(value(*sim, "s.y"), 1.0 + 2.0 * std::sin(0.5), 1e-12);
  for (double t : {0.01, 0.123, 0.25, 0.5}) {
    sim->advance_to(t);
    const double expected = 1.0 + 2.0 * std::sin(2.0 * kPi * 3.0 * sim->time() + 0.5);
    EXPECT_NEAR(value(*sim, "s.y"), expected, 1e-12) << "t = " << sim->time();
  }
}

TEST(BlockSine, DefaultsAreUnitAmplitudeAtOneHertz) {
  auto sim = simulate(diagram({"s: {type: sine}"}, {}));
  EXPECT_NEAR(value(*sim, "s.y"), 0.0, 1e-15);
  advance_to_tick(*sim, 250);  // a quarter of a period
  EXPECT_NEAR(value(*sim, "s.y"), 1.0, 1e-9);
}

TEST(BlockClock, OutputsTheTime) {
  auto sim = simulate(diagram({"k: {type: clock}"}, {}));
  EXPECT_DOUBLE_EQ(value(*sim, "k.y"), 0.0);
  for (double t : {0.001, 0.1, 0.777}) {
    sim->advance_to(t);
    EXPECT_DOUBLE_EQ(value(*sim, "k.y"), sim->time());
  }
  EXPECT_NEAR(value(*sim, "k.y"), 0.777, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// math

TEST(BlockSum, AddsAndSubtractsBySign) {
  auto sim = simulate(diagram({"a: {type: constant, value: 1}", "b: {type: constant, value: 2}",
                               "c: {type: constant, value: 3.5}", "s: {type: sum, signs: \"+-+\"}"},
                              {"a.y -> s.u1", "b.y -> s.u2", "c.y -> s.u3"}));
  EXPECT_DOUBLE_EQ(value(*sim, "s.y"), 2.5);
}

TEST(BlockSum, WorksElementWiseOnVectors) {
  auto sim = simulate(
      diagram({"a: {type: constant, value: [1, 2]}", "b: {type: constant, value: [10, 20]}",
               "c: {type: constant, value: [100, 200]}", "s: {type: sum, signs: \"+-+\"}"},
              {"a.y -> s.u1", "b.y -> s.u2", "c.y -> s.u3"}));
  ASSERT_EQ(sim->signal("s.y").size(), 2);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y", 0), 91.0);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y", 1), 182.0);
}

TEST(BlockSum, DefaultSignsAddTwoInputs) {
  auto sim =
      simulate(diagram({"k: {type: clock}", "c: {type: constant, value: -0.25}", "s: {type: sum}"},
                       {"k.y -> s.u1", "c.y -> s.u2"}));
  sim->advance_to(0.5);
  EXPECT_NEAR(value(*sim, "s.y"), sim->time() - 0.25, 1e-12);
}

TEST(BlockSum, LeadingMinusNegates) {
  auto sim = simulate(diagram({"a: {type: constant, value: 4}", "b: {type: constant, value: 1}",
                               "s: {type: sum, signs: \"--\"}"},
                              {"a.y -> s.u1", "b.y -> s.u2"}));
  EXPECT_DOUBLE_EQ(value(*sim, "s.y"), -5.0);
}

TEST(BlockSum, RejectsASignOtherThanPlusOrMinus) {
  const std::string error = compile_error(
      diagram({"a: {type: constant, value: 1}", "s: {type: sum, signs: \"+*\"}"}, {"a.y -> s.u1"}));
  EXPECT_NE(error.find("test.yaml:7:"), std::string::npos) << error;
  EXPECT_NE(error.find("'*'"), std::string::npos) << error;
}

TEST(BlockProduct, MultipliesThreeInputs) {
  auto sim = simulate(diagram({"a: {type: constant, value: 2}", "b: {type: constant, value: -3}",
                               "c: {type: constant, value: 0.5}", "p: {type: product, count: 3}"},
                              {"a.y -> p.u1", "b.y -> p.u2", "c.y -> p.u3"}));
  EXPECT_DOUBLE_EQ(value(*sim, "p.y"), -3.0);
}

TEST(BlockProduct, MultipliesElementWise) {
  auto sim =
      simulate(diagram({"a: {type: constant, value: [1, 2]}", "b: {type: constant, value: [3, 4]}",
                        "c: {type: constant, value: [5, 6]}", "p: {type: product, count: 3}"},
                       {"a.y -> p.u1", "b.y -> p.u2", "c.y -> p.u3"}));
  EXPECT_DOUBLE_EQ(value(*sim, "p.y", 0), 15.0);
  EXPECT_DOUBLE_EQ(value(*sim, "p.y", 1), 48.0);
}

TEST(BlockProduct, DefaultCountIsTwo) {
  auto sim =
      simulate(diagram({"k: {type: clock}", "p: {type: product}"}, {"k.y -> p.u1", "k.y -> p.u2"}));
  sim->advance_to(0.3);
  EXPECT_NEAR(value(*sim, "p.y"), sim->time() * sim->time(), 1e-12);
}

TEST(BlockSaturation, ClampsBelowInsideAndAbove) {
  auto sim = simulate(diagram({"c: {type: constant, value: [-3, 0.5, 4, -1, 2]}",
                               "s: {type: saturation, lower: -1, upper: 2}"},
                              {"c.y -> s.u"}));
  ASSERT_EQ(sim->signal("s.y").size(), 5);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y", 0), -1.0);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y", 1), 0.5);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y", 2), 2.0);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y", 3), -1.0);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y", 4), 2.0);
}

TEST(BlockSaturation, FollowsATimeVaryingInput) {
  auto sim = simulate(
      diagram({"w: {type: sine, amplitude: 5}", "s: {type: saturation, lower: -1, upper: 2}"},
              {"w.y -> s.u"}));
  for (double t : {0.01, 0.02, 0.1, 0.3, 0.6, 0.75, 0.97}) {
    sim->advance_to(t);
    const double u = value(*sim, "w.y");
    EXPECT_DOUBLE_EQ(value(*sim, "s.y"), std::min(std::max(u, -1.0), 2.0)) << "u = " << u;
  }
}

TEST(BlockSaturation, RejectsLowerAboveUpper) {
  const std::string error = compile_error(
      diagram({"c: {type: constant, value: 0}", "s: {type: saturation, lower: 2, upper: 1}"},
              {"c.y -> s.u"}));
  EXPECT_NE(error.find("test.yaml:7:"), std::string::npos) << error;
}

TEST(BlockDeadZone, IsZeroInsideAndShiftedOutside) {
  auto sim = simulate(diagram({"c: {type: constant, value: [-3, -1, -0.5, 1.5, 2, 4]}",
                               "d: {type: dead_zone, lower: -1, upper: 2}"},
                              {"c.y -> d.u"}));
  ASSERT_EQ(sim->signal("d.y").size(), 6);
  EXPECT_DOUBLE_EQ(value(*sim, "d.y", 0), -2.0);
  EXPECT_DOUBLE_EQ(value(*sim, "d.y", 1), 0.0);
  EXPECT_DOUBLE_EQ(value(*sim, "d.y", 2), 0.0);
  EXPECT_DOUBLE_EQ(value(*sim, "d.y", 3), 0.0);
  EXPECT_DOUBLE_EQ(value(*sim, "d.y", 4), 0.0);
  EXPECT_DOUBLE_EQ(value(*sim, "d.y", 5), 2.0);
}

TEST(BlockGain, ScalesByAScalarAndAMatrix) {
  auto sim = simulate(diagram({"c: {type: constant, value: [1, 2]}", "g: {type: gain, k: -1.5}",
                               "m: {type: gain, k: [[1, 2], [3, 4], [0, -1]]}"},
                              {"c.y -> g.u", "c.y -> m.u"}));
  EXPECT_DOUBLE_EQ(value(*sim, "g.y", 0), -1.5);
  EXPECT_DOUBLE_EQ(value(*sim, "g.y", 1), -3.0);
  ASSERT_EQ(sim->signal("m.y").size(), 3);
  EXPECT_DOUBLE_EQ(value(*sim, "m.y", 0), 5.0);
  EXPECT_DOUBLE_EQ(value(*sim, "m.y", 1), 11.0);
  EXPECT_DOUBLE_EQ(value(*sim, "m.y", 2), -2.0);
}

TEST(BlockExpression, MatchesTanhFormula) {
  auto sim = simulate(diagram({"w: {type: sine, amplitude: 0.02, frequency: 5}",
                               "e: {type: expression, expr: \"14*tanh(u1/0.01)\"}"},
                              {"w.y -> e.u1"}));
  for (double t : {0.001, 0.004, 0.013, 0.05, 0.1, 0.17}) {
    sim->advance_to(t);
    const double u = value(*sim, "w.y");
    EXPECT_NEAR(value(*sim, "e.y"), 14.0 * std::tanh(u / 0.01), 1e-12) << "u = " << u;
  }
}

TEST(BlockExpression, SeesSeveralInputsAndTime) {
  auto sim = simulate(diagram({"a: {type: constant, value: 2}", "b: {type: constant, value: 5}",
                               "e: {type: expression, expr: \"u1*u2 + t^2 - u2/u1\", inputs: 2}"},
                              {"a.y -> e.u1", "b.y -> e.u2"}));
  EXPECT_DOUBLE_EQ(value(*sim, "e.y"), 7.5);
  sim->advance_to(0.5);
  EXPECT_NEAR(value(*sim, "e.y"), 7.5 + sim->time() * sim->time(), 1e-12);
}

TEST(BlockExpression, SyntaxErrorPointsAtTheExpression) {
  const std::string yaml =
      "name: t\n"
      "rate: 1000\n"
      "blocks:\n"
      "  e: {type: expression, expr: \"u1 +* 2\"}\n"
      "  c: {type: constant, value: 1}\n"
      "wires:\n"
      "  - c.y -> e.u1\n"
      "duration: 1\n"
      "solver: " +
      kRk4 + "\n";
  const std::string error = compile_error(yaml);
  EXPECT_NE(error.find("test.yaml:4:"), std::string::npos) << error;
  EXPECT_NE(error.find("syntax error in expression at character 5"), std::string::npos) << error;
}

TEST(BlockExpression, RejectsAnUnknownVariable) {
  const std::string error = compile_error(
      diagram({"c: {type: constant, value: 1}", "e: {type: expression, expr: \"u1 + u2\"}"},
              {"c.y -> e.u1"}));
  EXPECT_NE(error.find("test.yaml:7:"), std::string::npos) << error;
  EXPECT_NE(error.find("u2"), std::string::npos) << error;
}

// ---------------------------------------------------------------------------------------------
// continuous

TEST(BlockIntegrator, IntegratesAConstantFromX0) {
  auto sim = simulate(
      diagram({"c: {type: constant, value: 2}", "i: {type: integrator, x0: 1}"}, {"c.y -> i.u"}));
  EXPECT_DOUBLE_EQ(value(*sim, "i.y"), 1.0);
  sim->advance_to(0.5);
  EXPECT_NEAR(value(*sim, "i.y"), 1.0 + 2.0 * sim->time(), 1e-9);
  EXPECT_NEAR(value(*sim, "i.y"), 2.0, 1e-6);
}

TEST(BlockIntegrator, IntegratesTimeToHalfTSquared) {
  auto sim = simulate(diagram({"k: {type: clock}", "i: {type: integrator}"}, {"k.y -> i.u"}));
  EXPECT_DOUBLE_EQ(value(*sim, "i.y"), 0.0);
  sim->advance_to(0.8);
  EXPECT_NEAR(value(*sim, "i.y"), 0.5 * sim->time() * sim->time(), 1e-9);
}

TEST(BlockIntegrator, BroadcastsAScalarX0ToWidth) {
  auto sim = simulate(
      diagram({"c: {type: constant, value: [1, 2, -3]}", "i: {type: integrator, x0: 1, width: 3}"},
              {"c.y -> i.u"}));
  ASSERT_EQ(sim->signal("i.y").size(), 3);
  sim->advance_to(0.25);
  const double t = sim->time();
  EXPECT_NEAR(value(*sim, "i.y", 0), 1.0 + t, 1e-9);
  EXPECT_NEAR(value(*sim, "i.y", 1), 1.0 + 2.0 * t, 1e-9);
  EXPECT_NEAR(value(*sim, "i.y", 2), 1.0 - 3.0 * t, 1e-9);
}

TEST(BlockIntegrator, BreaksAnAlgebraicLoop) {
  // x' = -x: the feedback loop is legal because the integrator is not feed-through.
  auto sim = simulate(diagram({"i: {type: integrator, x0: 1}", "g: {type: gain, k: -1}"},
                              {"i.y -> g.u", "g.y -> i.u"}));
  sim->advance_to(1.0);
  EXPECT_NEAR(value(*sim, "i.y"), std::exp(-sim->time()), 1e-9);
}

TEST(BlockIntegrator, RejectsX0OfTheWrongSize) {
  const std::string error = compile_error(diagram(
      {"c: {type: constant, value: [1, 2, 3]}", "i: {type: integrator, x0: [1, 2], width: 3}"},
      {"c.y -> i.u"}));
  EXPECT_NE(error.find("test.yaml:7:"), std::string::npos) << error;
}

TEST(BlockStateSpace, HarmonicOscillatorFollowsCosine) {
  auto sim = simulate(diagram({"z: {type: constant, value: 0}",
                               "o: {type: state_space, A: [[0, 1], [-1, 0]], B: [[0], [1]], "
                               "C: [[1, 0], [0, 1]], x0: [1, 0]}"},
                              {"z.y -> o.u"}));
  ASSERT_EQ(sim->signal("o.y").size(), 2);
  EXPECT_DOUBLE_EQ(value(*sim, "o.y", 0), 1.0);
  for (double t : {0.5, 1.0, 2.0, 3.0}) {
    sim->advance_to(t);
    EXPECT_NEAR(value(*sim, "o.y", 0), std::cos(sim->time()), 1e-9);
    EXPECT_NEAR(value(*sim, "o.y", 1), -std::sin(sim->time()), 1e-9);
  }
}

TEST(BlockStateSpace, HarmonicOscillatorWithBdf) {
  auto sim = simulate(diagram({"z: {type: constant, value: 0}",
                               "o: {type: state_space, A: [[0, 1], [-1, 0]], B: [[0], [1]], "
                               "C: [[1, 0]], x0: [1, 0]}"},
                              {"z.y -> o.u"}, kBdf));
  sim->advance_to(2.0);
  EXPECT_NEAR(value(*sim, "o.y"), std::cos(sim->time()), 1e-6);
}

TEST(BlockStateSpace, DirectFeedThroughAddsDu) {
  auto sim = simulate(diagram(
      {"c: {type: constant, value: 3}", "o: {type: state_space, A: -1, B: 1, C: 1, D: 2, x0: 1}"},
      {"c.y -> o.u"}));
  EXPECT_DOUBLE_EQ(value(*sim, "o.y"), 1.0 + 2.0 * 3.0);
  // x' = -x + 3 from x(0) = 1: x = 3 - 2 e^-t.
  sim->advance_to(1.0);
  EXPECT_NEAR(value(*sim, "o.y"), 3.0 - 2.0 * std::exp(-sim->time()) + 6.0, 1e-9);
}

TEST(BlockStateSpace, PureGainWithOnlyD) {
  auto sim = simulate(diagram({"c: {type: constant, value: [1, -1]}",
                               "o: {type: state_space, D: [[1, 2], [3, 4], [5, 6]]}"},
                              {"c.y -> o.u"}));
  ASSERT_EQ(sim->signal("o.y").size(), 3);
  EXPECT_DOUBLE_EQ(value(*sim, "o.y", 0), -1.0);
  EXPECT_DOUBLE_EQ(value(*sim, "o.y", 1), -1.0);
  EXPECT_DOUBLE_EQ(value(*sim, "o.y", 2), -1.0);
}

TEST(BlockStateSpace, RejectsInconsistentDimensions) {
  const std::string error = compile_error(
      diagram({"z: {type: constant, value: 0}",
               "o: {type: state_space, A: [[0, 1], [-1, 0]], B: [[0], [1], [2]], C: [[1, 0]]}"},
              {"z.y -> o.u"}));
  EXPECT_NE(error.find("test.yaml:7:"), std::string::npos) << error;
  EXPECT_NE(error.find("parameter 'B': must be n x m"), std::string::npos) << error;
}

TEST(BlockTransferFunction, FirstOrderStepResponse) {
  auto sim = simulate(
      diagram({"s: {type: step, time: 0}", "f: {type: transfer_function, num: [1], den: [1, 1]}"},
              {"s.y -> f.u"}));
  EXPECT_DOUBLE_EQ(value(*sim, "f.y"), 0.0);
  for (double t : {0.1, 0.5, 1.0, 2.0}) {
    sim->advance_to(t);
    EXPECT_NEAR(value(*sim, "f.y"), 1.0 - std::exp(-sim->time()), 1e-6);
  }
}

TEST(BlockTransferFunction, SecondOrderWithZeroStepResponse) {
  // (2s + 3) / ((s + 1)(s + 2)): step response 3/2 - e^-t - e^-2t / 2.
  auto sim = simulate(diagram(
      {"s: {type: step, time: 0}", "f: {type: transfer_function, num: [2, 3], den: [1, 3, 2]}"},
      {"s.y -> f.u"}));
  for (double t : {0.05, 0.3, 1.0, 2.5}) {
    sim->advance_to(t);
    const double tt = sim->time();
    EXPECT_NEAR(value(*sim, "f.y"), 1.5 - std::exp(-tt) - 0.5 * std::exp(-2.0 * tt), 1e-6);
  }
}

TEST(BlockTransferFunction, BiproperIsNormalisedAndFeedsThrough) {
  // (2s) / (2s + 2) = s / (s + 1): step response e^-t, 1 at t = 0 through D.
  auto sim = simulate(diagram(
      {"s: {type: step, time: 0}", "f: {type: transfer_function, num: [2, 0], den: [2, 2]}"},
      {"s.y -> f.u"}));
  EXPECT_NEAR(value(*sim, "f.y"), 1.0, 1e-12);
  sim->advance_to(0.7);
  EXPECT_NEAR(value(*sim, "f.y"), std::exp(-sim->time()), 1e-6);
}

TEST(BlockTransferFunction, StrictlyProperBreaksAnAlgebraicLoop) {
  // Unity negative feedback around 1/s: closed loop 1/(s+1), step response 1 - e^-t.
  auto sim = simulate(diagram({"s: {type: step, time: 0}", "e: {type: sum, signs: \"+-\"}",
                               "f: {type: transfer_function, num: [1], den: [1, 0]}"},
                              {"s.y -> e.u1", "f.y -> e.u2", "e.y -> f.u"}));
  sim->advance_to(1.5);
  EXPECT_NEAR(value(*sim, "f.y"), 1.0 - std::exp(-sim->time()), 1e-6);
}

TEST(BlockTransferFunction, RejectsAnImproperFunction) {
  const std::string error = compile_error(
      diagram({"s: {type: step}", "f: {type: transfer_function, num: [1, 0, 0], den: [1, 1]}"},
              {"s.y -> f.u"}));
  EXPECT_NE(error.find("test.yaml:7:"), std::string::npos) << error;
  EXPECT_NE(error.find("not proper"), std::string::npos) << error;
}

TEST(BlockLowPass, StepResponseIsFirstOrder) {
  auto sim = simulate(
      diagram({"s: {type: step, time: 0}", "l: {type: low_pass, cutoff: 2}"}, {"s.y -> l.u"}));
  EXPECT_DOUBLE_EQ(value(*sim, "l.y"), 0.0);
  for (double t : {0.01, 0.05, 0.2}) {
    sim->advance_to(t);
    EXPECT_NEAR(value(*sim, "l.y"), 1.0 - std::exp(-2.0 * kPi * 2.0 * sim->time()), 1e-6);
  }
}

TEST(BlockLowPass, StartsAtX0AndDecaysToZeroInput) {
  auto sim = simulate(diagram(
      {"z: {type: constant, value: [0, 0]}", "l: {type: low_pass, cutoff: 0.5, x0: [2, -1]}"},
      {"z.y -> l.u"}));
  EXPECT_DOUBLE_EQ(value(*sim, "l.y", 0), 2.0);
  EXPECT_DOUBLE_EQ(value(*sim, "l.y", 1), -1.0);
  sim->advance_to(0.4);
  const double decay = std::exp(-2.0 * kPi * 0.5 * sim->time());
  EXPECT_NEAR(value(*sim, "l.y", 0), 2.0 * decay, 1e-6);
  EXPECT_NEAR(value(*sim, "l.y", 1), -decay, 1e-6);
}

TEST(BlockLowPass, RejectsANonPositiveCutoff) {
  const std::string error = compile_error(
      diagram({"s: {type: step}", "l: {type: low_pass, cutoff: -1}"}, {"s.y -> l.u"}));
  EXPECT_NE(error.find("test.yaml:7:"), std::string::npos) << error;
}

// ---------------------------------------------------------------------------------------------
// discrete

TEST(BlockUnitDelay, LagsByOneTick) {
  auto sim =
      simulate(diagram({"k: {type: clock}", "d: {type: unit_delay, x0: 5}"}, {"k.y -> d.u"}));
  EXPECT_DOUBLE_EQ(value(*sim, "d.y"), 5.0);
  for (std::int64_t tick = 1; tick <= 30; ++tick) {
    advance_to_tick(*sim, tick);
    EXPECT_NEAR(value(*sim, "d.y"), static_cast<double>(tick - 1) * kStep, 1e-12)
        << "tick " << tick;
  }
}

TEST(BlockUnitDelay, LagsByOnePeriodAtItsOwnRate) {
  auto sim = simulate(
      diagram({"k: {type: clock}", "d: {type: unit_delay, period: 0.01, x0: -1}"}, {"k.y -> d.u"}));
  for (std::int64_t tick = 0; tick <= 45; ++tick) {
    advance_to_tick(*sim, tick);
    const std::int64_t hit = tick / 10;  // the latest hit is at tick 10 * hit
    const double expected = hit == 0 ? -1.0 : static_cast<double>(hit - 1) * 0.01;
    EXPECT_NEAR(value(*sim, "d.y"), expected, 1e-12) << "tick " << tick;
  }
}

TEST(BlockZeroOrderHold, HoldsTheClockAtMultiplesOfItsPeriod) {
  auto sim = simulate(
      diagram({"k: {type: clock}", "h: {type: zero_order_hold, period: 0.01}"}, {"k.y -> h.u"}));
  for (std::int64_t tick = 0; tick <= 35; ++tick) {
    advance_to_tick(*sim, tick);
    EXPECT_NEAR(value(*sim, "h.y"), static_cast<double>(tick / 10) * 0.01, 1e-12)
        << "tick " << tick;
  }
}

TEST(BlockZeroOrderHold, PassesAVectorAtTheBaseRate) {
  auto sim = simulate(diagram({"c: {type: constant, value: [3, -4]}", "h: {type: zero_order_hold}"},
                              {"c.y -> h.u"}));
  ASSERT_EQ(sim->signal("h.y").size(), 2);
  EXPECT_DOUBLE_EQ(value(*sim, "h.y", 0), 3.0);
  EXPECT_DOUBLE_EQ(value(*sim, "h.y", 1), -4.0);
}

TEST(BlockDiscreteIntegrator, ForwardEulerStaircaseAtItsPeriod) {
  auto sim = simulate(diagram({"c: {type: constant, value: 2}",
                               "i: {type: discrete_integrator, period: 0.01, x0: 1, gain: 3}"},
                              {"c.y -> i.u"}));
  for (std::int64_t tick = 0; tick <= 45; ++tick) {
    advance_to_tick(*sim, tick);
    // Each hit adds gain * period * u = 3 * 0.01 * 2 = 0.06; it shows at the next hit.
    EXPECT_NEAR(value(*sim, "i.y"), 1.0 + 0.06 * static_cast<double>(tick / 10), 1e-12)
        << "tick " << tick;
  }
}

TEST(BlockDiscreteIntegrator, ForwardEulerOfTimeAtTheBaseRate) {
  // y[k] = sum_{j<k} h t_j = h^2 k (k - 1) / 2: forward Euler lags the exact t^2 / 2.
  auto sim = simulate(
      diagram({"k: {type: clock}", "i: {type: discrete_integrator, width: 1}"}, {"k.y -> i.u"}));
  advance_to_tick(*sim, 200);
  EXPECT_NEAR(value(*sim, "i.y"), kStep * kStep * 200.0 * 199.0 / 2.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// routing

TEST(BlockMux, ConcatenatesInputsInOrder) {
  auto sim = simulate(diagram({"a: {type: constant, value: [1, 2]}",
                               "b: {type: constant, value: 3}", "m: {type: mux, widths: [2, 1]}"},
                              {"a.y -> m.u1", "b.y -> m.u2"}));
  ASSERT_EQ(sim->signal("m.y").size(), 3);
  EXPECT_DOUBLE_EQ(value(*sim, "m.y", 0), 1.0);
  EXPECT_DOUBLE_EQ(value(*sim, "m.y", 1), 2.0);
  EXPECT_DOUBLE_EQ(value(*sim, "m.y", 2), 3.0);
}

TEST(BlockMux, RejectsAnInputOfTheWrongWidth) {
  const std::string error =
      compile_error(diagram({"a: {type: constant, value: [1, 2, 3]}",
                             "b: {type: constant, value: 3}", "m: {type: mux, widths: [2, 1]}"},
                            {"a.y -> m.u1", "b.y -> m.u2"}));
  EXPECT_FALSE(error.empty());
}

TEST(BlockMux, RejectsAZeroWidth) {
  const std::string error = compile_error(diagram(
      {"a: {type: constant, value: 1}", "m: {type: mux, widths: [1, 0]}"}, {"a.y -> m.u1"}));
  EXPECT_NE(error.find("test.yaml:7:"), std::string::npos) << error;
}

TEST(BlockDemux, SplitsAndRoundTripsThroughMux) {
  auto sim =
      simulate(diagram({"c: {type: constant, value: [1, 2, 3]}", "d: {type: demux, widths: [1, 2]}",
                        "m: {type: mux, widths: [1, 2]}"},
                       {"c.y -> d.u", "d.y1 -> m.u1", "d.y2 -> m.u2"}));
  ASSERT_EQ(sim->signal("d.y1").size(), 1);
  ASSERT_EQ(sim->signal("d.y2").size(), 2);
  EXPECT_DOUBLE_EQ(value(*sim, "d.y1"), 1.0);
  EXPECT_DOUBLE_EQ(value(*sim, "d.y2", 0), 2.0);
  EXPECT_DOUBLE_EQ(value(*sim, "d.y2", 1), 3.0);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(value(*sim, "m.y", i), i + 1.0);
}

TEST(BlockDemux, SplitsATimeVaryingSignal) {
  auto sim =
      simulate(diagram({"k: {type: clock}", "c: {type: constant, value: 7}",
                        "m: {type: mux, widths: [1, 1]}", "d: {type: demux, widths: [1, 1]}"},
                       {"k.y -> m.u1", "c.y -> m.u2", "m.y -> d.u"}));
  sim->advance_to(0.3);
  EXPECT_DOUBLE_EQ(value(*sim, "d.y1"), sim->time());
  EXPECT_DOUBLE_EQ(value(*sim, "d.y2"), 7.0);
}

TEST(BlockSelector, PicksReordersAndRepeatsElements) {
  auto sim = simulate(diagram(
      {"c: {type: constant, value: [10, 20, 30]}", "s: {type: selector, indices: [2, 0, 2]}"},
      {"c.y -> s.u"}));
  ASSERT_EQ(sim->signal("s.y").size(), 3);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y", 0), 30.0);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y", 1), 10.0);
  EXPECT_DOUBLE_EQ(value(*sim, "s.y", 2), 30.0);
}

TEST(BlockSelector, RejectsAnIndexBeyondTheInput) {
  const std::string error = compile_error(
      diagram({"c: {type: constant, value: [10, 20, 30]}", "s: {type: selector, indices: [0, 3]}"},
              {"c.y -> s.u"}));
  EXPECT_FALSE(error.empty());
}

TEST(BlockSelector, RejectsANegativeIndex) {
  const std::string error = compile_error(
      diagram({"c: {type: constant, value: [10, 20, 30]}", "s: {type: selector, indices: [-1]}"},
              {"c.y -> s.u"}));
  EXPECT_NE(error.find("test.yaml:7:"), std::string::npos) << error;
}

}  // namespace
