// Subsystems: a diagram included as a block, flattened with full names, parameters passed in
// and reachable by --set, errors located in the inner file with the path that led there.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "harness.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/graph_writer.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/simulator.hpp"

namespace tandem {
namespace {

namespace fs = std::filesystem;

/// y = gain * u + offset, as a subsystem.
const char* kAffine = R"(name: affine
parameters: {gain: 2.0, offset: 0.5}
blocks:
  scale: {type: gain, k: $gain}
  shift: {type: constant, value: $offset}
  add: {type: sum}
inputs:
  u: scale.u
outputs:
  y: add.y
wires:
  - scale.y -> add.u1
  - shift.y -> add.u2
)";

std::unique_ptr<Simulator> simulate_file(const std::string& path,
                                         const std::vector<std::string>& overrides = {}) {
  DiagramSpec spec = load_diagram_file(path);
  for (const auto& assignment : overrides) apply_override(spec, assignment);
  SimulatorOptions options;
  options.write_log = false;
  auto sim = std::make_unique<Simulator>(compile(spec), options);
  sim->initialize();
  return sim;
}

const char* kTwoInstances = R"(name: outer
parameters: {g: 3.0}
blocks:
  src: {type: constant, value: 1.0}
  first: {type: subsystem, file: affine.yaml, gain: $g}
  second: {type: subsystem, file: affine.yaml, offset: -1.0}
wires:
  - src.y -> first.u
  - first.y -> second.u
)";

TEST(Subsystem, InstancesAreFlattenedWithFullNamesAndTheirOwnParameters) {
  testing::write_scratch_file("affine.yaml", kAffine);
  const std::string outer = testing::write_scratch_file("outer.yaml", kTwoInstances);
  auto sim = simulate_file(outer);
  // first: 3 * 1 + 0.5 = 3.5; second: 2 * 3.5 - 1 = 6.
  EXPECT_DOUBLE_EQ(sim->signal("first.add.y")(0), 3.5);
  EXPECT_DOUBLE_EQ(sim->signal("second.add.y")(0), 6.0);
  const auto& diagram = sim->diagram();
  EXPECT_GE(diagram.find_block("first.scale"), 0);
  EXPECT_GE(diagram.find_block("second.shift"), 0);
  EXPECT_EQ(diagram.find_block("first"), -1);
}

TEST(Subsystem, SetReachesParametersPassedInAndBlocksInside) {
  testing::write_scratch_file("affine.yaml", kAffine);
  const std::string outer = testing::write_scratch_file("outer.yaml", kTwoInstances);
  // A parameter passed to the subsystem, and a block parameter inside the other instance.
  auto sim = simulate_file(outer, {"first.offset=1.5", "second.scale.k=10"});
  EXPECT_DOUBLE_EQ(sim->signal("first.add.y")(0), 4.5);
  EXPECT_DOUBLE_EQ(sim->signal("second.add.y")(0), 44.0);
}

TEST(Subsystem, NestsToAnyDepthPassingParametersDown) {
  testing::write_scratch_file("affine.yaml", kAffine);
  testing::write_scratch_file("middle.yaml", R"(parameters: {inner_gain: 1.0}
blocks:
  core: {type: subsystem, file: affine.yaml, gain: $inner_gain, offset: 0}
inputs: {u: core.u}
outputs: {y: core.y}
)");
  const std::string top = testing::write_scratch_file("top.yaml", R"(blocks:
  src: {type: constant, value: 2.0}
  m: {type: subsystem, file: middle.yaml, inner_gain: 4.0}
wires:
  - src.y -> m.u
log: {signals: [m.y, m.core.scale.y]}
)");
  auto sim = simulate_file(top);
  EXPECT_DOUBLE_EQ(sim->signal("m.core.add.y")(0), 8.0);
  // Logs take full names and exposed outputs.
  ASSERT_EQ(sim->diagram().logged.size(), 2u);
  EXPECT_EQ(sim->diagram().logged[0].name, "m.y");
  EXPECT_DOUBLE_EQ(sim->value(sim->diagram().logged[0])(0), 8.0);
  EXPECT_EQ(sim->diagram().logged[1].name, "m.core.scale.y");
}

TEST(Subsystem, IncludeCycleNamesTheChainOfFiles) {
  const std::string a =
      testing::write_scratch_file("a.yaml", "blocks:\n  inner: {type: subsystem, file: b.yaml}\n");
  const std::string b =
      testing::write_scratch_file("b.yaml", "blocks:\n  inner: {type: subsystem, file: a.yaml}\n");
  try {
    load_diagram_file(a);
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_EQ(std::string(e.what()), b +
                                         ":2:34: error: subsystems include each other in a "
                                         "cycle: " +
                                         a + " -> " + b + " -> " + a);
  }
}

TEST(Subsystem, ErrorInsideNamesTheInnerFileAndThePathThatLedThere) {
  const std::string inner = testing::write_scratch_file(
      "affine.yaml",
      std::string(kAffine).replace(std::string(kAffine).find("k: $gain"), 8, "k: fast"));
  const std::string outer = testing::write_scratch_file("outer.yaml", kTwoInstances);
  try {
    compile(load_diagram_file(outer));
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_EQ(std::string(e.what()),
              inner +
                  ":4:26: error: block 'first.scale', parameter 'k': expected a number, got "
                  "'fast' (in subsystem 'first' included at " +
                  outer + ":5:3)");
  }
}

TEST(Subsystem, UnknownExposedPortIsReportedAtTheWire) {
  testing::write_scratch_file("affine.yaml", kAffine);
  const std::string outer = testing::write_scratch_file("outer.yaml", R"(blocks:
  src: {type: constant, value: 1.0}
  f: {type: subsystem, file: affine.yaml}
wires:
  - src.y -> f.uu
)");
  try {
    compile(load_diagram_file(outer));
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find(outer + ":5:5: error: subsystem 'f' "), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("has no input port 'uu' (did you mean 'u'?)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Subsystem, WrongInnerPortOfAnExposedOutputIsLocatedInTheSubsystemFile) {
  const std::string inner = tandem::testing::write_scratch_file(
      "affine.yaml",
      std::string(kAffine).replace(std::string(kAffine).find("y: add.y"), 8, "y: add.yy"));
  const std::string outer = tandem::testing::write_scratch_file("outer.yaml", kTwoInstances);
  try {
    compile(load_diagram_file(outer));
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(inner + ":10:3: error: block 'first.add' (sum) has no "
                                                  "output port 'yy' (did you mean 'y'?)",
                                          0),
              0u)
        << e.what();
  }
}

TEST(Subsystem, ParameterTheSubsystemDoesNotHave) {
  testing::write_scratch_file("affine.yaml", kAffine);
  const std::string outer = testing::write_scratch_file("outer.yaml", R"(blocks:
  src: {type: constant, value: 1.0}
  f: {type: subsystem, file: affine.yaml, gian: 2}
wires:
  - src.y -> f.u
)");
  try {
    compile(load_diagram_file(outer));
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find(outer + ":3:43: error: subsystem 'f'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("has no parameter 'gian' (did you mean 'gain'?)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Subsystem, MissingFile) {
  const std::string outer = testing::write_scratch_file(
      "outer.yaml", "blocks:\n  f: {type: subsystem, file: none.yaml}\n");
  try {
    load_diagram_file(outer);
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_NE(
        std::string(e.what()).find(outer + ":2:30: error: cannot open the subsystem's diagram"),
        std::string::npos)
        << e.what();
  }
}

TEST(Subsystem, GraphDrawsSubsystemsAsClusters) {
  testing::write_scratch_file("affine.yaml", kAffine);
  const std::string outer = testing::write_scratch_file("outer.yaml", kTwoInstances);
  const std::string dot = to_dot(compile(load_diagram_file(outer)));
  EXPECT_NE(dot.find("subgraph \"cluster_first\""), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"first.add\":\"out_y\" -> \"second.scale\":\"in_u\""), std::string::npos)
      << dot;
}

TEST(Subsystem, Figure8UsesTheEffortRoleSubsystem) {
  const CompiledDiagram diagram =
      compile(load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_dpra.yaml"));
  EXPECT_GE(diagram.find_block("role.sharing"), 0);
  EXPECT_GE(diagram.find_block("role.dpra"), 0);
  // `condition` of the extending file reaches the switch inside the subsystem.
  const auto& allocation = diagram.blocks[diagram.find_block("role.allocation")];
  EXPECT_EQ(allocation.block->inputs().size(), 3u);
}

}  // namespace
}  // namespace tandem
