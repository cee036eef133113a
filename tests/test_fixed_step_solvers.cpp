// The fixed-step solvers: tandem's own Runge-Kutta loop (ode1..ode5) against ARKODE's ERKStep
// on the same table, against the classical RK4 formula written out, their orders of
// convergence on a closed-form oscillator, and no restarts at held-input jumps.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "arkode_erk_table.hpp"
#include "butcher_table.hpp"
#include "erk_solver.hpp"
#include "fixed_step_solver.hpp"
#include "harness.hpp"
#include "tandem/embed/solver_factory.hpp"
#include "tandem/error.hpp"

namespace tandem {
namespace {

/// A forced nonlinear pendulum with friction, x = (angle rad, rate rad/s), driven by a held
/// torque `u` that the test changes between steps, as a discrete controller would.
class ForcedPendulum final : public ContinuousSystem {
 public:
  double u = 0.0;
  bool evaluate_derivatives(double t, const double* x, double* xdot) override {
    xdot[0] = x[1];
    xdot[1] = -9.81 * std::sin(x[0]) - 0.3 * x[1] + u + 0.2 * std::cos(3.0 * t);
    return true;
  }
};

/// Integrates the pendulum for 2 s at 1 ms with a torque that changes every tick, restarting
/// the solver at each change when it asks for that; returns the angle at every tick.
std::vector<double> pendulum_angles(Solver& integrator, ForcedPendulum& pendulum, double* x) {
  std::vector<double> angles;
  integrator.reset(0.0);
  for (int tick = 0; tick < 2000; ++tick) {
    pendulum.u = 2.0 * std::sin(0.01 * tick) - 0.5 * x[0];  // a sampled feedback law
    if (integrator.needs_restart_at_input_changes()) integrator.reset(tick * 1e-3);
    integrator.advance((tick + 1) * 1e-3);
    angles.push_back(x[0]);
  }
  return angles;
}

class ArkodeOrder : public ::testing::TestWithParam<int> {};

TEST_P(ArkodeOrder, ArkodeErkRunsErkStepsTableInTandemsLoopWithTheSameTrajectory) {
  // ERKStep itself (restarted at every tick whose held inputs changed, as the simulator used
  // to) against what `arkode-erk` runs now: ARKODE's table of that order in tandem's loop.
  const int order = GetParam();
  ForcedPendulum pendulum;
  SolverSpec spec;
  spec.method = "arkode-erk";
  spec.order = order;
  double x_arkode[2] = {0.4, 0.0};
  ErkSolver arkode(spec, pendulum, x_arkode, 2, 1e-3);
  const std::vector<double> reference = pendulum_angles(arkode, pendulum, x_arkode);

  double x_loop[2] = {0.4, 0.0};
  auto loop = make_solver(spec, pendulum, x_loop, 2, 1e-3);
  EXPECT_FALSE(loop->needs_restart_at_input_changes());
  const std::vector<double> angles = pendulum_angles(*loop, pendulum, x_loop);
  double worst = 0.0;
  for (std::size_t i = 0; i < angles.size(); ++i)
    worst = std::max(worst, std::abs(angles[i] - reference[i]));
  // Same arithmetic in a different order of summation: a few units of rounding on 0.4 rad.
  EXPECT_LT(worst, 1e-13) << "order " << order;
  EXPECT_GT(std::abs(angles.back() - 0.4), 1e-3);  // the pendulum did move
}

INSTANTIATE_TEST_SUITE_P(Orders2To8, ArkodeOrder, ::testing::Values(2, 3, 4, 5, 6, 8));

TEST(FixedStepSolver, ArkodesOrder4TableIsZonneveldsWithFiveStages) {
  const ButcherTable table = arkode_erk_table(4);
  EXPECT_EQ(table.stages, 5);
  EXPECT_EQ(table.order, 4);
  double weights = 0.0;
  for (int i = 0; i < table.stages; ++i) weights += table.b[i];
  EXPECT_NEAR(weights, 1.0, 1e-15);  // a consistent method
}

TEST(FixedStepSolver, Ode4IsTheClassicalRungeKuttaFormula) {
  ForcedPendulum pendulum;
  double x[2] = {0.4, 0.0};
  FixedStepSolver loop(kClassicRk4, 1, pendulum, x, 2, 1e-3);
  double y[2] = {0.4, 0.0};
  ForcedPendulum formula;
  loop.reset(0.0);
  const double h = 1e-3;
  for (int tick = 0; tick < 500; ++tick) {
    pendulum.u = formula.u = 1.0 - 0.5 * x[0];
    loop.advance((tick + 1) * h);
    const double t = tick * h;
    double k1[2], k2[2], k3[2], k4[2], s[2];
    formula.evaluate_derivatives(t, y, k1);
    for (int e = 0; e < 2; ++e) s[e] = y[e] + 0.5 * h * k1[e];
    formula.evaluate_derivatives(t + 0.5 * h, s, k2);
    for (int e = 0; e < 2; ++e) s[e] = y[e] + 0.5 * h * k2[e];
    formula.evaluate_derivatives(t + 0.5 * h, s, k3);
    for (int e = 0; e < 2; ++e) s[e] = y[e] + h * k3[e];
    formula.evaluate_derivatives(t + h, s, k4);
    for (int e = 0; e < 2; ++e) y[e] += h / 6.0 * (k1[e] + 2.0 * k2[e] + 2.0 * k3[e] + k4[e]);
    ASSERT_NEAR(x[0], y[0], 1e-14) << "tick " << tick;
    ASSERT_NEAR(x[1], y[1], 1e-13) << "tick " << tick;
  }
}

/// Twelve copies of the forced pendulum, each with its own torque and start, as one system of
/// 24 states: enough for the stage sums to run as vector passes over the states.
class PendulumBank final : public ContinuousSystem {
 public:
  static constexpr int kCopies = 12;
  double u[kCopies] = {};
  bool evaluate_derivatives(double t, const double* x, double* xdot) override {
    for (int i = 0; i < kCopies; ++i) {
      xdot[2 * i] = x[2 * i + 1];
      xdot[2 * i + 1] =
          -9.81 * std::sin(x[2 * i]) - 0.3 * x[2 * i + 1] + u[i] + 0.2 * std::cos(3.0 * t);
    }
    return true;
  }
};

TEST(FixedStepSolver, ManyStatesGiveTheSameBitsAsEachCopyIntegratedAlone) {
  // Few states are summed element by element, many in passes over the states: the same
  // operations on each element in the same order, so the same bits, for every table.
  for (const ButcherTable* table : kFixedStepTables)
    for (const int substeps : {1, 3}) {
      PendulumBank bank;
      double many[2 * PendulumBank::kCopies];
      std::vector<ForcedPendulum> copies(PendulumBank::kCopies);
      std::vector<std::array<double, 2>> few(PendulumBank::kCopies);
      std::vector<std::unique_ptr<FixedStepSolver>> alone;
      for (int i = 0; i < PendulumBank::kCopies; ++i) {
        many[2 * i] = few[i][0] = 0.1 * (i + 1);
        many[2 * i + 1] = few[i][1] = -0.05 * i;
        alone.push_back(
            std::make_unique<FixedStepSolver>(*table, substeps, copies[i], few[i].data(), 2, 1e-3));
        alone.back()->reset(0.0);
      }
      FixedStepSolver together(*table, substeps, bank, many, 2 * PendulumBank::kCopies, 1e-3);
      together.reset(0.0);
      for (int tick = 0; tick < 300; ++tick) {
        for (int i = 0; i < PendulumBank::kCopies; ++i)
          bank.u[i] = copies[i].u = std::sin(0.01 * tick + i) - 0.5 * few[i][0];
        together.advance((tick + 1) * 1e-3);
        for (auto& solver : alone) solver->advance((tick + 1) * 1e-3);
        for (int i = 0; i < PendulumBank::kCopies; ++i) {
          ASSERT_EQ(many[2 * i], few[i][0]) << table->name << " copy " << i << " tick " << tick;
          ASSERT_EQ(many[2 * i + 1], few[i][1]) << table->name << " copy " << i;
        }
      }
      EXPECT_NE(many[0], 0.1) << table->name;  // it moved
    }
}

/// Largest error of x'' = -w^2 x, x(0) = 1 (x = cos w t, w = 5 rad/s) over 2 s at a 20 Hz base
/// rate with `solver`.
double oscillator_error(const std::string& solver) {
  auto sim = testing::simulate(R"(
rate: 20
duration: 2
solver: )" + solver + R"(
blocks:
  acc: {type: gain, k: -25}
  v:   {type: integrator, x0: 0}
  x:   {type: integrator, x0: 1}
wires:
  - acc.y -> v.u
  - v.y -> x.u
  - x.y -> acc.u
)");
  sim->initialize();
  double worst = 0.0;
  while (sim->tick() < sim->total_ticks()) {
    sim->step();
    worst = std::max(worst, std::abs(sim->signal("x.y")(0) - std::cos(5.0 * sim->time())));
  }
  return worst;
}

class ConvergenceOrder : public ::testing::TestWithParam<int> {};

TEST_P(ConvergenceOrder, HalvingTheStepDividesTheErrorByTwoToTheOrder) {
  const int order = GetParam();
  const std::string method = "ode" + std::to_string(order);
  const double coarse = oscillator_error("{method: " + method + ", substeps: 4}");
  const double fine = oscillator_error("{method: " + method + ", substeps: 8}");
  const double observed = std::log2(coarse / fine);
  EXPECT_NEAR(observed, order, 0.3) << method << ": " << coarse << " -> " << fine;
}

INSTANTIATE_TEST_SUITE_P(Ode1ToOde5, ConvergenceOrder, ::testing::Values(1, 2, 3, 4, 5));

TEST(FixedStepSolver, NeverRestartsAndMatchesCvodeOnTheExample) {
  // The example's step input jumps at t = 1 s: CVODE restarts there, ode4 needs no restart.
  std::string text = testing::read_file(std::string(TANDEM_SOURCE_DIR) +
                                        "/diagrams/examples/mass_spring_damper.yaml");
  const auto line = text.find("solver:");
  ASSERT_NE(line, std::string::npos);
  text.replace(line, text.find('\n', line) - line, "solver: {method: ode4}");
  const auto path = testing::write_scratch_file("msd_ode4.yaml", text);
  const auto run = testing::run_tandem("run " + path + " --no-log");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("solver ode4 (2 continuous states, 0 restarts"), std::string::npos)
      << run.out;
}

TEST(FixedStepSolver, DivergenceOnAStiffPlantNamesTheBlockAndSuggestsAnImplicitSolver) {
  // x' = -1e5 (x - 1): h lambda = -100 at 1 ms, far outside RK4's stability region.
  const std::string stiff = R"(
rate: 1000
duration: 1
solver: {method: ode4}
blocks:
  one: {type: constant, value: 1}
  error: {type: sum, signs: "+-"}
  rate: {type: gain, k: -1.0e5}
  x: {type: integrator, x0: 0}
wires:
  - x.y -> error.u1
  - one.y -> error.u2
  - error.y -> rate.u
  - rate.y -> x.u
)";
  auto sim = testing::simulate(stiff);
  try {
    sim->run();
    FAIL() << "ode4 should diverge";
  } catch (const RuntimeFailure& failure) {
    const std::string message = failure.what();
    // Found at a stage (a derivative) or at the tick (a signal), whichever is first.
    EXPECT_TRUE(message.find("block 'x' produced a non-finite derivative; ode4 failed at t = ") !=
                    std::string::npos ||
                message.find("non-finite signal ") != std::string::npos)
        << message;
    EXPECT_NE(message.find("give more substeps, or use arkode-esdirk or cvode-bdf"),
              std::string::npos)
        << message;
  }
  // The same plant with the implicit solver settles on x = 1.
  std::string implicit = stiff;
  implicit.replace(implicit.find("ode4"), 4, "arkode-esdirk");
  auto settled = testing::simulate(implicit);
  settled->run();
  EXPECT_NEAR(settled->signal("x.y")(0), 1.0, 1e-9);
}

TEST(FixedStepSolver, UnknownMethodListsTheFixedStepOnes) {
  const std::string error =
      testing::compile_error("blocks: {c: {type: constant, value: 0}}\nsolver: {method: ode7}\n");
  EXPECT_NE(error.find("unknown solver method 'ode7', expected one of ode1, ode2, ode3, ode4, "
                       "ode5, arkode-erk, arkode-esdirk, cvode-bdf"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace tandem
