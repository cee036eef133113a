// Diagrams that extend another (`extends:`), the stop block and the multiport switch: the
// pieces that let one wiring serve several variants and end when its task is done.

#include <gtest/gtest.h>

#include <chrono>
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

/// The error loading `variant` (written as variant.yaml beside base.yaml, kBase) throws.
std::string variant_error(const std::string& variant) {
  testing::write_scratch_file("base.yaml", kBase);
  const std::string path = testing::write_scratch_file("variant.yaml", variant);
  try {
    compile(load_diagram_file(path));
  } catch (const DiagramError& e) {
    return e.what();
  }
  return "";
}

/// The value of `signal` after initialization of the diagram `variant` extending kBase.
double variant_value(const std::string& variant, const std::string& signal) {
  testing::write_scratch_file("base.yaml", kBase);
  const std::string path = testing::write_scratch_file("variant.yaml", variant);
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(compile(load_diagram_file(path)), options);
  sim.initialize();
  return sim.signal(signal)(0);
}

TEST(ExtendsChanges, BlocksAddsNewBlocksAndChangesTheParametersOfExistingOnes) {
  // `b` keeps its type and wires, with another value; `c` is new, wired in by `wires:`.
  const std::string variant = R"(extends: base.yaml
parameters: {choice: 1}
blocks:
  b: {value: 5}
  c: {type: gain, k: 3}
wires:
  - pick.y -> c.u
)";
  EXPECT_EQ(variant_value(variant, "pick.y"), 5.0);
  EXPECT_EQ(variant_value(variant, "c.y"), 15.0);
  // The same type may be said again; a value of the variant is located in the variant.
  const std::string path = (testing::scratch_folder() / "variant.yaml").string();
  EXPECT_EQ(variant_error("extends: base.yaml\nblocks:\n  b: {type: constant, value: [x]}\n"),
            path +
                ":3:30: error: block 'b', parameter 'value': element 0: expected a number, got "
                "'x'");
}

TEST(ExtendsChanges, RemoveDropsBlocksWithTheirWiresAndSignalsAndWires) {
  // `a` goes with its wire into pick.u1, and from the log; an `a` of another type takes its
  // place.
  const std::string variant = R"(extends: base.yaml
remove: [a]
blocks:
  a: {type: step, time: 0, after: 4}
wires:
  - a.y -> pick.u1
)";
  EXPECT_EQ(variant_value(variant, "pick.y"), 4.0);
  testing::write_scratch_file("base.yaml", std::string(kBase) + "log: {signals: [a.y, pick.y]}\n");
  const std::string path = testing::write_scratch_file(
      "variant.yaml",
      "extends: base.yaml\nremove: [a, \"b.y -> pick.u2\"]\nblocks:\n"
      "  c: {type: constant, value: 1}\n  d: {type: constant, value: 9}\n"
      "wires:\n  - c.y -> pick.u1\n  - d.y -> pick.u2\n");
  const DiagramSpec spec = load_diagram_file(path);
  ASSERT_EQ(spec.log.signals.size(), 1u);
  EXPECT_EQ(spec.log.signals[0].block, "pick");
  EXPECT_EQ(spec.wires.size(), 2u);
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(compile(spec), options);
  sim.initialize();
  EXPECT_EQ(sim.signal("pick.y")(0), 1.0);
  // The variant's own log names what is there: a removed block is an error there.
  const std::string own = variant_error(
      "extends: base.yaml\nremove: [a]\nwires: [b.y -> pick.u1]\n"
      "log: {signals: [a.y]}\n");
  EXPECT_EQ(own, path + ":4:17: error: unknown block 'a' (did you mean 'b'?)");
}

TEST(ExtendsChanges, AWireIntoADrivenInputReplacesOnlyWhenAsked) {
  const std::string path = (testing::scratch_folder() / "variant.yaml").string();
  const std::string base = (testing::scratch_folder() / "base.yaml").string();
  // Asked: the old wire into pick.u1 goes.
  EXPECT_EQ(variant_value("extends: base.yaml\nreplace_wires:\n  - b.y -> pick.u1\n", "pick.y"),
            7.0);
  // Not asked: driven twice, naming the old wire and how to replace it.
  EXPECT_EQ(variant_error("extends: base.yaml\nwires:\n  - b.y -> pick.u1\n"),
            path + ":3:5: error: input 'pick.u1' is driven twice: by a.y (" + base +
                ":9:5) and by b.y; to replace the extended diagram's wire, list this one under "
                "'replace_wires:' (or remove the old one: remove: ['a.y -> pick.u1'])");
  // A replacement that replaces nothing.
  EXPECT_EQ(variant_error("extends: base.yaml\nreplace_wires:\n  - b.y -> pick.u3\n"),
            path +
                ":3:5: error: wire 'b.y -> pick.u3' replaces nothing: no wire of the extended "
                "diagram " +
                base + " drives 'pick.u3'; add it under 'wires:'");
}

TEST(ExtendsChanges, WhatDoesNotExistIsRefusedWithDidYouMean) {
  const std::string path = (testing::scratch_folder() / "variant.yaml").string();
  const std::string base = (testing::scratch_folder() / "base.yaml").string();
  EXPECT_EQ(variant_error("extends: base.yaml\nremove: [pik, \"a.y -> pick.u2\", b, b]\n"),
            path + ":2:10: error: the extended diagram " + base +
                " has no block 'pik' (did you mean 'pick'?)\n" + path +
                ":2:15: error: the extended diagram " + base +
                " has no wire 'a.y -> pick.u2' (did you mean 'a.y -> pick.u1'?)\n" + path +
                ":2:36: error: block 'b' is removed twice");
  EXPECT_EQ(variant_error("extends: base.yaml\nblocks:\n  bb: {value: 1}\n"),
            path + ":3:3: error: the extended diagram " + base +
                " has no block 'bb' to change (did you mean 'b'?); a new block needs a 'type:'");
  EXPECT_EQ(variant_error("extends: base.yaml\nblocks:\n  b: {type: step}\n"),
            path + ":3:13: error: block 'b' of " + base +
                " is a 'constant': an entry of 'blocks:' with its name sets its parameters, not "
                "its type; to put another block in its place, remove it first (remove: [b]) and "
                "add it anew");
  // A parameter the block's type does not have is the usual error, in the variant.
  const std::string unknown = variant_error("extends: base.yaml\nblocks:\n  b: {valeu: 1}\n");
  EXPECT_EQ(unknown.rfind(path + ":3:7: error: block 'b' (constant) has no parameter 'valeu'", 0),
            0u)
      << unknown;
}

TEST(ExtendsChanges, OnlyAVariantMayRemoveOrReplace) {
  const std::string error = testing::compile_error(
      "blocks:\n  a: {type: constant, value: 1}\nremove: [a]\nreplace_wires: []\n");
  EXPECT_EQ(error,
            "test.yaml:3:1: error: 'remove' changes the diagram another one extends: it needs "
            "'extends:'\ntest.yaml:4:1: error: 'replace_wires' changes the diagram another one "
            "extends: it needs 'extends:'");
  // What a variant still cannot have.
  const std::string rate = variant_error("extends: base.yaml\nrate: 100\n");
  EXPECT_NE(rate.find("variant.yaml:2:1: error: a diagram that extends another cannot have "
                      "'rate'"),
            std::string::npos)
      << rate;
}

TEST(ExtendsChanges, LongListsAreAppliedInLinearTime) {
  // 20000 blocks replaced, each with its wire: a quadratic pass would take minutes.
  const int n = 20000;
  std::string base = "blocks:\n", variant = "extends: base.yaml\nremove:\n", blocks = "blocks:\n",
              replace = "replace_wires:\n", wires = "wires:\n";
  for (int i = 0; i < n; ++i) {
    const std::string k = std::to_string(i);
    base += "  c" + k + ": {type: constant, value: 1}\n  g" + k + ": {type: gain, k: 1}\n";
    variant += "  - c" + k + "\n";
    blocks += "  d" + k + ": {type: constant, value: 2}\n  e" + k + ": {type: gain, k: 3}\n";
    replace += "  - d" + k + ".y -> g" + k + ".u\n";
    wires += "  - g" + k + ".y -> e" + k + ".u\n";
  }
  base += "wires:\n";
  for (int i = 0; i < n; ++i)
    base += "  - c" + std::to_string(i) + ".y -> g" + std::to_string(i) + ".u\n";
  testing::write_scratch_file("base.yaml", base);
  // Removing the blocks takes their wires: wire g_i.u anew by replace_wires, which must then
  // find nothing to replace; so the replacement goes to a variant of a variant.
  testing::write_scratch_file("middle.yaml", "extends: base.yaml\n" + blocks + replace);
  const std::string path =
      testing::write_scratch_file("variant.yaml", "extends: middle.yaml\n" + wires);
  const auto start = std::chrono::steady_clock::now();
  const DiagramSpec spec = load_diagram_file(path);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(spec.blocks.size(), 4u * n);
  EXPECT_EQ(spec.wires.size(), 2u * n);
  EXPECT_EQ(spec.wires[0].from_block, "d0");
  EXPECT_LT(seconds, 10.0);
  // And removing them all at once.
  const std::string removed = testing::write_scratch_file("removed.yaml", variant);
  EXPECT_EQ(load_diagram_file(removed).blocks.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(load_diagram_file(removed).wires.size(), 0u);
}

TEST(ExtendsChanges, AnInputIsReplacedOnce) {
  const std::string path = (testing::scratch_folder() / "variant.yaml").string();
  EXPECT_EQ(variant_error("extends: base.yaml\nreplace_wires: [b.y -> pick.u1, a.y -> pick.u1]\n"),
            path + ":2:33: error: input 'pick.u1' is replaced twice");
}

TEST(ExtendsChanges, TheCommandLineRefusesWithExit2AndWritesNothing) {
  fs::remove(testing::scratch_folder() / "variant.csv");  // of an earlier run of the test
  testing::write_scratch_file("base.yaml", kBase);
  testing::write_scratch_file("variant.yaml",
                              "extends: base.yaml\nname: variant\nremove: [pick.u1]\n"
                              "log: {signals: [pick.y]}\n");
  const auto result = testing::run_tandem("run variant.yaml");
  EXPECT_EQ(result.code, 2);
  EXPECT_EQ(result.err,
            "variant.yaml:3:10: error: 'pick.u1' is not a block of the extended diagram "
            "base.yaml: 'remove:' takes its blocks ('pick') and its wires (\"a.y -> b.u\")\n");
  EXPECT_FALSE(fs::exists(testing::scratch_folder() / "variant.csv"));
  // Fixed, it runs.
  testing::write_scratch_file("variant.yaml",
                              "extends: base.yaml\nname: variant\nremove: [\"a.y -> pick.u1\"]\n"
                              "replace_wires: []\nwires: [b.y -> pick.u1]\n"
                              "log: {signals: [pick.y]}\n");
  const auto fixed = testing::run_tandem("run variant.yaml");
  EXPECT_EQ(fixed.code, 0) << fixed.err;
  EXPECT_TRUE(fs::exists(testing::scratch_folder() / "variant.csv"));
}

TEST(ExtendsChanges, TheExampleVariantOfTheMassSpringDamper) {
  // diagrams/examples/msd_position_control.yaml: the step of force removed, a P controller on
  // the position added, the damper's gain changed: 2 x'' + 41 x' + 500 x = 450 * 0.1.
  const DiagramSpec spec = load_diagram_file(std::string(TANDEM_SOURCE_DIR) +
                                             "/diagrams/examples/msd_position_control.yaml");
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(compile(spec), options);
  EXPECT_EQ(sim.diagram().find_block("force"), -1);
  sim.run();
  EXPECT_NEAR(sim.signal("x.y")(0), 0.09, 1e-6);
  EXPECT_EQ(sim.signal("damper.y")(0), 41.0 * sim.signal("v.y")(0));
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
