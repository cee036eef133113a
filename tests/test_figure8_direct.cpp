// The hand-written Figure 8 loop of tools/bench (figure8_direct.hpp), the floor the framework's
// run is benchmarked against, follows the same trajectory as the framework's run of
// diagrams/figure8_wpra.yaml with the solver ode4: the same equations (the blocks' helpers),
// the same RK4 arithmetic, the same order of outputs, updates and integration.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "figure8_direct.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/simulator.hpp"

namespace tandem {
namespace {

DiagramSpec figure8_wpra_ode4() {
  DiagramSpec spec =
      load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_wpra.yaml");
  spec.solver = load_diagram_text("blocks: {}\nsolver: {method: ode4}", "solver").solver;
  return spec;
}

/// Largest difference between `a` and `b` relative to 1 + |b|, element-wise.
template <class A, class B>
double relative_difference(const A& a, const B& b) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < b.size(); ++i)
    worst = std::max(worst, std::abs(a(i) - b(i)) / (1.0 + std::abs(b(i))));
  return worst;
}

/// Tolerance of the comparison: both compute the same operations in the same order, so the
/// trajectories agree to rounding; 1e-9 relative leaves room for an Eigen expression the
/// compiler evaluates in another order in one of them, and none for a different equation or a
/// parameter that differs in the last digit it is written with.
constexpr double kTolerance = 1e-9;

TEST(Figure8Direct, FollowsTheFrameworkRunToRounding) {
  const DiagramSpec spec = figure8_wpra_ode4();
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(compile(spec), options);
  sim.initialize();
  bench::Figure8Direct direct(spec);

  double worst = 0.0;
  int worst_tick = 0;
  constexpr int kTicks = 10000;  // 10 s, as the benchmarks: the start, the first leg's cruise
  for (int tick = 0; tick <= kTicks; ++tick) {
    if (tick > 0) {
      sim.step();
      direct.step();
    }
    ASSERT_DOUBLE_EQ(direct.time(), sim.time());
    const double d =
        std::max({relative_difference(direct.table_pose(), sim.signal("table.pose")),
                  relative_difference(direct.table_velocity(), sim.signal("table.velocity")),
                  relative_difference(direct.base_pose(), sim.signal("robot.base_pose")),
                  relative_difference(direct.gripper_pose(), sim.signal("robot.gripper_pose")),
                  relative_difference(direct.human_force(), sim.signal("human.force")),
                  relative_difference(direct.sensor_wrench(), sim.signal("sensor.wrench")),
                  relative_difference(Eigen::Matrix<double, 1, 1>(direct.alpha()),
                                      sim.signal("role.allocation.y")),
                  relative_difference(Eigen::Matrix<double, 1, 1>(direct.progress()),
                                      sim.signal("plan.progress"))});
    if (d > worst) {
      worst = d;
      worst_tick = tick;
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", worst);
  RecordProperty("largest_relative_difference", text);
  EXPECT_LE(worst, kTolerance) << "at tick " << worst_tick;
  // The run did something worth comparing: the table moved along the course, the human pushed
  // and alpha left its initial -1.
  EXPECT_GT(direct.progress(), 1.5);
  EXPECT_GT(direct.human_force().norm(), 1.0);
  EXPECT_GT(direct.alpha(), -1.0);
}

TEST(Figure8Direct, InitializeStartsTheSameRunAgain) {
  const DiagramSpec spec = figure8_wpra_ode4();
  bench::Figure8Direct direct(spec);
  for (int i = 0; i < 500; ++i) direct.step();
  const Eigen::Vector3d pose = direct.table_pose();
  const Eigen::Vector2d force = direct.human_force();
  direct.initialize();
  EXPECT_EQ(direct.time(), 0.0);
  for (int i = 0; i < 500; ++i) direct.step();
  EXPECT_EQ(direct.table_pose(), pose);
  EXPECT_EQ(direct.human_force(), force);
}

TEST(Figure8Direct, RejectsADiagramWithoutTheHuman) {
  DiagramSpec spec =
      load_diagram_text("blocks: {c: {type: constant, value: 1}}\n", "no_human.yaml");
  EXPECT_THROW(bench::Figure8Direct{spec}, std::invalid_argument);
}

}  // namespace
}  // namespace tandem
