// The simulator against closed-form solutions: the mass-spring-damper of the example diagram
// with both solvers, multi-rate hits, held-input restarts, determinism and failure handling.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"

namespace tandem {
namespace {

const std::string kMsdPath =
    std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/mass_spring_damper.yaml";

/// Displacement of m x'' + c x' + k x = F step(t - t0), x(0) = x'(0) = 0 (underdamped).
double msd_position(double t, double m, double k, double c, double force, double t0) {
  if (t < t0) return 0.0;
  const double tau = t - t0;
  const double wn = std::sqrt(k / m);
  const double zeta = c / (2.0 * std::sqrt(k * m));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return force / k *
         (1.0 -
          std::exp(-zeta * wn * tau) *
              (std::cos(wd * tau) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * tau)));
}

double max_msd_error(const std::string& solver_override) {
  DiagramSpec spec = load_diagram_file(kMsdPath);
  if (!solver_override.empty()) {
    const DiagramSpec other = load_diagram_text(
        "blocks: {c: {type: constant, value: 0}}\nsolver: " + solver_override, "solver.yaml");
    spec.solver = other.solver;
  }
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(compile(spec), options);
  sim.initialize();
  double worst = 0.0;
  while (sim.tick() < sim.total_ticks()) {
    sim.step();
    const double exact = msd_position(sim.time(), 2.0, 50.0, 1.0, 1.0, 1.0);
    worst = std::max(worst, std::abs(sim.signal("x.y")(0) - exact));
  }
  EXPECT_DOUBLE_EQ(sim.time(), 10.0);
  return worst;
}

TEST(MassSpringDamper, CvodeBdfMatchesClosedForm) {
  // rtol 1e-8 on a response of amplitude 0.04 m: 1e-7 m is a 2.5e-6 relative bound.
  EXPECT_LT(max_msd_error("{method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-10}"), 1e-7);
}

TEST(MassSpringDamper, TheExamplesOwnSolverMatchesClosedForm) {
  // The example's ode2 (Heun, the cheapest within 1e-4 of a tight CVODE: tools/compare-solvers)
  // at h = 1 ms on omega = 5 rad/s: global error ~ (h omega)^2 of the 0.04 m response over
  // 10 s, 1e-6 m (2.5e-5 relative); twice the order of ode1's (about 1e-3 m).
  EXPECT_LT(max_msd_error(""), 1e-6);
  EXPECT_GT(max_msd_error("{method: ode1}"), 1e-4);
}

TEST(MassSpringDamper, Ode4MatchesClosedForm) {
  // ode4 at h = 1 ms on omega = 5 rad/s: local error ~ (h omega)^5, far below 1e-9 m.
  EXPECT_LT(max_msd_error("{method: ode4}"), 1e-9);
}

TEST(MassSpringDamper, ArkodeErkOrder4MatchesClosedForm) {
  // RK4 at h = 1 ms on omega = 5 rad/s: local error ~ (h omega)^5, far below 1e-9 m.
  EXPECT_LT(max_msd_error("{method: arkode-erk, order: 4, substeps: 1}"), 1e-9);
}

TEST(MassSpringDamper, ArkodeErkOrder2IsLessAccurateThanOrder4) {
  const double order2 = max_msd_error("{method: arkode-erk, order: 2, substeps: 1}");
  const double order4 = max_msd_error("{method: arkode-erk, order: 4, substeps: 1}");
  EXPECT_GT(order2, 10 * order4);
  EXPECT_LT(order2, 1e-5);
}

TEST(MassSpringDamper, SubstepsReduceErrorOfLowOrderMethod) {
  const double one = max_msd_error("{method: arkode-erk, order: 2, substeps: 1}");
  const double four = max_msd_error("{method: arkode-erk, order: 2, substeps: 4}");
  // Second order: four times smaller steps, about sixteen times smaller error.
  EXPECT_LT(four, one / 8);
}

TEST(MassSpringDamper, CvodeRestartsOnlyWhenTheHeldStepChanges) {
  SimulatorOptions options;
  options.write_log = false;
  DiagramSpec spec = load_diagram_file(kMsdPath);
  spec.solver.method = "cvode-bdf";
  Simulator sim(compile(spec), options);
  sim.run();
  // The step source jumps once, at t = 1 s; the solver is restarted exactly then.
  EXPECT_EQ(sim.solver_resets(), 1);
}

TEST(MultiRate, DiscreteBlockRunsEveryTenthTick) {
  auto sim = testing::simulate(R"(
blocks:
  one: {type: constant, value: 1}
  count: {type: discrete_integrator, gain: 1, period: 0.01}
  clock: {type: clock}
  hold: {type: zero_order_hold, period: 0.01}
  scaled: {type: gain, k: 2}
wires:
  - one.y -> count.u
  - clock.y -> hold.u
  - hold.y -> scaled.u
)");
  const auto& diagram = sim->diagram();
  EXPECT_EQ(diagram.blocks[diagram.find_block("count")].period_ticks, 10);
  // Inherits the rate of the hold that drives it.
  EXPECT_EQ(diagram.blocks[diagram.find_block("scaled")].rate, Rate::kDiscrete);
  EXPECT_EQ(diagram.blocks[diagram.find_block("scaled")].period_ticks, 10);
  sim->advance_to(0.055);
  // Updates at ticks 0, 10, 20, 30, 40 have been output at tick 50 and held since.
  EXPECT_NEAR(sim->signal("count.y")(0), 0.05, 1e-12);
  EXPECT_NEAR(sim->signal("hold.y")(0), 0.05, 1e-12);
  EXPECT_NEAR(sim->signal("scaled.y")(0), 0.10, 1e-12);
  sim->advance_to(0.059);
  EXPECT_NEAR(sim->signal("hold.y")(0), 0.05, 1e-12);
  sim->advance_to(0.060);
  EXPECT_NEAR(sim->signal("hold.y")(0), 0.06, 1e-12);
  EXPECT_NEAR(sim->signal("count.y")(0), 0.06, 1e-12);
}

TEST(MultiRate, CoprimePeriodsBeyondThePerTickListsAreTestedPerCall) {
  // 997 and 991 ticks: their least common multiple (988,027 ticks) is too many per-tick lists,
  // so the schedule keeps one list whose entries test their period; the hits are the same.
  auto sim = testing::simulate(R"(
duration: 2
blocks:
  clock: {type: clock}
  a: {type: zero_order_hold, period: 0.997}
  b: {type: zero_order_hold, period: 0.991}
wires:
  - clock.y -> a.u
  - clock.y -> b.u
)");
  sim->advance_to(0.990);
  EXPECT_EQ(sim->signal("a.y")(0), 0.0);
  EXPECT_EQ(sim->signal("b.y")(0), 0.0);
  sim->advance_to(0.991);
  EXPECT_NEAR(sim->signal("b.y")(0), 0.991, 1e-12);
  EXPECT_EQ(sim->signal("a.y")(0), 0.0);
  sim->advance_to(1.5);
  EXPECT_NEAR(sim->signal("a.y")(0), 0.997, 1e-12);
  EXPECT_NEAR(sim->signal("b.y")(0), 0.991, 1e-12);
  sim->advance_to(1.994);
  EXPECT_NEAR(sim->signal("a.y")(0), 1.994, 1e-12);
  EXPECT_NEAR(sim->signal("b.y")(0), 1.982, 1e-12);
}

TEST(MultiRate, InheritedRateOfMixedDriversIsTheirGcd) {
  auto sim = testing::simulate(R"(
blocks:
  clock: {type: clock}
  a: {type: zero_order_hold, period: 0.004}
  b: {type: zero_order_hold, period: 0.006}
  s: {type: sum}
wires:
  - clock.y -> a.u
  - clock.y -> b.u
  - a.y -> s.u1
  - b.y -> s.u2
)");
  const auto& diagram = sim->diagram();
  EXPECT_EQ(diagram.blocks[diagram.find_block("s")].period_ticks, 2);
}

TEST(Determinism, SameDiagramGivesSameBytes) {
  const auto dir = std::filesystem::temp_directory_path() / "tandem_determinism";
  std::filesystem::create_directories(dir);
  std::string first, second;
  for (std::string* out : {&first, &second}) {
    SimulatorOptions options;
    options.log_file = (dir / "run.csv").string();
    Simulator sim(compile(load_diagram_file(kMsdPath)), options);
    sim.run();
    *out = testing::read_file(options.log_file);
  }
  EXPECT_GT(first.size(), 100000u);
  EXPECT_EQ(first, second);
  EXPECT_EQ(first.substr(0, first.find('\n')), "t,x.y,v.y");
}

TEST(Failure, NonFiniteSignalIsReportedAndTheLogKeepsEarlierRows) {
  const auto path = (std::filesystem::temp_directory_path() / "tandem_nonfinite.csv").string();
  const std::string yaml = R"Y(
duration: 1
blocks:
  clock: {type: clock}
  blowup: {type: expression, expr: "1/(u1-0.5)"}
wires:
  - clock.y -> blowup.u1
log: {file: )Y" + path + R"Y(, signals: [blowup.y]}
)Y";
  try {
    Simulator sim(compile(load_diagram_text(yaml, "test.yaml")));
    sim.run();
    FAIL() << "expected a RuntimeFailure";
  } catch (const RuntimeFailure& failure) {
    EXPECT_NE(std::string(failure.what()).find("non-finite signal blowup.y"), std::string::npos)
        << failure.what();
    EXPECT_NE(std::string(failure.what()).find("t = 0.5"), std::string::npos) << failure.what();
  }
  // Header plus the rows for t = 0 .. 0.499 s.
  const std::string log = testing::read_file(path);
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 501);
}

TEST(Override, SetChangesDiagramAndBlockParameters) {
  DiagramSpec spec = load_diagram_file(kMsdPath);
  apply_override(spec, "k=200");
  apply_override(spec, "force.after=3");
  spec.duration = 20;
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(compile(spec), options);
  sim.run();
  // The example's ode2 on the stiffer spring (omega = 10 rad/s): 1e-6 m of 0.015 m.
  EXPECT_NEAR(sim.signal("x.y")(0), msd_position(20.0, 2.0, 200.0, 1.0, 3.0, 1.0), 1e-6);
  EXPECT_GT(std::abs(sim.signal("x.y")(0) - msd_position(20.0, 2.0, 50.0, 1.0, 1.0, 1.0)), 1e-3);
}

TEST(Override, UnknownNamesAreRejectedWithSuggestion) {
  DiagramSpec spec = load_diagram_file(kMsdPath);
  try {
    apply_override(spec, "kk=1");
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'k'"), std::string::npos) << e.what();
  }
  try {
    apply_override(spec, "sprin.k=1");
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'spring'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tandem
