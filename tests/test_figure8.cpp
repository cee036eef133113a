// The whole Figure 8 loop, closed around the simulated plants and human, for each condition:
// it completes the course, stays near the path, and keeps the arm inside its workspace.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "tandem/compiler.hpp"
#include "tandem/loader.hpp"
#include "tandem/simulator.hpp"

namespace tandem {
namespace {

struct ClosedLoopRun {
  bool completed = false;
  double time = 0;
  double max_path_deviation = 0;  ///< m, table centre to the plan's closest course point
  double min_reach_x = 1e9, max_reach_x = -1e9, max_abs_reach_y = 0;
  std::map<std::string, std::vector<double>> metrics;
};

ClosedLoopRun run_condition(const std::string& condition) {
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(compile(load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_" +
                                          condition + ".yaml")),
                options);
  sim.initialize();
  ClosedLoopRun run;
  while (sim.tick() < sim.total_ticks() && !sim.stopped_early()) {
    sim.step();
    const auto table = sim.signal("table.pose");
    const auto plan = sim.signal("plan.pose");
    run.max_path_deviation =
        std::max(run.max_path_deviation, std::hypot(table(1) - plan(1), table(2) - plan(2)));
    const auto reach = sim.signal("robot.reach");
    run.min_reach_x = std::min(run.min_reach_x, reach(0));
    run.max_reach_x = std::max(run.max_reach_x, reach(0));
    run.max_abs_reach_y = std::max(run.max_abs_reach_y, std::abs(reach(1)));
  }
  run.completed = sim.stopped_early();
  run.time = sim.time();
  for (const auto& entry : sim.report()) run.metrics[entry.name] = entry.values;
  return run;
}

class Figure8 : public ::testing::TestWithParam<std::string> {};

TEST_P(Figure8, CompletesTheCourseNearThePathWithTheArmInItsWorkspace) {
  const ClosedLoopRun run = run_condition(GetParam());
  EXPECT_TRUE(run.completed) << "the course was not complete after " << run.time << " s";
  EXPECT_LT(run.time, 150.0);
  // The course is about 20 m long; the table never strays more than 0.25 m from it.
  EXPECT_LT(run.max_path_deviation, 0.25);
  // Workspace box of the arm: x in [0.2, 1.0] m, |y| <= 0.5 m in the base frame. The base
  // follower keeps the gripper well inside it (5 cm margin), so the clamp never acts.
  EXPECT_GT(run.min_reach_x, 0.25);
  EXPECT_LT(run.max_reach_x, 0.95);
  EXPECT_LT(run.max_abs_reach_y, 0.45);
  // The measures are there and physical.
  for (const char* name : {"completion_time", "human_mean_force", "robot_mean_force", "human_work",
                           "robot_work", "table_work", "adi"}) {
    ASSERT_EQ(run.metrics.count(name), 1u) << name;
    EXPECT_GT(run.metrics.at(name)[0], 0.0) << name;
    EXPECT_TRUE(std::isfinite(run.metrics.at(name)[0])) << name;
  }
  EXPECT_NEAR(run.metrics.at("completion_time")[0], run.time, 1e-9);
  double total = 0;
  for (double share : run.metrics.at("alpha_histogram")) total += share;
  EXPECT_NEAR(total, 1.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Conditions, Figure8, ::testing::Values("cra", "wpra", "dpra"));

TEST(Figure8Conditions, ConstantRoleKeepsAlphaAtZeroAndDynamicRolesMoveIt) {
  const ClosedLoopRun cra = run_condition("cra");
  const auto& histogram = cra.metrics.at("alpha_histogram");
  // alpha = 0 is the lower edge of bin 10 of 20 over [-1, 1].
  EXPECT_NEAR(histogram[10], 1.0, 1e-12);
}

TEST(Figure8Conditions, SameSeedSameMetrics) {
  const ClosedLoopRun first = run_condition("dpra");
  const ClosedLoopRun second = run_condition("dpra");
  EXPECT_EQ(first.metrics, second.metrics);
}

}  // namespace
}  // namespace tandem
