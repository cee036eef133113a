// Diagrams that extend another (`extends:`), the stop block and the multiport switch: the
// pieces that let one wiring serve several variants and end when its task is done.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "harness.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"

namespace tandem {
namespace {

namespace fs = std::filesystem;

const char* kBase = R"(name: base
duration: 1
parameters: {choice: 0, level: 2.0}
blocks:
  a: {type: constant, value: $level}
  b: {type: constant, value: 7}
  pick: {type: multiport_switch, index: $choice}
wires:
  - a.y -> pick.u1
  - b.y -> pick.u2
)";

TEST(Extends, TakesTheWiringAndOverridesParametersAndSettings) {
  testing::write_scratch_file("base.yaml", kBase);
  const std::string path = testing::write_scratch_file("variant.yaml", R"(extends: base.yaml
name: variant
duration: 3
parameters: {choice: 1}
)");
  const DiagramSpec spec = load_diagram_file(path);
  EXPECT_EQ(spec.name, "variant");
  EXPECT_EQ(spec.duration, 3.0);
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(compile(spec), options);
  sim.initialize();
  EXPECT_EQ(sim.signal("pick.y")(0), 7.0);
  // The base alone picks its first input.
  Simulator base(compile(load_diagram_file((testing::scratch_folder() / "base.yaml").string())),
                 options);
  base.initialize();
  EXPECT_EQ(base.signal("pick.y")(0), 2.0);
}

TEST(Extends, UnknownParameterIsLocatedInTheExtendingFile) {
  testing::write_scratch_file("base.yaml", kBase);
  const std::string path =
      testing::write_scratch_file("variant.yaml", "extends: base.yaml\nparameters: {chioce: 1}\n");
  try {
    load_diagram_file(path);
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_EQ(std::string(e.what()), path +
                                         ":2:14: error: the extended diagram has no parameter "
                                         "'chioce' (did you mean 'choice'?)");
  }
}

TEST(Extends, BlocksCannotBeAddedByAnExtension) {
  testing::write_scratch_file("base.yaml", kBase);
  const std::string path =
      testing::write_scratch_file("variant.yaml", "extends: base.yaml\nblocks: {}\n");
  try {
    load_diagram_file(path);
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2:1: error: a diagram that extends another "
                                                "cannot have 'blocks'"),
              std::string::npos)
        << e.what();
  }
}

TEST(Extends, ACycleNamesTheChainOfFiles) {
  const std::string a = testing::write_scratch_file("a.yaml", "extends: b.yaml\n");
  const std::string b = testing::write_scratch_file("b.yaml", "extends: a.yaml\n");
  try {
    load_diagram_file(a);
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find("diagrams extend each other in a cycle: " + a + " -> " +
                                         b + " -> " + a),
              std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(b + ":1:10: error:", 0), 0u) << e.what();
  }
}

TEST(Extends, MissingBaseFile) {
  const std::string path = testing::write_scratch_file("variant.yaml", "extends: nowhere.yaml\n");
  try {
    load_diagram_file(path);
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":1:10: error: cannot open the extended diagram"),
              std::string::npos)
        << e.what();
  }
}

TEST(MultiportSwitch, IndexOutOfRangeIsLocated) {
  const std::string error = testing::compile_error(R"(blocks:
  a: {type: constant, value: 1}
  s: {type: multiport_switch, inputs: 2, index: 2}
wires:
  - a.y -> s.u1
  - a.y -> s.u2
)");
  EXPECT_NE(
      error.find("test.yaml:3:49: error: block 's', parameter 'index': must be between 0 and 1"),
      std::string::npos)
      << error;
}

TEST(Stop, EndsTheRunAtTheFirstTickItsInputIsNonzero) {
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(compile(load_diagram_text(R"(duration: 10
blocks:
  t: {type: step, time: 0.25}
  end: {type: stop}
wires:
  - t.y -> end.u
)",
                                          "test.yaml")),
                options);
  sim.run();
  EXPECT_TRUE(sim.stopped_early());
  EXPECT_DOUBLE_EQ(sim.time(), 0.25);
}

}  // namespace
}  // namespace tandem
