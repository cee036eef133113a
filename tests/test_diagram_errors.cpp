// Bad diagrams: each is rejected with one message that names the file, line and column.

#include <gtest/gtest.h>

#include "harness.hpp"

namespace tandem {
namespace {

using testing::compile_error;

/// Asserts that compiling `yaml` fails at `location` ("test.yaml:L:C") with `fragment`.
void expect_error(const std::string& yaml, const std::string& location,
                  const std::string& fragment) {
  const std::string error = compile_error(yaml);
  ASSERT_FALSE(error.empty()) << "the diagram compiled";
  EXPECT_EQ(error.rfind(location + ": error: ", 0), 0u) << error;
  EXPECT_NE(error.find(fragment), std::string::npos) << error;
}

TEST(DiagramErrors, AlgebraicLoopNamesTheBlocksInTheCycle) {
  expect_error(R"(blocks:
  src: {type: constant, value: 1}
  add: {type: sum, signs: "+-"}
  g1: {type: gain, k: 2}
  g2: {type: gain, k: 3}
wires:
  - src.y -> add.u1
  - g2.y -> add.u2
  - add.y -> g1.u
  - g1.y -> g2.u
)",
               "test.yaml:3:3", "algebraic loop: add -> g1 -> g2 -> add");
}

TEST(DiagramErrors, LoopThroughAnIntegratorIsNotAlgebraic) {
  EXPECT_EQ(compile_error(R"(blocks:
  add: {type: sum, signs: "+-"}
  src: {type: constant, value: 1}
  x: {type: integrator}
wires:
  - src.y -> add.u1
  - x.y -> add.u2
  - add.y -> x.u
)"),
            "");
}

TEST(DiagramErrors, WidthMismatchPointsAtTheWire) {
  expect_error(R"(blocks:
  src: {type: constant, value: [1, 2, 3]}
  x: {type: integrator, x0: [0, 0]}
wires:
  - src.y -> x.u
)",
               "test.yaml:5:5", "width mismatch: src.y has 3 element(s) but x.u expects 2");
}

TEST(DiagramErrors, UnknownPortSuggestsTheClosestName) {
  expect_error(R"(blocks:
  src: {type: constant, value: 1}
  g: {type: gain, k: 2}
wires:
  - src.y -> g.uu
)",
               "test.yaml:5:5", "has no input port 'uu' (did you mean 'u'?)");
}

TEST(DiagramErrors, UndrivenInputPointsAtTheBlock) {
  expect_error(R"(blocks:
  src: {type: constant, value: 1}
  add: {type: sum, signs: "++"}
wires:
  - src.y -> add.u1
)",
               "test.yaml:3:3", "input 'add.u2' is not driven");
}

TEST(DiagramErrors, InputDrivenTwice) {
  expect_error(R"(blocks:
  a: {type: constant, value: 1}
  b: {type: constant, value: 2}
  g: {type: gain, k: 2}
wires:
  - a.y -> g.u
  - b.y -> g.u
)",
               "test.yaml:7:5", "is driven twice: by a.y (line 6) and by b.y");
}

TEST(DiagramErrors, UnknownBlockTypeSuggestsARegisteredType) {
  expect_error(R"(blocks:
  g: {type: gian, k: 2}
)",
               "test.yaml:2:13", "unknown block type 'gian' (did you mean 'gain'?)");
}

TEST(DiagramErrors, UnknownBlockInWire) {
  expect_error(R"(blocks:
  src: {type: constant, value: 1}
  gain1: {type: gain, k: 2}
wires:
  - src.y -> gain2.u
)",
               "test.yaml:5:5", "unknown block 'gain2' (did you mean 'gain1'?)");
}

TEST(DiagramErrors, UnknownParameterSuggestsTheClosestName) {
  expect_error(R"(blocks:
  s: {type: sine, amplitude: 1, frequncy: 2}
)",
               "test.yaml:2:33", "has no parameter 'frequncy' (did you mean 'frequency'?)");
}

TEST(DiagramErrors, MissingRequiredParameter) {
  expect_error(R"(blocks:
  g: {type: gain}
)",
               "test.yaml:2:3", "block 'g' is missing required parameter 'k'");
}

TEST(DiagramErrors, ParameterOfTheWrongType) {
  expect_error(R"(blocks:
  g: {type: gain, k: fast}
)",
               "test.yaml:2:22", "parameter 'k': expected a number, got 'fast'");
}

TEST(DiagramErrors, UnknownParameterReference) {
  expect_error(R"(parameters: {gain: 2}
blocks:
  g: {type: gain, k: $gian}
)",
               "test.yaml:3:22", "unknown diagram parameter '$gian' (did you mean 'gain'?)");
}

TEST(DiagramErrors, PeriodThatIsNotAMultipleOfTheBaseStep) {
  expect_error(R"(rate: 1000
blocks:
  src: {type: constant, value: 1}
  d: {type: unit_delay, period: 0.0025}
wires:
  - src.y -> d.u
)",
               "test.yaml:4:33", "period 0.002500 s is not a multiple of the base step");
}

TEST(DiagramErrors, ContinuousBlockCannotHaveAPeriod) {
  expect_error(R"(blocks:
  src: {type: constant, value: 1}
  x: {type: integrator, period: 0.01}
wires:
  - src.y -> x.u
)",
               "test.yaml:3:33", "a block with continuous states cannot have a period");
}

TEST(DiagramErrors, MalformedYamlPointsAtTheSyntaxError) {
  expect_error("blocks:\n  g: {type: gain, k: [1, 2}\n", "test.yaml:2:27", "malformed YAML");
}

TEST(DiagramErrors, UnknownTopLevelSection) {
  expect_error("blocks: {}\nwire: []\n", "test.yaml:2:1",
               "unknown section 'wire' (did you mean 'wires'?)");
}

TEST(DiagramErrors, UnknownSolverMethod) {
  expect_error("solver: {method: cvode}\nblocks: {}\n", "test.yaml:1:18",
               "unknown solver method 'cvode'");
}

TEST(DiagramErrors, UnknownLoggedSignal) {
  expect_error(R"(blocks:
  src: {type: constant, value: 1}
log: {file: out.csv, signals: [src.x]}
)",
               "test.yaml:3:32", "has no output port 'x' (did you mean 'y'?)");
}

TEST(DiagramErrors, BadWireSyntax) {
  expect_error(R"(blocks:
  src: {type: constant, value: 1}
  g: {type: gain, k: 1}
wires:
  - src.y => g.u
)",
               "test.yaml:5:5", "a wire is written \"block.port -> block.port\"");
}

TEST(DiagramErrors, BlockDefinedTwice) {
  expect_error("blocks:\n  g: {type: gain, k: 1}\n  g: {type: gain, k: 2}\n", "test.yaml:3:3",
               "block 'g' is defined twice");
}

TEST(DiagramErrors, SumOfInputsOfDifferentWidths) {
  expect_error(R"(blocks:
  a: {type: constant, value: [1, 2]}
  b: {type: constant, value: [1, 2, 3]}
  s: {type: sum}
wires:
  - a.y -> s.u1
  - b.y -> s.u2
)",
               "test.yaml:4:3", "cannot take the widths of its inputs (u1=2, u2=3)");
}

}  // namespace
}  // namespace tandem
