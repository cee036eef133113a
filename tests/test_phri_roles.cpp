// Tests of the role allocation blocks (paper section 3.4: CRA, WPRA eq. 18-19, DPRA) driven by
// scripted human force profiles, against references integrated by hand piece by piece; and of
// the piecewise_linear source that scripts them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "harness.hpp"
#include "phri/effort_sharing_strategy.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"

namespace {

using tandem::Simulator;
using tandem::testing::compile_error;
using tandem::testing::simulate;

// One piece of a piecewise-constant human force: `force` (N) on [start, end) s.
struct Piece {
  double start, end, force;
};

std::string number(double v) { return std::to_string(v); }

// piecewise_linear parameters of a piecewise-constant profile (a jump at each piece's start).
std::string profile(const std::vector<Piece>& pieces) {
  std::string times = "[", values = "[";
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Piece& p = pieces[i];
    if (i > 0) {
      times += ", ";
      values += ", ";
    }
    times += number(p.start) + ", " + number(p.end);
    values += number(p.force) + ", " + number(p.force);
  }
  return "times: " + times + "], values: " + values + "]";
}

// A diagram at 1 kHz (the role block on line 7): the profile into `role` (of `role_type` with
// `role_parameters`), an expected direction of +1.
std::string role_diagram(const std::vector<Piece>& pieces, const std::string& role_type,
                         const std::string& role_parameters = "", double duration = 30.0) {
  return "name: t\nrate: 1000\nduration: " + number(duration) +
         "\nblocks:\n"
         "  human: {type: piecewise_linear, " +
         profile(pieces) +
         "}\n"
         "  expected: {type: constant, value: 1}\n"
         "  role: {type: " +
         role_type + role_parameters +
         "}\n"
         "wires:\n  - human.y -> role.human\n  - expected.y -> role.expected\n";
}

// alpha at time t of a rate that is constant on each piece, saturated to [-1, 1]: on a piece
// with rate r starting at a with value x(a), x(t) = clamp(x(a) + r (t - a), -1, 1). `rates`
// has one rate (1/s) per piece.
double piecewise_reference(const std::vector<Piece>& pieces, const std::vector<double>& rates,
                           double x0, double t) {
  double x = x0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const double a = pieces[i].start, b = pieces[i].end;
    if (t <= a) break;
    x = std::clamp(x + rates[i] * (std::min(t, b) - a), -1.0, 1.0);
  }
  return x;
}

// ---------------------------------------------------------------------------------------------
// agreement indicator (eq. 19)

TEST(PhriRoleAgreement, IsZeroOnlyForANonZeroForceAgainstTheExpectedDirection) {
  using tandem::phri::agreement_indicator;
  EXPECT_EQ(agreement_indicator(5.0, 1.0), 1);    // agreement
  EXPECT_EQ(agreement_indicator(0.0, 1.0), 1);    // silence
  EXPECT_EQ(agreement_indicator(0.0, -3.0), 1);   // silence
  EXPECT_EQ(agreement_indicator(-5.0, 1.0), 0);   // disagreement
  EXPECT_EQ(agreement_indicator(5.0, -1.0), 0);   // disagreement
  EXPECT_EQ(agreement_indicator(-0.1, -2.0), 1);  // agreement, negative expected direction
  EXPECT_EQ(agreement_indicator(2.0, 0.0), 0);    // nothing expected: any push disagrees
}

// ---------------------------------------------------------------------------------------------
// CRA

TEST(PhriRoleConstant, HoldsItsAlpha) {
  auto sim = simulate(role_diagram({{0, 5, 20}, {5, 10, -20}}, "role_constant", ", alpha: 0.3"));
  EXPECT_DOUBLE_EQ(sim->signal("role.alpha")(0), 0.3);
  sim->advance_to(7.0);
  EXPECT_DOUBLE_EQ(sim->signal("role.alpha")(0), 0.3);
}

TEST(PhriRoleConstant, DefaultsToBalancedEffort) {
  auto sim = simulate(role_diagram({{0, 1, 20}}, "role_constant"));
  sim->advance_to(0.5);
  EXPECT_DOUBLE_EQ(sim->signal("role.alpha")(0), 0.0);
}

// ---------------------------------------------------------------------------------------------
// WPRA

// Pieces with their rates by eq. 18 at the paper's numbers (tau+ = 0.02, tau- = -0.04 1/(N s),
// threshold 10 N), typed by hand:
const std::vector<Piece> kWeightedPieces = {
    {0, 2, 0},      // silence: tau+ thr = 0.2 /s                   -1 -> -0.6
    {2, 5, 25},     // agreement: tau+ 25 = 0.5 /s                -0.6 -> 0.9
    {5, 6, 30},     // agreement: 0.6 /s, saturates at 1 (5.1667 s) 0.9 -> 1
    {6, 8, -15},    // disagreement: tau- 15 = -0.6 /s               1 -> -0.2
    {8, 10, 5},     // agreement below threshold: 0.2 /s          -0.2 -> 0.2
    {10, 13, -30},  // disagreement: -1.2 /s, saturates at -1      0.2 -> -1
    {13, 15, -5},   // disagreement below threshold: -0.2 /s, held at -1
    {15, 17, 0},    // silence: 0.2 /s                              -1 -> -0.6
};
const std::vector<double> kWeightedRates = {0.2, 0.5, 0.6, -0.6, 0.2, -1.2, -0.2, 0.2};

TEST(PhriRoleWeighted, MatchesTheHandIntegratedReference) {
  auto sim = simulate(role_diagram(kWeightedPieces, "role_weighted"));
  EXPECT_DOUBLE_EQ(sim->signal("role.alpha")(0), -1.0);
  for (double t = 0.25; t <= 17.0 + 1e-9; t += 0.25) {
    sim->advance_to(t);
    const double reference = piecewise_reference(kWeightedPieces, kWeightedRates, -1.0, t);
    EXPECT_NEAR(sim->signal("role.alpha")(0), reference, 1e-9) << "t = " << t;
  }
  // Spot values from the table above.
  sim = simulate(role_diagram(kWeightedPieces, "role_weighted"));
  sim->advance_to(5.0);
  EXPECT_NEAR(sim->signal("role.alpha")(0), 0.9, 1e-9);
  sim->advance_to(6.0);
  EXPECT_NEAR(sim->signal("role.alpha")(0), 1.0, 1e-12);
  sim->advance_to(8.0);
  EXPECT_NEAR(sim->signal("role.alpha")(0), -0.2, 1e-9);
  sim->advance_to(14.0);
  EXPECT_NEAR(sim->signal("role.alpha")(0), -1.0, 1e-12);
}

TEST(PhriRoleWeighted, IntegratesAtItsOwnPeriod) {
  // At period 10 ms alpha changes only every 10 ticks, by 10 ms times the rate.
  auto sim = simulate(role_diagram(kWeightedPieces, "role_weighted", ", period: 0.01"));
  sim->advance_to(1.005);
  EXPECT_NEAR(sim->signal("role.alpha")(0), -1.0 + 0.2 * 1.0, 1e-9);  // held since 1.0 s
  for (double t : {1.5, 3.0, 5.5, 7.0, 9.0, 12.0, 16.0}) {
    sim->advance_to(t);
    EXPECT_NEAR(sim->signal("role.alpha")(0),
                piecewise_reference(kWeightedPieces, kWeightedRates, -1.0, t), 1e-9)
        << "t = " << t;
  }
}

TEST(PhriRoleWeighted, ParametersChangeTheRates) {
  // tau+ = 0.1, threshold 2 N, alpha0 = 0: 1 N of agreement is silence, at 0.2 /s.
  auto sim = simulate(
      role_diagram({{0, 10, 1}}, "role_weighted", ", tau_plus: 0.1, threshold: 2, alpha0: 0"));
  EXPECT_DOUBLE_EQ(sim->signal("role.alpha")(0), 0.0);
  sim->advance_to(2.0);
  EXPECT_NEAR(sim->signal("role.alpha")(0), 0.4, 1e-9);
}

TEST(PhriRoleWeighted, RejectsBadParameters) {
  EXPECT_NE(compile_error(role_diagram({{0, 1, 0}}, "role_weighted", ", alpha0: 2")).find("alpha0"),
            std::string::npos);
  EXPECT_NE(compile_error(role_diagram({{0, 1, 0}}, "role_weighted", ", tau_minus: 0.04"))
                .find("test.yaml:7:"),
            std::string::npos);
  EXPECT_NE(compile_error(role_diagram({{0, 1, 0}}, "role_weighted", ", threshold: -1"))
                .find("threshold"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// DPRA

// alpha^ rates at the paper's numbers (tau+ = 0.2, tau- = -2 /s), typed by hand:
const std::vector<Piece> kDiscretePieces = {
    {0, 9, 0},     // silence: 0.2 /s            -1 -> 0.8
    {9, 10, -20},  // disagreement: -2 /s       0.8 -> -1 (at 9.9 s)
    {10, 14, 15},  // agreement: 0.2 /s          -1 -> -0.2
};
const std::vector<double> kDiscreteRates = {0.2, -2.0, 0.2};
// With h = 0.2 the quantiser switches -1 -> 0 above -0.4 (t = 3), 0 -> 1 above 0.6 (t = 8),
// 1 -> 0 below 0.4 (t = 9.2), 0 -> -1 below -0.6 (t = 9.7), -1 -> 0 above -0.4 (t = 13).
struct LevelSwitch {
  double time, level;
};
const std::vector<LevelSwitch> kDiscreteSwitches = {
    {3.0, 0.0}, {8.0, 1.0}, {9.2, 0.0}, {9.7, -1.0}, {13.0, 0.0}};

double reference_level(double t) {
  double level = -1.0;
  for (const LevelSwitch& s : kDiscreteSwitches)
    if (t > s.time) level = s.level;
  return level;
}

// alpha ramps at 2 /s from where it is toward the level set at each switch.
double reference_alpha(double t) {
  double alpha = -1.0, since = 0.0, target = -1.0;
  for (const LevelSwitch& s : kDiscreteSwitches) {
    if (t <= s.time) break;
    const double reached = (s.time - since) * 2.0;
    alpha = target > alpha ? std::min(target, alpha + reached) : std::max(target, alpha - reached);
    since = s.time;
    target = s.level;
  }
  const double reached = (t - since) * 2.0;
  return target > alpha ? std::min(target, alpha + reached) : std::max(target, alpha - reached);
}

TEST(PhriRoleDiscrete, InternalParameterMatchesTheHandIntegratedReference) {
  auto sim = simulate(role_diagram(kDiscretePieces, "role_discrete"));
  for (double t = 0.0; t <= 14.0 + 1e-9; t += 0.1) {
    sim->advance_to(t);
    EXPECT_NEAR(sim->signal("role.internal")(0),
                piecewise_reference(kDiscretePieces, kDiscreteRates, -1.0, t), 1e-9)
        << "t = " << t;
  }
}

TEST(PhriRoleDiscrete, QuantisedLevelAndRamp) {
  auto sim = simulate(role_diagram(kDiscretePieces, "role_discrete"));
  EXPECT_DOUBLE_EQ(sim->signal("role.alpha")(0), -1.0);
  EXPECT_DOUBLE_EQ(sim->signal("role.level")(0), -1.0);
  for (double t = 0.05; t <= 14.0 + 1e-9; t += 0.05) {
    sim->advance_to(t);
    const double alpha = sim->signal("role.alpha")(0);
    const double level = sim->signal("role.level")(0);
    // A switch may land one tick either side of its nominal time (alpha^ meets the threshold
    // on a tick); away from the switches the level is exact and alpha within one ramp step.
    bool near_switch = false;
    for (const LevelSwitch& s : kDiscreteSwitches)
      if (std::abs(t - s.time) < 0.0015) near_switch = true;
    if (!near_switch) {
      EXPECT_DOUBLE_EQ(level, reference_level(t)) << "t = " << t;
    }
    EXPECT_NEAR(alpha, reference_alpha(t), 2.0 * 1e-3 + 1e-9) << "t = " << t;
    EXPECT_TRUE(level == -1.0 || level == 0.0 || level == 1.0) << level;
    EXPECT_GE(alpha, -1.0);
    EXPECT_LE(alpha, 1.0);
  }
  // Spot values: the ramp reaches each level and stops there.
  sim = simulate(role_diagram(kDiscretePieces, "role_discrete"));
  sim->advance_to(3.25);
  EXPECT_NEAR(sim->signal("role.alpha")(0), -0.5, 2.1e-3);
  sim->advance_to(7.0);
  EXPECT_DOUBLE_EQ(sim->signal("role.alpha")(0), 0.0);
  sim->advance_to(8.9);
  EXPECT_DOUBLE_EQ(sim->signal("role.alpha")(0), 1.0);
  sim->advance_to(12.0);
  EXPECT_DOUBLE_EQ(sim->signal("role.alpha")(0), -1.0);
}

// The number of times `role.level` changes while stepping to `end`.
int level_changes(Simulator& sim, double end) {
  int changes = 0;
  double level = sim.signal("role.level")(0);
  while (sim.time() < end - 1e-9) {
    sim.step();
    const double now = sim.signal("role.level")(0);
    if (now != level) ++changes;
    level = now;
  }
  return changes;
}

// alpha^ rises from -1 to -0.45 in 2.75 s of silence, then oscillates between -0.55 and -0.35:
// 50 ms of disagreement (-0.1), then cycles of 1 s of agreement (+0.2) and 100 ms of
// disagreement (-0.2). It crosses -0.5 (the switching point without hysteresis) twice a cycle.
std::vector<Piece> hovering_profile(int cycles) {
  std::vector<Piece> pieces = {{0.0, 2.75, 0.0}, {2.75, 2.8, -10.0}};
  double t = 2.8;
  for (int i = 0; i < cycles; ++i) {
    pieces.push_back({t, t + 1.0, 10.0});
    pieces.push_back({t + 1.0, t + 1.1, -10.0});
    t += 1.1;
  }
  return pieces;
}

TEST(PhriRoleDiscrete, HysteresisPreventsChattering) {
  const int cycles = 8;
  const double end = 2.8 + 1.1 * cycles;
  // With the band of 0.2: one switch up (above -0.4), never back down (below -0.6).
  auto with_band = simulate(role_diagram(hovering_profile(cycles), "role_discrete"));
  EXPECT_EQ(level_changes(*with_band, end), 1);
  EXPECT_DOUBLE_EQ(with_band->signal("role.level")(0), 0.0);
  EXPECT_GE(with_band->signal("role.internal")(0), -0.56);
  EXPECT_LE(with_band->signal("role.internal")(0), -0.34);
  // Without it the level follows every crossing of -0.5.
  auto without =
      simulate(role_diagram(hovering_profile(cycles), "role_discrete", ", hysteresis: 0"));
  EXPECT_GE(level_changes(*without, end), 2 * cycles);
}

TEST(PhriRoleDiscrete, Alpha0SetsTheStartingLevel) {
  auto sim = simulate(role_diagram({{0, 1, 0}}, "role_discrete", ", alpha0: 0.1"));
  EXPECT_DOUBLE_EQ(sim->signal("role.level")(0), 0.0);
  EXPECT_DOUBLE_EQ(sim->signal("role.internal")(0), 0.1);
  EXPECT_DOUBLE_EQ(sim->signal("role.alpha")(0), 0.1);
  sim->advance_to(0.5);  // the ramp takes alpha to the level in 50 ms and holds it
  EXPECT_DOUBLE_EQ(sim->signal("role.alpha")(0), 0.0);
}

// Sign flips of +-5 N every 50 ms for 10 s (an estimate's noise around zero).
std::vector<Piece> flipping_profile(double force) {
  std::vector<Piece> pieces;
  for (int i = 0; i < 200; ++i)
    pieces.push_back({0.05 * i, 0.05 * (i + 1), i % 2 ? -force : force});
  return pieces;
}

TEST(PhriRoleDiscrete, SubThresholdSignFlipsAreSilentAgreement) {
  // Below the 10 N threshold (section 3.4.2: "a neutral human force input which is treated as
  // silent agreement") xi = 1 throughout: alpha^ = -1 + 0.2 t, level 0 above -0.4 (3 s), 1
  // above 0.6 (8 s).
  auto sim = simulate(role_diagram(flipping_profile(5.0), "role_discrete"));
  sim->advance_to(5.0);
  EXPECT_NEAR(sim->signal("role.internal")(0), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(sim->signal("role.level")(0), 0.0);
  sim->advance_to(9.0);
  EXPECT_NEAR(sim->signal("role.internal")(0), 0.8, 1e-9);
  EXPECT_DOUBLE_EQ(sim->signal("role.level")(0), 1.0);
  // Without the band (eq. 19 alone) every -5 N half is disagreement at -2 /s: over a 0.1 s
  // cycle alpha^ moves by 0.05 (0.2 - 2) = -0.09, so it stays at -1 and so does the level.
  auto bare = simulate(role_diagram(flipping_profile(5.0), "role_discrete", ", threshold: 0"));
  bare->advance_to(9.0);
  EXPECT_LE(bare->signal("role.internal")(0), -1.0 + 0.2 * 0.05 + 1e-9);
  EXPECT_DOUBLE_EQ(bare->signal("role.level")(0), -1.0);
  // The same flips at 12 N are beyond the threshold: disagreement half the time again.
  auto strong = simulate(role_diagram(flipping_profile(12.0), "role_discrete"));
  strong->advance_to(9.0);
  EXPECT_DOUBLE_EQ(strong->signal("role.level")(0), -1.0);
}

TEST(PhriRoleDiscrete, DisagreementBeyondTheThresholdSwitchesDown) {
  // From maximum effort (alpha0 = 1): 1 s of -9 N (neutral: alpha^ held at its bound 1), then
  // 1 s of -11 N (disagreement, -2 /s): alpha^ = 1 - 2 (t - 1), level 0 below 0.4 (1.3 s),
  // -1 below -0.6 (1.8 s).
  const std::vector<Piece> pieces = {{0, 1, -9}, {1, 2, -11}};
  auto sim = simulate(role_diagram(pieces, "role_discrete", ", alpha0: 1"));
  sim->advance_to(1.0);
  EXPECT_DOUBLE_EQ(sim->signal("role.internal")(0), 1.0);
  EXPECT_DOUBLE_EQ(sim->signal("role.level")(0), 1.0);
  sim->advance_to(1.25);
  EXPECT_NEAR(sim->signal("role.internal")(0), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(sim->signal("role.level")(0), 1.0);
  sim->advance_to(1.5);
  EXPECT_DOUBLE_EQ(sim->signal("role.level")(0), 0.0);
  sim->advance_to(1.95);
  EXPECT_NEAR(sim->signal("role.internal")(0), -0.9, 1e-9);
  EXPECT_DOUBLE_EQ(sim->signal("role.level")(0), -1.0);
  // A threshold of 12 N makes the -11 N neutral too.
  auto high = simulate(role_diagram(pieces, "role_discrete", ", alpha0: 1, threshold: 12"));
  high->advance_to(1.95);
  EXPECT_DOUBLE_EQ(high->signal("role.level")(0), 1.0);
}

TEST(PhriRoleDiscrete, RejectsBadParameters) {
  EXPECT_NE(compile_error(role_diagram({{0, 1, 0}}, "role_discrete", ", hysteresis: 1"))
                .find("test.yaml:7:"),
            std::string::npos);
  EXPECT_NE(
      compile_error(role_diagram({{0, 1, 0}}, "role_discrete", ", tau_blend: 0")).find("tau_blend"),
      std::string::npos);
  EXPECT_NE(
      compile_error(role_diagram({{0, 1, 0}}, "role_discrete", ", alpha0: -1.5")).find("alpha0"),
      std::string::npos);
  EXPECT_NE(compile_error(role_diagram({{0, 1, 0}}, "role_discrete", ", threshold: -1"))
                .find("threshold"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// piecewise_linear

std::string source_diagram(const std::string& parameters) {
  return "name: t\nrate: 1000\nduration: 10\nblocks:\n"
         "  s: {type: piecewise_linear, " +
         parameters + "}\nwires: []\n";
}

TEST(PiecewiseLinear, InterpolatesAndHoldsOutside) {
  auto sim = simulate(source_diagram("times: [1, 2, 4], values: [10, 20, 0]"));
  ASSERT_EQ(sim->signal("s.y").size(), 1);
  EXPECT_DOUBLE_EQ(sim->signal("s.y")(0), 10.0);  // held before the first time
  const std::vector<std::pair<double, double>> expected = {{0.5, 10.0}, {1.0, 10.0}, {1.25, 12.5},
                                                           {2.0, 20.0}, {3.0, 10.0}, {3.5, 5.0},
                                                           {4.0, 0.0},  {6.0, 0.0}};
  for (const auto& [t, y] : expected) {
    sim->advance_to(t);
    EXPECT_NEAR(sim->signal("s.y")(0), y, 1e-12) << "t = " << t;
  }
}

TEST(PiecewiseLinear, EqualTimesMakeARightContinuousJump) {
  auto sim = simulate(source_diagram("times: [0, 1, 1, 2], values: [0, 5, -3, -3]"));
  sim->advance_to(0.999);
  EXPECT_NEAR(sim->signal("s.y")(0), 4.995, 1e-12);
  sim->step();  // t = 1: already the later value
  EXPECT_DOUBLE_EQ(sim->signal("s.y")(0), -3.0);
  sim->advance_to(1.5);
  EXPECT_DOUBLE_EQ(sim->signal("s.y")(0), -3.0);
}

TEST(PiecewiseLinear, OnePointIsAConstant) {
  auto sim = simulate(source_diagram("times: [3], values: [7]"));
  EXPECT_DOUBLE_EQ(sim->signal("s.y")(0), 7.0);
  sim->advance_to(5.0);
  EXPECT_DOUBLE_EQ(sim->signal("s.y")(0), 7.0);
}

TEST(PiecewiseLinear, FeedsAContinuousState) {
  // The integral of a ramp from 0 to 2 over [0, 1] s, then 2 held: 1 + 2 (t - 1).
  const std::string yaml =
      "name: t\nrate: 1000\nduration: 3\nsolver: {method: arkode-erk, order: 4}\nblocks:\n"
      "  s: {type: piecewise_linear, times: [0, 1], values: [0, 2]}\n"
      "  i: {type: integrator}\n"
      "wires:\n  - s.y -> i.u\n";
  auto sim = simulate(yaml);
  sim->advance_to(2.0);
  EXPECT_NEAR(sim->signal("i.y")(0), 3.0, 1e-9);
}

TEST(PiecewiseLinear, RejectsMismatchedLengths) {
  const std::string error = compile_error(source_diagram("times: [0, 1, 2], values: [0, 1]"));
  EXPECT_NE(error.find("test.yaml:5:"), std::string::npos) << error;
  EXPECT_NE(error.find("values"), std::string::npos) << error;
}

TEST(PiecewiseLinear, RejectsDecreasingTimes) {
  const std::string error = compile_error(source_diagram("times: [0, 2, 1], values: [0, 1, 2]"));
  EXPECT_NE(error.find("test.yaml:5:"), std::string::npos) << error;
  EXPECT_NE(error.find("non-decreasing"), std::string::npos) << error;
}

TEST(PiecewiseLinear, RejectsEmptyAndMissingParameters) {
  EXPECT_NE(compile_error(source_diagram("times: [], values: []")).find("at least one"),
            std::string::npos);
  EXPECT_NE(compile_error(source_diagram("times: [0, 1]")).find("values"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// the Figure 7 diagrams

TEST(PhriRoleFigure7, WeightedDiagramCompilesAndShowsTheRoles) {
  const std::string path = std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure7_wpra.yaml";
  EXPECT_NO_THROW(tandem::compile(tandem::load_diagram_file(path)));
  tandem::SimulatorOptions options;
  options.write_log = false;
  Simulator sim(tandem::compile(tandem::load_diagram_file(path)), options);
  sim.initialize();
  EXPECT_DOUBLE_EQ(sim.signal("role.alpha")(0), -1.0);
  sim.advance_to(8.5);  // after agreement and silence: maximum robot effort
  EXPECT_DOUBLE_EQ(sim.signal("role.alpha")(0), 1.0);
  sim.advance_to(11.5);  // after the disagreement: minimum robot effort
  EXPECT_DOUBLE_EQ(sim.signal("role.alpha")(0), -1.0);
  sim.advance_to(20.0);  // agreement again
  EXPECT_DOUBLE_EQ(sim.signal("role.alpha")(0), 1.0);
}

TEST(PhriRoleFigure7, DiscreteDiagramCompilesAndShowsTheLevels) {
  const std::string path = std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure7_dpra.yaml";
  tandem::SimulatorOptions options;
  options.write_log = false;
  Simulator sim(tandem::compile(tandem::load_diagram_file(path)), options);
  sim.initialize();
  sim.advance_to(5.0);
  EXPECT_DOUBLE_EQ(sim.signal("role.level")(0), 0.0);
  sim.advance_to(8.5);
  EXPECT_DOUBLE_EQ(sim.signal("role.level")(0), 1.0);
  sim.advance_to(11.0);
  EXPECT_DOUBLE_EQ(sim.signal("role.level")(0), -1.0);
  EXPECT_DOUBLE_EQ(sim.signal("role.alpha")(0), -1.0);
  sim.advance_to(17.0);
  EXPECT_DOUBLE_EQ(sim.signal("role.level")(0), 0.0);
}

}  // namespace
