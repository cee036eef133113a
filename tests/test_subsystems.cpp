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

/// The issue's DC motor: an exposed input `load` that feeds the inner `inputs_mux.u2`.
const char* kDcMotor = R"(name: dc_motor
parameters: {kt: 0.05, j: 0.01}
blocks:
  torque: {type: gain, k: $kt}
  inputs_mux: {type: sum, signs: "+-"}
  inv_j: {type: gain, k: 1/$j}
  w: {type: integrator, x0: 0}
inputs:
  current: torque.u
  load: inputs_mux.u2
outputs:
  speed: w.y
wires:
  - torque.y -> inputs_mux.u1
  - inputs_mux.y -> inv_j.u
  - inv_j.y -> w.u
)";

/// The message compiling the diagram `text` (written as user.yaml beside dc_motor.yaml) with
/// `overrides` gives, "" if none.
std::string motor_error(const std::string& text, const std::vector<std::string>& overrides = {},
                        const std::string& motor = kDcMotor) {
  testing::write_scratch_file("dc_motor.yaml", motor);
  const std::string user = testing::write_scratch_file("user.yaml", text);
  try {
    DiagramSpec spec = load_diagram_file(user);
    for (const auto& assignment : overrides) apply_override(spec, assignment);
    compile(spec);
  } catch (const DiagramError& e) {
    return e.what();
  }
  return "";
}

const char* kMotorUser = R"(name: user
blocks:
  i: {type: constant, value: 1}
  l: {type: constant, value: 0.1}
  motor: {type: subsystem, file: dc_motor.yaml}
wires:
  - i.y -> motor.current
  - l.y -> motor.load
)";

TEST(SubsystemErrors, AnUndrivenExposedInputIsNamedAsWrittenAtTheInstance) {
  const std::string user = (testing::scratch_folder() / "user.yaml").string();
  std::string text = kMotorUser;
  text.erase(text.find("  - l.y -> motor.load\n"));
  EXPECT_EQ(motor_error(text), user + ":5:3: error: input 'motor.load' is not driven by any wire");
}

TEST(SubsystemErrors, AnExposedInputDrivenTwiceIsNamedAsWritten) {
  const std::string user = (testing::scratch_folder() / "user.yaml").string();
  // Twice from the user's file.
  EXPECT_EQ(motor_error(std::string(kMotorUser) + "  - i.y -> motor.load\n"),
            user + ":9:5: error: input 'motor.load' is driven twice: by l.y (line 8) and by i.y");
  // Once inside the subsystem, to the inner port it exposes, and once by its user.
  std::string inner = kDcMotor;
  inner += "  - torque.y -> inputs_mux.u2\n";
  const std::string motor = (testing::scratch_folder() / "dc_motor.yaml").string();
  EXPECT_EQ(motor_error(kMotorUser, {}, inner),
            user + ":8:5: error: input 'motor.load' is driven twice: by motor.torque.y (" + motor +
                ":17:5, into 'motor.inputs_mux.u2') and by l.y");
}

TEST(SubsystemErrors, NestedSubsystemsNameTheOutermostExposedInputOrTheTrail) {
  testing::write_scratch_file("drive.yaml", R"(blocks:
  m: {type: subsystem, file: dc_motor.yaml}
inputs: {i: m.current, tl: m.load}
outputs: {w: m.speed}
)");
  const std::string user = (testing::scratch_folder() / "user.yaml").string();
  EXPECT_EQ(motor_error(R"(blocks:
  c: {type: constant, value: 1}
  drive: {type: subsystem, file: drive.yaml}
wires:
  - c.y -> drive.i
)"),
            user + ":3:3: error: input 'drive.tl' is not driven by any wire");
  // A subsystem that does not expose its inner subsystem's input: named inside it, at the
  // inner instance, with the path that led there.
  const std::string drive = testing::write_scratch_file("drive.yaml", R"(blocks:
  m: {type: subsystem, file: dc_motor.yaml}
inputs: {i: m.current}
outputs: {w: m.speed}
)");
  EXPECT_EQ(motor_error(R"(blocks:
  c: {type: constant, value: 1}
  drive: {type: subsystem, file: drive.yaml}
wires:
  - c.y -> drive.i
)"),
            drive +
                ":2:3: error: input 'drive.m.load' is not driven by any wire (in subsystem "
                "'drive' included at " +
                user + ":3:3)");
}

TEST(SubsystemErrors, AWidthMismatchAtAnExposedInputNamesIt) {
  std::string text = kMotorUser;
  text.replace(text.find("value: 0.1"), 10, "value: [1, 2]");
  const std::string user = (testing::scratch_folder() / "user.yaml").string();
  const std::string motor = (testing::scratch_folder() / "dc_motor.yaml").string();
  // The block inside that cannot take it names the exposed input and the path there.
  EXPECT_EQ(motor_error(text), motor +
                                   ":5:3: error: block 'motor.inputs_mux' (sum) cannot take the "
                                   "widths of its inputs (u1=1, u2=2 from motor.load) (in "
                                   "subsystem 'motor' included at " +
                                   user + ":5:3)");
  // A wire into an exposed input whose width is fixed inside.
  std::string fixed = kDcMotor;
  fixed.replace(fixed.find("x0: 0}"), 6, "x0: [0, 0]}");
  fixed.replace(fixed.find("  load: inputs_mux.u2"), 21, "  load: inputs_mux.u2\n  w0: w.u");
  fixed.erase(fixed.find("  - inv_j.y -> w.u\n"));
  std::string wired = kMotorUser;
  wired += "  - l.y -> motor.w0\n";
  EXPECT_EQ(motor_error(wired, {}, fixed),
            user + ":9:5: error: width mismatch: l.y has 1 element(s) but motor.w0 expects 2");
}

TEST(SubsystemErrors, AValueFromASetThatFailsInsideNamesTheSet) {
  const std::string user = (testing::scratch_folder() / "user.yaml").string();
  const std::string motor = (testing::scratch_folder() / "dc_motor.yaml").string();
  const std::string trail = " (in subsystem 'motor' included at " + user + ":5:3)";
  // A parameter of the subsystem, used by a block inside.
  EXPECT_EQ(motor_error(kMotorUser, {"motor.kt=abc"}),
            motor +
                ":4:27: error: block 'motor.torque', parameter 'k': expected a number, got "
                "'abc' (the value comes from --set motor.kt=abc)" +
                trail);
  // In a formula, and a value out of its range.
  EXPECT_EQ(motor_error(kMotorUser, {"motor.j=abc"}),
            motor +
                ":6:26: error: diagram parameter '$j' is used in a formula but is 'abc', not "
                "a number (the value comes from --set motor.j=abc)" +
                trail);
  const std::string range = motor_error(kMotorUser, {"motor.j=0"});
  EXPECT_EQ(range.rfind(motor + ":6:26: error: block 'motor.inv_j', parameter 'k': ", 0), 0u)
      << range;
  EXPECT_NE(range.find("(the value comes from --set motor.j=0)" + trail), std::string::npos)
      << range;
  // A diagram parameter of the user's file passed down, set by --set.
  std::string passed = kMotorUser;
  passed.replace(passed.find("name: user\n"), 11, "name: user\nparameters: {g: 1}\n");
  passed.replace(passed.find("file: dc_motor.yaml}"), 20, "file: dc_motor.yaml, kt: $g}");
  EXPECT_EQ(motor_error(passed, {"g=abc"}),
            motor +
                ":4:27: error: block 'motor.torque', parameter 'k': expected a number, got "
                "'abc' (the value comes from --set g=abc) (in subsystem 'motor' included at " +
                user + ":6:3)");
  // A block parameter inside, set directly: located at the --set itself, with where the block
  // is.
  EXPECT_EQ(motor_error(kMotorUser, {"motor.torque.k=abc"}),
            "--set motor.torque.k=abc: error: block 'motor.torque', parameter 'k': expected a "
            "number, got 'abc' (block 'motor.torque' is at " +
                motor + ":4:3)" + trail);
  EXPECT_EQ(motor_error(kMotorUser, {"motor.torque.kk=1"}),
            "--set motor.torque.kk=1: error: block 'motor.torque' (gain) has no parameter 'kk' "
            "(did you mean 'k'?) (block 'motor.torque' is at " +
                motor + ":4:3)" + trail);
}

TEST(SubsystemErrors, AValueFromASetNamesItAtTheTopToo) {
  DiagramSpec spec = load_diagram_text(R"(parameters: {g: 1, h: $g}
blocks:
  c: {type: constant, value: $h}
  d: {type: gain, k: 2*$h}
wires:
  - c.y -> d.u
)",
                                       "test.yaml");
  apply_override(spec, "g=[1, x]");
  try {
    compile(spec);
    FAIL();
  } catch (const DiagramError& e) {
    // Through $h, which refers to $g: the --set of g is named for both of its uses.
    EXPECT_NE(std::string(e.what()).find("test.yaml:3:30: error: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(the value comes from --set g=[1, x])"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml:4:22: error: diagram parameter '$h' is used "
                                         "in a formula but is a list or map, not a number (the "
                                         "value comes from --set g=[1, x])"),
              std::string::npos)
        << e.what();
  }
}

TEST(SubsystemErrors, AMistakeInTheSubsystemsFileNamesTheInstanceThatLedThere) {
  const std::string user = (testing::scratch_folder() / "user.yaml").string();
  const std::string motor = (testing::scratch_folder() / "dc_motor.yaml").string();
  const std::string trail = " (in subsystem 'motor' included at " + user + ":5:3)";
  // An exposed input naming a block, or a port, the subsystem does not have.
  std::string inner = kDcMotor;
  inner.replace(inner.find("load: inputs_mux.u2"), 19, "load: inputs_mx.u2");
  EXPECT_EQ(
      motor_error(kMotorUser, {}, inner),
      motor + ":10:3: error: unknown block 'motor.inputs_mx' (did you mean 'inputs_mux'?)" + trail);
  inner = kDcMotor;
  inner.replace(inner.find("load: inputs_mux.u2"), 19, "load: inputs_mux.u3");
  EXPECT_EQ(motor_error(kMotorUser, {}, inner),
            motor +
                ":10:3: error: block 'motor.inputs_mux' (sum) has no input port 'u3' (did you "
                "mean 'u1'?); its inputs are: u1, u2" +
                trail);
  // A wire inside it, two subsystems deep: the whole path, outermost first.
  inner = kDcMotor;
  inner.replace(inner.find("inv_j.y -> w.u"), 14, "inv_j.y -> w.uu");
  const std::string drive = testing::write_scratch_file("drive.yaml", R"(blocks:
  m: {type: subsystem, file: dc_motor.yaml}
inputs: {i: m.current, tl: m.load}
)");
  EXPECT_EQ(motor_error(R"(blocks:
  c: {type: constant, value: 1}
  drive: {type: subsystem, file: drive.yaml}
wires:
  - c.y -> drive.i
  - c.y -> drive.tl
)",
                        {}, inner),
            motor +
                ":16:5: error: block 'drive.m.w' (integrator) has no input port 'uu' (did you "
                "mean 'u'?); its inputs are: u (in subsystem 'drive' included at " +
                user + ":3:3, in subsystem 'drive.m' included at " + drive + ":2:3)");
}

TEST(SubsystemErrors, TheCommandLineNamesTheSetAsTypedAndExits2) {
  fs::remove(testing::scratch_folder() / "user.csv");  // of an earlier run of the test, if any
  testing::write_scratch_file("dc_motor.yaml", kDcMotor);
  std::string text = kMotorUser;
  text += "log: {file: user.csv, signals: [motor.speed]}\n";
  testing::write_scratch_file("user.yaml", text);
  const auto result = testing::run_tandem("run user.yaml --duration 0.01 --set motor.kt=abc");
  EXPECT_EQ(result.code, 2) << result.err;
  EXPECT_EQ(result.err,
            "dc_motor.yaml:4:27: error: block 'motor.torque', parameter 'k': expected "
            "a number, got 'abc' (the value comes from --set motor.kt=abc) (in "
            "subsystem 'motor' included at user.yaml:5:3)\n");
  EXPECT_FALSE(fs::exists(testing::scratch_folder() / "user.csv"));
  // Without the wire into motor.load.
  text.erase(text.find("  - l.y -> motor.load\n"), 21);
  testing::write_scratch_file("user.yaml", text);
  const auto undriven = testing::run_tandem("check user.yaml");
  EXPECT_EQ(undriven.code, 2);
  EXPECT_EQ(undriven.err, "user.yaml:5:3: error: input 'motor.load' is not driven by any wire\n");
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
