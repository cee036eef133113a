// Compile once, run many: runs share one constant compiled diagram, each with its own blocks,
// state and log; numeric overrides are applied without compiling again, and give the bytes a
// full compile gives.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "harness.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/simulator.hpp"
#include "tandem/embed/sweep.hpp"
#include "tandem/embed/sweep_model.hpp"

namespace tandem {
namespace {

using testing::read_file;
using testing::scratch_folder;
using testing::write_scratch_file;

const std::string kMsd =
    std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/mass_spring_damper.yaml";

/// Runs `diagram` shared, with `run` (or its own blocks), logging to `name` in the scratch
/// folder, and returns the log's bytes.
std::string shared_log(std::shared_ptr<const CompiledDiagram> diagram, const std::string& name,
                       std::optional<RunInstance> run = std::nullopt) {
  SimulatorOptions options;
  options.log_file = (scratch_folder() / name).string();
  Simulator simulator(std::move(diagram), options, std::move(run));
  simulator.run();
  return read_file(options.log_file);
}

std::string compiled_log(const DiagramSpec& spec, const std::string& name) {
  SimulatorOptions options;
  options.log_file = (scratch_folder() / name).string();
  Simulator simulator(compile(spec), options);
  simulator.run();
  return read_file(options.log_file);
}

TEST(CompileOnce, AnOverrideOfAReferencedParameterGivesTheBytesOfAFullCompile) {
  const DiagramSpec base = load_diagram_file(kMsd);
  const auto compiled = std::make_shared<const CompiledDiagram>(compile(base));
  DiagramSpec heavier = base;
  apply_override(heavier, "m=3.5");  // inv_m's k is 1/$m: re-evaluated
  apply_override(heavier, "spring.k=70");
  std::optional<RunInstance> run = instantiate(*compiled, heavier);
  ASSERT_TRUE(run.has_value());
  const std::string shared = shared_log(compiled, "shared.csv", std::move(run));
  EXPECT_EQ(shared, compiled_log(heavier, "full.csv"));
  EXPECT_NE(shared, compiled_log(base, "base.csv"));
}

TEST(CompileOnce, TheRunsSettingsCarryItsOverrides) {
  const DiagramSpec base = load_diagram_file(kMsd);
  const CompiledDiagram compiled = compile(base);
  DiagramSpec changed = base;
  apply_override(changed, "k=80");
  const std::optional<RunInstance> run = instantiate(compiled, changed);
  ASSERT_TRUE(run.has_value());
  for (const auto& parameter : run->settings.parameters)
    if (parameter.name == "k") {
      EXPECT_EQ(parameter.value.text(), "80");
    }
  for (const auto& parameter : compiled.spec.parameters)
    if (parameter.name == "k") {
      EXPECT_EQ(parameter.value.text(), "50.0");
    }
}

TEST(CompileOnce, AnOverrideThatChangesAWidthNeedsACompile) {
  const std::string path = write_scratch_file("vector.yaml", R"(duration: 0.01
parameters: {x0: [1, 2]}
blocks:
  x: {type: integrator, x0: $x0}
  c: {type: constant, value: [0, 0]}
wires: [c.y -> x.u]
log: {signals: [x.y]}
)");
  const DiagramSpec base = load_diagram_file(path);
  const CompiledDiagram compiled = compile(base);
  DiagramSpec same = base;
  apply_override(same, "x0=[3, 4]");
  EXPECT_TRUE(instantiate(compiled, same).has_value());
  DiagramSpec wider = base;
  apply_override(wider, "x0=[3, 4, 5]");
  apply_override(wider, "c.value=[0, 0, 0]");
  EXPECT_FALSE(instantiate(compiled, wider).has_value());
}

TEST(CompileOnce, AnOverrideThatChangesARateNeedsACompile) {
  const std::string path = write_scratch_file("rate.yaml", R"(duration: 0.01
blocks:
  s: {type: sine, amplitude: 1, frequency: 1}
  h: {type: zero_order_hold, period: 0.002}
wires: [s.y -> h.u]
)");
  const DiagramSpec base = load_diagram_file(path);
  const CompiledDiagram compiled = compile(base);
  DiagramSpec slower = base;
  apply_override(slower, "h.period=0.005");
  EXPECT_FALSE(instantiate(compiled, slower).has_value());
  DiagramSpec louder = base;
  apply_override(louder, "s.amplitude=2");
  EXPECT_TRUE(instantiate(compiled, louder).has_value());
}

TEST(CompileOnce, ABadOverrideIsTheErrorACompileGives) {
  const DiagramSpec base = load_diagram_file(kMsd);
  const CompiledDiagram compiled = compile(base);
  DiagramSpec bad = base;
  apply_override(bad, "m=0");  // 1/$m is not finite
  std::string from_compile, from_instance;
  try {
    compile(bad);
  } catch (const DiagramError& e) {
    from_compile = e.what();
  }
  try {
    instantiate(compiled, bad);
  } catch (const DiagramError& e) {
    from_instance = e.what();
  }
  EXPECT_FALSE(from_compile.empty());
  EXPECT_EQ(from_instance, from_compile);
}

TEST(CompileOnce, ThreadsRunningOneCompiledDiagramWriteWhatOneRunWrites) {
  const auto compiled = std::make_shared<const CompiledDiagram>(compile(load_diagram_file(kMsd)));
  const std::string alone = shared_log(compiled, "alone.csv");
  ASSERT_GT(alone.size(), 10000u);
  std::vector<std::string> logs(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < logs.size(); ++i)
    threads.emplace_back(
        [&, i] { logs[i] = shared_log(compiled, "thread" + std::to_string(i) + ".csv"); });
  for (auto& thread : threads) thread.join();
  for (const auto& log : logs) EXPECT_EQ(log, alone);
}

TEST(CompileOnce, ASweepOfValuesCompilesOneStructureAndOfWidthsOneEach) {
  write_scratch_file("plant.yaml", R"(duration: 0.01
parameters: {x0: [1, 2], gain: 0}
blocks:
  x: {type: integrator, x0: $x0}
  g: {type: gain, k: $gain}
wires: [x.y -> g.u, g.y -> x.u]
metrics: {first: {of: "x.y[0]", kind: final}}
)");
  const std::string values = write_scratch_file("values.yaml", R"(diagram: plant.yaml
grid: {gain: [1, 2, 3, 4]}
)");
  const SweepSpec by_value = load_sweep(values);
  const SweepModel value_model(by_value);
  for (const auto& run : by_value.runs) EXPECT_TRUE(value_model.run(run).ok);
  EXPECT_EQ(value_model.compiled_structures(), 1u);

  const std::string widths = write_scratch_file("widths.yaml", R"(diagram: plant.yaml
runs:
  - {name: two, set: {x0: [1, 2]}}
  - {name: three, set: {x0: [5, 6, 7]}}
  - {name: two_again, set: {x0: [3, 4]}}
  - {name: three_again, set: {x0: [8, 9, 10]}}
)");
  const SweepSpec by_width = load_sweep(widths);
  const SweepModel width_model(by_width);
  std::vector<double> first;
  for (const auto& run : by_width.runs) {
    const SweepResult result = width_model.run(run);
    ASSERT_TRUE(result.ok) << result.error;
    first.push_back(result.metrics.at(0).values.at(0));
  }
  EXPECT_EQ(width_model.compiled_structures(), 2u);
  // x' = 0 x: each run's first state stays at its own x0[0].
  EXPECT_EQ(first, (std::vector<double>{1, 5, 3, 8}));
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST(CompileOnce, ABlockThatRefusesItsNewValuesForItsWidthsNeedsACompile) {
  const std::string path = write_scratch_file("selector.yaml", R"(duration: 0.01
blocks:
  c: {type: constant, value: [1, 2, 3]}
  pick: {type: selector, indices: [0, 2]}
wires: [c.y -> pick.u]
)");
  const DiagramSpec base = load_diagram_file(path);
  const CompiledDiagram compiled = compile(base);
  DiagramSpec inside = base;
  apply_override(inside, "pick.indices=[1, 2]");
  EXPECT_TRUE(instantiate(compiled, inside).has_value());
  DiagramSpec past_the_end = base;
  apply_override(past_the_end, "pick.indices=[0, 7]");  // u has 3 elements
  EXPECT_FALSE(instantiate(compiled, past_the_end).has_value());
  EXPECT_THROW(compile(past_the_end), DiagramError);
}

TEST(CompileOnce, ASweepRunThatABlockRefusesFailsInsteadOfReadingPastItsInput) {
  write_scratch_file("selector.yaml", R"(duration: 0.01
blocks:
  c: {type: constant, value: [1, 2, 3]}
  pick: {type: selector, indices: [0, 2]}
wires: [c.y -> pick.u]
metrics: {second: {of: "pick.y[1]", kind: final}}
)");
  const std::string path = write_scratch_file("pick.yaml", R"(diagram: selector.yaml
runs:
  - {name: good, set: {pick.indices: [0, 1]}}
  - {name: bad, set: {pick.indices: [0, 7]}}
)");
  const SweepSpec sweep = load_sweep(path);
  EXPECT_FALSE(check_sweep(sweep, {}).empty());
  const SweepModel model(sweep);
  const SweepResult good = model.run(sweep.runs[0]);
  ASSERT_TRUE(good.ok) << good.error;
  EXPECT_EQ(good.metrics.at(0).values.at(0), 2.0);
  const SweepResult bad = model.run(sweep.runs[1]);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("selector"), std::string::npos) << bad.error;
}

}  // namespace
}  // namespace tandem
