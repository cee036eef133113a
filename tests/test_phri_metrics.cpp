// Tests of effort_metrics (section 6.1 of the paper): completion time, mean forces, work of
// the agents and on the table, amount of disagreement and the alpha histogram, on scripted
// inputs with answers computed by hand, read through Simulator::report().

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <numeric>
#include <string>
#include <vector>

#include "harness.hpp"

namespace {

using tandem::Report;
using tandem::Simulator;
using tandem::testing::compile_error;
using tandem::testing::simulate;

constexpr double kStep = 1.0e-3;  // s, base step (rate 1000)
constexpr double kDiscard = 0.3;  // s, default `discard`
constexpr double kCutoff = 15.0;  // Hz, default `cutoff`

// The inputs of one metrics block, each a block definition (YAML flow map) named h, r, p, v,
// al, d, ra (the robot's applied force); `extra` adds blocks and `extra_wires` wires.
struct Inputs {
  std::string human = "{type: constant, value: [0, 0]}";
  std::string robot = "{type: constant, value: [0, 0, 0]}";
  std::string pose = "{type: constant, value: [0, 0, 0]}";
  std::string velocity = "{type: constant, value: [0, 0, 0]}";
  std::string alpha = "{type: constant, value: 0}";
  std::string done = "{type: constant, value: 0}";
  std::string applied = "{type: constant, value: [0, 0]}";
  std::string parameters;  // appended to the metrics block, e.g. ", bins: 4"
  std::vector<std::string> extra;
  std::vector<std::string> extra_wires;
  std::string human_port = "h.y";
};

std::string metrics_diagram(const Inputs& in) {
  std::string text =
      "name: t\nrate: 1000\nduration: 10\nsolver: {method: arkode-erk, order: 4, substeps: 1}\n"
      "blocks:\n";
  text += "  h: " + in.human + "\n  r: " + in.robot + "\n  p: " + in.pose +
          "\n  v: " + in.velocity + "\n  al: " + in.alpha + "\n  d: " + in.done +
          "\n  ra: " + in.applied + "\n";
  for (const auto& block : in.extra) text += "  " + block + "\n";
  text += "  m: {type: effort_metrics" + in.parameters + "}\n";
  text += "wires:\n  - " + in.human_port +
          " -> m.human\n  - r.y -> m.robot\n  - p.y -> m.pose\n  - v.y -> m.velocity\n"
          "  - al.y -> m.alpha\n  - d.y -> m.done\n  - ra.y -> m.robot_applied\n";
  for (const auto& wire : in.extra_wires) text += "  - " + wire + "\n";
  return text;
}

// Runs the diagram to `t` and returns the report.
Report run_to(const Inputs& in, double t) {
  auto sim = simulate(metrics_diagram(in));
  sim->advance_to(t);
  return sim->report();
}

// Sets the robot's measured wrench (no torque) and its applied force to the same (fx, fy).
void robot_force(Inputs& in, const std::string& fx, const std::string& fy) {
  in.robot = "{type: constant, value: [0, " + fx + ", " + fy + "]}";
  in.applied = "{type: constant, value: [" + fx + ", " + fy + "]}";
}

const std::vector<double>& entry(const Report& report, const std::string& name) {
  for (const auto& e : report)
    if (e.name == name) return e.values;
  static const std::vector<double> none;
  ADD_FAILURE() << "no report entry " << name;
  return none;
}

double scalar(const Report& report, const std::string& name) {
  const auto& values = entry(report, name);
  return values.empty() ? NAN : values[0];
}

TEST(PhriMetrics, ReportsEveryMeasureInOrder) {
  const Report report = run_to(Inputs{}, 1.0);
  std::vector<std::string> names;
  for (const auto& e : report) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{
                       "completion_time", "human_mean_force", "robot_mean_force", "human_work",
                       "robot_work", "table_work", "adi", "adi_measured", "alpha_histogram"}));
  EXPECT_EQ(entry(report, "alpha_histogram").size(), 20u);
  for (const auto& e : report)
    if (e.name != "alpha_histogram") {
      EXPECT_EQ(e.values.size(), 1u) << e.name;
    }
}

TEST(PhriMetrics, ConstantForceAndVelocityGiveWorkAndMeanForce) {
  // Table not turning, so every grasp point moves with v = (0.5, 0.2). Accumulated from 0.3 s
  // to T = 2 s: 1.7 s.
  Inputs in;
  in.human = "{type: constant, value: [3, 4]}";      // |f_1| = 5
  in.robot = "{type: constant, value: [2, -6, 8]}";  // |f_2| = 10, torque 2 N m
  in.velocity = "{type: constant, value: [0, 0.5, 0.2]}";
  const double duration = 2.0 - kDiscard;
  const Report report = run_to(in, 2.0);
  EXPECT_NEAR(scalar(report, "completion_time"), 2.0, 1e-12);
  EXPECT_NEAR(scalar(report, "human_mean_force"), 5.0, 1e-12);
  EXPECT_NEAR(scalar(report, "robot_mean_force"), 10.0, 1e-12);
  EXPECT_NEAR(scalar(report, "human_work"), std::abs(3 * 0.5 + 4 * 0.2) * duration, 1e-9);
  EXPECT_NEAR(scalar(report, "robot_work"), std::abs(-6 * 0.5 + 8 * 0.2) * duration, 1e-9);
  // u_c = G_1 f_1 + G_2 u_2,m; with phi' = 0 only its forces (3 - 6, 4 + 8) do work.
  EXPECT_NEAR(scalar(report, "table_work"), std::abs(-3 * 0.5 + 12 * 0.2) * duration, 1e-9);
  EXPECT_NEAR(scalar(report, "adi"), 0.0, 1e-12);  // both push along +y^C: no disagreement
}

TEST(PhriMetrics, WorkUsesTheGraspPointVelocitiesOfATurningTable) {
  const double phi = 0.7, s = std::sin(phi), c = std::cos(phi);
  const double w = 0.2, vx = 0.1, vy = -0.3;  // phi', x', y'
  Inputs in;
  in.human = "{type: constant, value: [3, 4]}";
  in.robot = "{type: constant, value: [1, -6, 8]}";
  in.pose = "{type: constant, value: [0.7, 2, 3]}";
  in.velocity = "{type: constant, value: [0.2, 0.1, -0.3]}";
  const double duration = 1.5 - kDiscard;
  const Report report = run_to(in, 1.5);
  // Human's grasp at -R r_1c = (0.9 s, -0.9 c) from the centre moves with
  // v + w x arm = (vx + 0.9 c w, vy + 0.9 s w); the robot's at (-0.9 s, 0.9 c) with
  // (vx - 0.9 c w, vy - 0.9 s w).
  const double p1 = 3 * (vx + 0.9 * c * w) + 4 * (vy + 0.9 * s * w);
  const double p2 = -6 * (vx - 0.9 * c * w) + 8 * (vy - 0.9 * s * w);
  EXPECT_NEAR(scalar(report, "human_work"), std::abs(p1) * duration, 1e-9);
  EXPECT_NEAR(scalar(report, "robot_work"), std::abs(p2) * duration, 1e-9);
  // u_c: torque = arm_1 x f_1 + 1 + arm_2 x f_2, forces (-3, 12).
  const double torque = (0.9 * s * 4 + 0.9 * c * 3) + 1.0 + (-0.9 * s * 8 - 0.9 * c * -6);
  const double table_power = torque * w - 3 * vx + 12 * vy;
  EXPECT_NEAR(scalar(report, "table_work"), std::abs(table_power) * duration, 1e-9);
  // The power on the table is the agents' powers plus the robot's torque times phi'.
  EXPECT_NEAR(table_power, p1 + p2 + 1.0 * w, 1e-12);
}

// Both ADIs of the same robot force (measured = applied) and the expected value.
void expect_adi(const Inputs& in, double expected, double tolerance) {
  const Report report = run_to(in, 2.0);
  EXPECT_NEAR(scalar(report, "adi"), expected, tolerance);
  EXPECT_NEAR(scalar(report, "adi_measured"), expected, tolerance);
}

TEST(PhriMetrics, OppositePushesAlongTheTableAreDisagreementOfTheSmallerForce) {
  // The human pushes +5 N along y^C, the robot -8 N: |u_I| = 5 N, ADI = 5 N (T - 0.3 s).
  Inputs in;
  in.human = "{type: constant, value: [0, 5]}";
  robot_force(in, "0", "-8");
  expect_adi(in, 5.0 * (2.0 - kDiscard), 1e-9);
  // The same pushes with the table turned by 0.7 rad, so along y^C = (-sin, cos).
  const double s = std::sin(0.7), c = std::cos(0.7);
  in.pose = "{type: constant, value: [0.7, 0, 0]}";
  in.human =
      "{type: constant, value: [" + std::to_string(-5 * s) + ", " + std::to_string(5 * c) + "]}";
  robot_force(in, std::to_string(8 * s), std::to_string(-8 * c));
  expect_adi(in, 5.0 * (2.0 - kDiscard), 1e-5);
  // The robot the weaker one: u_I = -u_2,y^C, |u_I| = 3.
  in.pose = "{type: constant, value: [0, 0, 0]}";
  in.human = "{type: constant, value: [0, -7]}";
  robot_force(in, "0", "3");
  expect_adi(in, 3.0 * (2.0 - kDiscard), 1e-9);
}

TEST(PhriMetrics, DisagreementIsOnTheAppliedWrenchesTheMeasuredOneBesideIt) {
  // Section 6.1.3 on the applied wrenches. The human pushes +6 N along y^C. The robot applies
  // -4 N (it disagrees) while its sensor reads +2 N (its admittance is carried along):
  // adi = min(6, 4) = 4 N over 1.7 s = 6.8 N s; on the measured wrench the signs agree, 0.
  Inputs in;
  in.human = "{type: constant, value: [0, 6]}";
  in.applied = "{type: constant, value: [0, -4]}";
  in.robot = "{type: constant, value: [0, 0, 2]}";
  Report report = run_to(in, 2.0);
  EXPECT_NEAR(scalar(report, "adi"), 4.0 * 1.7, 1e-9);
  EXPECT_DOUBLE_EQ(scalar(report, "adi_measured"), 0.0);
  // Minimum robot effort: the robot applies nothing along y^C (|u_I| = min(6, 0) = 0), and
  // its sensor reads the rendered damping -D_r v = -100 N s/m x 0.1 m/s = -10 N against the
  // human's push: adi = 0, adi_measured = min(6, 10) = 6 N over 1.7 s.
  in.applied = "{type: constant, value: [3, 0]}";  // sideways only: not along y^C
  in.robot = "{type: constant, value: [0, 0, -10]}";
  report = run_to(in, 2.0);
  EXPECT_DOUBLE_EQ(scalar(report, "adi"), 0.0);
  EXPECT_NEAR(scalar(report, "adi_measured"), 6.0 * 1.7, 1e-9);
  // The applied force is low-pass filtered like the others: a -4 N step of the robot's
  // applied force at 1 s against the human's 6 N gives 4 (1 - p^(n+1)) on the n-th sample
  // after it (p = exp(-2 pi 15 Hz h)), the same sum as the force filter's test.
  in.applied = "{type: gain, k: [[0], [-4]]}";
  in.extra = {"s: {type: step, time: 1.0, after: 1}"};
  in.extra_wires = {"s.y -> ra.u"};
  in.robot = "{type: constant, value: [0, 0, 0]}";
  const double p = std::exp(-2.0 * M_PI * kCutoff * kStep);
  const int n = 1000;  // samples 1.000 .. 1.999 s
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double filtered = 4.0 * (1.0 - std::pow(p, k + 1));
    if (filtered >= 1.0) sum += filtered;  // |u_I| below 1 N is no disagreement
  }
  EXPECT_NEAR(scalar(run_to(in, 2.0), "adi"), sum * kStep, 1e-9);
}

TEST(PhriMetrics, DisagreementBelowTheThresholdCountsAsNone) {
  Inputs in;
  in.human = "{type: constant, value: [0, 0.8]}";
  robot_force(in, "0", "-8");
  expect_adi(in, 0.0, 0.0);
  in.parameters = ", disagreement_threshold: 0.5";
  expect_adi(in, 0.8 * (2.0 - kDiscard), 1e-9);
  // Sideways forces (along x^C) are not disagreement whatever their signs.
  in.parameters = "";
  in.human = "{type: constant, value: [20, 0]}";
  robot_force(in, "-20", "0");
  expect_adi(in, 0.0, 0.0);
}

TEST(PhriMetrics, DoneEndsTheTrialAndSetsTheCompletionTime) {
  Inputs in;
  in.human = "{type: constant, value: [0, 5]}";
  robot_force(in, "0", "-8");
  in.velocity = "{type: constant, value: [0, 0, 0.5]}";
  in.done = "{type: step, time: 1.5}";
  const Report report = run_to(in, 3.0);
  EXPECT_NEAR(scalar(report, "completion_time"), 1.5, 1e-12);
  EXPECT_NEAR(scalar(report, "adi"), 5.0 * (1.5 - kDiscard), 1e-9);
  EXPECT_NEAR(scalar(report, "human_work"), 5.0 * 0.5 * (1.5 - kDiscard), 1e-9);
  EXPECT_NEAR(scalar(report, "human_mean_force"), 5.0, 1e-12);
  EXPECT_NEAR(scalar(report, "robot_mean_force"), 8.0, 1e-12);
  // done going back to zero (a pulse over [1.5, 1.6) s) does not restart the trial
  in.done = "{type: sum, signs: \"++\"}";
  in.extra = {"d1: {type: step, time: 1.5}", "d2: {type: step, time: 1.6, after: -1}"};
  in.extra_wires = {"d1.y -> d.u1", "d2.y -> d.u2"};
  const Report pulse = run_to(in, 3.0);
  EXPECT_NEAR(scalar(pulse, "completion_time"), 1.5, 1e-12);
  EXPECT_NEAR(scalar(pulse, "adi"), 5.0 * (1.5 - kDiscard), 1e-9);
}

TEST(PhriMetrics, DiscardsTheFirstSamplesByItsParameter) {
  Inputs in;
  in.human = "{type: constant, value: [0, 5]}";
  robot_force(in, "0", "-8");
  in.parameters = ", discard: 0";
  EXPECT_NEAR(scalar(run_to(in, 2.0), "adi"), 5.0 * 2.0, 1e-9);
  in.parameters = ", discard: 1.25";
  EXPECT_NEAR(scalar(run_to(in, 2.0), "adi"), 5.0 * 0.75, 1e-9);
}

TEST(PhriMetrics, ForcesAreLowPassFilteredExactlyForAHeldInput) {
  // A 10 N step along x at t = 1 s; the table moves at 0.5 m/s along x. The filter is the
  // exact discretisation y[n] = p y[n-1] + (1 - p) u[n], p = exp(-2 pi 15 Hz h), started at
  // the first sample (0 here), so after the step y[n] = 10 (1 - p^(n+1)), n = 0, 1, ...
  Inputs in;
  in.extra = {"s: {type: step, time: 1.0, after: 10}", "g: {type: gain, k: [[1], [0]]}"};
  in.extra_wires = {"s.y -> g.u"};
  in.human_port = "g.y";
  in.velocity = "{type: constant, value: [0, 0.5, 0]}";
  const Report report = run_to(in, 1.5);
  const double p = std::exp(-2.0 * M_PI * kCutoff * kStep);
  const int n = 500;  // samples 1.000 .. 1.499 s
  const double sum = 10.0 * (n - p * (1.0 - std::pow(p, n)) / (1.0 - p));  // sum of y[n]
  EXPECT_NEAR(scalar(report, "human_work"), 0.5 * sum * kStep, 1e-9);
  EXPECT_NEAR(scalar(report, "human_mean_force"), sum * kStep / (1.5 - kDiscard), 1e-9);
  // Within one time constant (10.6 ms) the filter lags: the work falls short of the unfiltered
  // 0.5 * 10 * 0.5 = 2.5 J by about 0.5 * 10 * tau.
  const double tau = 1.0 / (2.0 * M_PI * kCutoff);
  EXPECT_NEAR(scalar(report, "human_work"), 2.5 - 5.0 * tau, 5.0 * kStep);
}

TEST(PhriMetrics, AlphaHistogramIsTheFractionOfTimeInEachBin) {
  // alpha sweeps [-1, 1) uniformly over the accumulated 2 s: 1/20 of the time in each bin
  // (100 samples of 2000; a bin edge may move one sample).
  Inputs in;
  in.alpha = "{type: ramp, slope: 1, start: 0.3, initial: -1}";
  const auto histogram = entry(run_to(in, 2.3), "alpha_histogram");
  ASSERT_EQ(histogram.size(), 20u);
  for (double fraction : histogram) EXPECT_NEAR(fraction, 0.05, 1.0 / 2000.0 + 1e-12);
  EXPECT_NEAR(std::accumulate(histogram.begin(), histogram.end(), 0.0), 1.0, 1e-12);
}

TEST(PhriMetrics, AlphaHistogramEdgesAndBins) {
  Inputs in;
  in.parameters = ", bins: 4";  // [-1, -0.5), [-0.5, 0), [0, 0.5), [0.5, 1]
  const auto check = [&](const std::string& alpha, int bin) {
    in.alpha = "{type: constant, value: " + alpha + "}";
    const auto histogram = entry(run_to(in, 1.0), "alpha_histogram");
    ASSERT_EQ(histogram.size(), 4u);
    for (int j = 0; j < 4; ++j)
      EXPECT_DOUBLE_EQ(histogram[j], j == bin ? 1.0 : 0.0) << "alpha " << alpha << " bin " << j;
  };
  check("-1", 0);
  check("-0.6", 0);
  check("0", 2);  // CRA's balanced policy lands in the bin starting at 0
  check("1", 3);
  check("1.5", 3);  // out of range: the end bins
  check("-3", 0);
  // Two halves: -1 until 0.8 s, then 1 (accumulated from 0.3 s to 1.3 s).
  in.alpha = "{type: step, time: 0.8, before: -1, after: 1}";
  const auto histogram = entry(run_to(in, 1.3), "alpha_histogram");
  EXPECT_NEAR(histogram[0], 0.5, 1e-12);
  EXPECT_NEAR(histogram[3], 0.5, 1e-12);
}

TEST(PhriMetrics, NothingAccumulatedReportsZeros) {
  Inputs in;
  in.done = "{type: constant, value: 1}";
  const Report report = run_to(in, 1.0);
  EXPECT_DOUBLE_EQ(scalar(report, "completion_time"), 0.0);
  for (const char* name :
       {"human_mean_force", "robot_mean_force", "human_work", "robot_work", "table_work", "adi"})
    EXPECT_DOUBLE_EQ(scalar(report, name), 0.0) << name;
  for (double fraction : entry(report, "alpha_histogram")) EXPECT_DOUBLE_EQ(fraction, 0.0);
}

TEST(PhriMetrics, RejectsBadParameters) {
  const auto error = [](const std::string& parameters) {
    Inputs in;
    in.parameters = parameters;
    return compile_error(metrics_diagram(in));
  };
  EXPECT_NE(error(", bins: 0").find("bins"), std::string::npos);
  EXPECT_NE(error(", cutoff: -1").find("cutoff"), std::string::npos);
  EXPECT_NE(error(", discard: -0.1").find("discard"), std::string::npos);
  EXPECT_NE(error(", grasp_human: [1]").find("grasp_human"), std::string::npos);
}

}  // namespace
