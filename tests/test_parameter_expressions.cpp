// Parameter expressions (`k: 1/$m`, `wn: sqrt($k/$m)`, `x0: [$a, 2*$a]`, `pi`), their errors,
// unused diagram parameters, and a diagram with several independent mistakes reporting all.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>

#include "harness.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"

namespace tandem {
namespace {

using testing::compile_error;
using testing::simulate;

/// The value of constant block `c` in a diagram with `parameters` and `value`.
Eigen::VectorXd constant_value(const std::string& parameters, const std::string& value) {
  auto sim = simulate("parameters: " + parameters +
                      "\nblocks:\n  c: {type: constant, value: " + value + "}\n");
  sim->step();
  const auto y = sim->signal("c.y");
  return Eigen::VectorXd(y);
}

TEST(ParameterExpressions, FormulasOfDiagramParametersAreEvaluated) {
  EXPECT_DOUBLE_EQ(constant_value("{m: 4}", "1/$m")(0), 0.25);
  EXPECT_DOUBLE_EQ(constant_value("{k: 50, m: 2}", "sqrt($k/$m)")(0), 5.0);
  EXPECT_DOUBLE_EQ(constant_value("{}", "pi")(0), std::numbers::pi);
  EXPECT_DOUBLE_EQ(constant_value("{}", "2*pi")(0), 2 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(constant_value("{a: -1}", "-$a")(0), 1.0);  // -(-1), not --1
  EXPECT_DOUBLE_EQ(constant_value("{a: 3}", "$a^2")(0), 9.0);
  const Eigen::VectorXd v = constant_value("{a: 1.5}", "[$a, 2*$a, exp(0)]");
  ASSERT_EQ(v.size(), 3);
  EXPECT_DOUBLE_EQ(v(0), 1.5);
  EXPECT_DOUBLE_EQ(v(1), 3.0);
  EXPECT_DOUBLE_EQ(v(2), 1.0);
}

TEST(ParameterExpressions, DiagramParametersMayUseEachOther) {
  // wn is written before k and m; order does not matter, only that there is no cycle.
  EXPECT_DOUBLE_EQ(constant_value("{wn: sqrt($k/$m), k: 8, m: 2}", "$wn")(0), 2.0);
  EXPECT_DOUBLE_EQ(constant_value("{a: 2, b: 3*$a, c: $b + $a}", "$c")(0), 8.0);
  // A matrix entry.
  auto sim = simulate(
      "parameters: {a: 2}\nblocks:\n  c: {type: constant, value: [1, 1]}\n"
      "  g: {type: gain, k: [[$a, 0], [0, 1/$a]]}\nwires:\n  - c.y -> g.u\n");
  sim->step();
  EXPECT_DOUBLE_EQ(sim->signal("g.y")(0), 2.0);
  EXPECT_DOUBLE_EQ(sim->signal("g.y")(1), 0.5);
}

TEST(ParameterExpressions, ErrorsAreLocatedAtTheExpression) {
  EXPECT_EQ(compile_error("parameters: {m: 2}\nblocks:\n  c: {type: constant, value: 1/$mm}\n"),
            "test.yaml:3:30: error: unknown diagram parameter '$mm' (did you mean 'm'?)");
  // A cycle, found where the parameter is used and located at the parameter's own value.
  const std::string cycle =
      compile_error("parameters: {a: 2*$b, b: $a}\nblocks:\n  c: {type: constant, value: $a}\n");
  EXPECT_NE(cycle.find("error: diagram parameters refer to each other in a cycle: $a -> $b -> $a"),
            std::string::npos)
      << cycle;
  EXPECT_EQ(cycle.rfind("test.yaml:1:", 0), 0u) << cycle;
  EXPECT_EQ(compile_error("blocks:\n  c: {type: constant, value: 2*(3}\n"),
            "test.yaml:2:30: error: block 'c', parameter 'value': cannot evaluate '2*(3': "
            "Missing parenthesis");
  EXPECT_EQ(compile_error("parameters: {name: fast}\nblocks:\n  c: {type: constant, value: "
                          "2*$name}\n"),
            "test.yaml:3:30: error: diagram parameter '$name' is used in a formula but is "
            "'fast', not a number");
  EXPECT_EQ(compile_error("blocks:\n  c: {type: constant, value: 1/0}\n"),
            "test.yaml:2:30: error: block 'c', parameter 'value': '1/0' is not a finite number");
  // Formulas are for numbers: a string parameter takes the text with the numbers put in (a
  // quoted "$gain" stays as written).
  auto sim = simulate(
      "parameters: {gain: 3}\nblocks:\n  c: {type: constant, value: 2}\n"
      "  f: {type: expression, expr: $gain*u1}\nwires:\n  - c.y -> f.u1\n");
  sim->step();
  EXPECT_DOUBLE_EQ(sim->signal("f.y")(0), 6.0);
}

TEST(ParameterExpressions, ParametersUsedManyTimesAreResolvedOnce) {
  // a40 = 2^40 a0 through 40 parameters each using the previous one twice: resolving each
  // reference anew would take 2^40 evaluations.
  std::string parameters = "{a0: 1";
  for (int i = 1; i <= 40; ++i)
    parameters += ", a" + std::to_string(i) + ": $a" + std::to_string(i - 1) + " + $a" +
                  std::to_string(i - 1);
  EXPECT_DOUBLE_EQ(constant_value(parameters + "}", "$a40")(0), std::ldexp(1.0, 40));
}

TEST(ParameterExpressions, ACommaIsNotADecimalPointAndAQuotedFormulaIsStillOne) {
  EXPECT_EQ(compile_error("blocks:\n  c: {type: constant, value: \"1,5\"}\n"),
            "test.yaml:2:30: error: block 'c', parameter 'value': '1,5' has 2 comma-separated "
            "values where one number belongs (a decimal point is '.'; a list is written [a, b])");
  EXPECT_DOUBLE_EQ(constant_value("{a: 3}", "\"max($a, 1)\"")(0), 3.0);
  // Only an exact quoted "$name" stays literal text: here the formula text "$k" itself.
  const std::string literal = compile_error(
      "parameters: {k: 2}\nblocks:\n  c: {type: constant, value: 1}\n"
      "  f: {type: expression, expr: \"$k\"}\nwires:\n  - c.y -> f.u1\n");
  EXPECT_NE(literal.find("parameter 'expr': syntax error in expression at character 1: "
                         "Unexpected token \"$k"),
            std::string::npos)
      << literal;
}

TEST(ParameterExpressions, SetReEvaluatesWhatDependsOnTheParameter) {
  // The example's 1/m gain follows m: a heavier mass responds more slowly.
  const std::string file =
      std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/mass_spring_damper.yaml";
  auto run = [&](const std::string& set) {
    DiagramSpec spec = load_diagram_file(file);
    if (!set.empty()) apply_override(spec, set);
    spec.duration = 1.5;
    SimulatorOptions options;
    options.write_log = false;
    Simulator sim(compile(spec), options);
    const int b = sim.diagram().find_block("inv_m");
    EXPECT_GE(b, 0);
    sim.run();
    return std::tuple<double, double, double>(sim.signal("x.y")(0), sim.signal("accel.y")(0),
                                              sim.signal("inv_m.y")(0));
  };
  const auto [x2, force2, accel2] = run("");
  const auto [x4, force4, accel4] = run("m=4");
  // inv_m is k: 1/$m, so its output is the net force divided by the mass that was set.
  EXPECT_DOUBLE_EQ(accel2, force2 / 2.0);
  EXPECT_DOUBLE_EQ(accel4, force4 / 4.0);
  // 0.5 s after the unit step: x = (F/k) (1 - cos(wn t)) with wn = sqrt(k/m), lightly damped
  // (zeta = c / (2 sqrt(k m)) <= 0.05), so within 10 %.
  auto undamped = [](double m) {
    return (1.0 / 50.0) * (1.0 - std::cos(std::sqrt(50.0 / m) * 0.5));
  };
  EXPECT_NEAR(x2, undamped(2.0), 0.1 * undamped(2.0));
  EXPECT_NEAR(x4, undamped(4.0), 0.1 * undamped(4.0));
}

TEST(ParameterExpressions, ABadFormulaIsQuotedAsWrittenPointedIntoAndSaidOnce) {
  // A diagram parameter's formula that cannot be evaluated: one error at the formula (the
  // column of the failure, here its end), however many blocks use it and however (the whole
  // value, in a formula, in a vector), never the text with the numbers put in.
  EXPECT_EQ(compile_error("parameters:\n  m: 9.99\n  zeta: 0.7\n  wn: ($m/(2*$zeta))^2 +\n"
                          "blocks:\n  a: {type: constant, value: $wn}\n"
                          "  b: {type: constant, value: 2*$wn}\n"
                          "  c: {type: constant, value: [1, $wn]}\n"),
            "test.yaml:4:25: error: diagram parameter 'wn': cannot evaluate '($m/(2*$zeta))^2 +': "
            "Unexpected end of expression");
  // A parameter standing for another is followed to the formula at fault.
  EXPECT_EQ(compile_error("parameters: {m: 2, k: $w, w: 1/$m +}\n"
                          "blocks:\n  a: {type: constant, value: $k}\n"),
            "test.yaml:1:36: error: diagram parameter 'w': cannot evaluate '1/$m +': Unexpected "
            "end of expression");
  // A block's formula: the column of the token muParser stopped at, in the text as written
  // (after a quote, and in an element of a vector).
  EXPECT_EQ(
      compile_error("parameters: {m: 2}\nblocks:\n  c: {type: constant, value: 2*$m + * 3}\n"),
      "test.yaml:3:37: error: block 'c', parameter 'value': cannot evaluate '2*$m + * 3': "
      "Unexpected operator \"*\" found");
  EXPECT_EQ(compile_error("parameters: {m: 2}\nblocks:\n  c: {type: constant, value: \"$m*(\"}\n"),
            "test.yaml:3:35: error: block 'c', parameter 'value': cannot evaluate '$m*(': "
            "Unexpected end of expression");
  EXPECT_EQ(
      compile_error("parameters: {m: 2}\nblocks:\n  c: {type: constant, value: [1, $m foo]}\n"),
      "test.yaml:3:37: error: block 'c', parameter 'value': cannot evaluate '$m foo': Unexpected "
      "token \"foo\" found");
  EXPECT_EQ(compile_error("parameters: {m: 2}\nblocks:\n  c: {type: constant, value: 1/($m-$m)}\n"),
            "test.yaml:3:30: error: block 'c', parameter 'value': '1/($m-$m)' is not a finite "
            "number");
  // A formula a --set gave is located at the --set, quoted as typed.
  DiagramSpec spec = load_diagram_text(
      "parameters: {m: 2, w: 1}\nblocks:\n  c: {type: constant, value: $w}\n", "test.yaml");
  apply_override(spec, "w=2*$m+");
  try {
    compile(spec);
    ADD_FAILURE() << "a bad formula was accepted";
  } catch (const DiagramError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set w=2*$m+: error: diagram parameter 'w': cannot evaluate '2*$m+': Unexpected "
              "end of expression");
  }
  // A formula passed to a subsystem instance is the including diagram's: quoted and located
  // there, with the instance named.
  testing::write_scratch_file("formula_sub.yaml",
                              "parameters: {gain: 1}\ninputs: {u: g.u}\noutputs: {y: g.y}\n"
                              "blocks:\n  g: {type: gain, k: 2*$gain}\n");
  const std::string user = testing::write_scratch_file(
      "formula_user.yaml",
      "parameters: {wn: 5}\nblocks:\n  c: {type: constant, value: 1}\n"
      "  sub: {type: subsystem, file: formula_sub.yaml, gain: 2*$wn+}\nwires:\n  - c.y -> sub.u\n");
  try {
    compile(load_diagram_file(user));
    ADD_FAILURE() << "a bad formula passed to a subsystem was accepted";
  } catch (const DiagramError& e) {
    EXPECT_EQ(std::string(e.what()),
              user +
                  ":4:62: error: parameter 'gain' passed to the subsystem: cannot evaluate "
                  "'2*$wn+': Unexpected end of expression (in subsystem 'sub' included at " +
                  user + ":4:3)");
  }
  // A string parameter is not a formula: `$gain*u1` is an expression block's text.
  EXPECT_EQ(compile_error("parameters: {gain: 3}\nblocks:\n  c: {type: constant, value: 2}\n"
                          "  f: {type: expression, expr: $gain*u1}\nwires:\n  - c.y -> f.u1\n"),
            "");
}

TEST(ParameterExpressions, UnusedDiagramParameterIsAWarning) {
  const std::string file = testing::write_scratch_file(
      "unused.yaml", "parameters: {k: 2, spare: 3}\nblocks:\n  c: {type: constant, value: $k}\n");
  const CompiledDiagram diagram = compile(load_diagram_file(file));
  ASSERT_EQ(diagram.warnings.size(), 1u);
  EXPECT_EQ(diagram.warnings[0].text(),
            file + ":1:20: warning: diagram parameter 'spare' is not used by any block");
  // Used only through another parameter counts as used.
  const std::string chained = testing::write_scratch_file(
      "chained.yaml",
      "parameters: {k: 2, twice: 2*$k}\nblocks:\n  c: {type: constant, value: $twice}\n");
  EXPECT_TRUE(compile(load_diagram_file(chained)).warnings.empty());
}

TEST(DiagramErrors, SeveralIndependentMistakesAreAllReportedInFileOrder) {
  const std::string error = compile_error(R"(blocks:
  src: {type: stpe}
  g: {type: gain, k: 2, kk: 3}
  lp: {type: low_pass, cutoff: -1}
  c: {type: constant, value: [1, 2]}
  d: {type: gain, k: [[1, 0, 0]]}
  e: {type: sum}
  h: {type: gain, k: 1}
  j: {type: gain, k: 1}
wires:
  - src.y -> h.u
  - c.y -> d.u
  - c.y -> j.uu
  - c.y -> g.u
)");
  EXPECT_EQ(error,
            "test.yaml:2:15: error: unknown block type 'stpe' (did you mean 'step'?)\n"
            "test.yaml:3:25: error: block 'g' (gain) has no parameter 'kk' (did you mean 'k'?)\n"
            "test.yaml:4:32: error: block 'lp', parameter 'cutoff': must be > 0 (Hz), got -1\n"
            "test.yaml:7:3: error: inputs 'e.u1' and 'e.u2' are not driven by any wire\n"
            "test.yaml:13:5: error: block 'j' (gain) has no input port 'uu' (did you mean "
            "'u'?); its inputs are: u");
  // Not repeated: h.u is undriven only because src could not be built, j.u only because its
  // wire names a wrong port; the wire into g (not built) is not looked at.

  // Two required parameters missing at the same block: both said.
  EXPECT_EQ(compile_error("blocks:\n  tf: {type: transfer_function}\n"),
            "test.yaml:2:3: error: block 'tf' is missing required parameter 'num'\n"
            "test.yaml:2:3: error: block 'tf' is missing required parameter 'den'");
  // A typo in a wire's source hides only the input that wire was for.
  EXPECT_EQ(compile_error(R"(blocks:
  ctrl: {type: gain, k: 1}
  filter: {type: gain, k: 1}
wires:
  - plnt.y -> ctrl.u
)"),
            "test.yaml:3:3: error: input 'filter.u' is not driven by any wire\n"
            "test.yaml:5:5: error: unknown block 'plnt'");

  // Width mismatches across unrelated blocks, both reported.
  const std::string widths = compile_error(R"(blocks:
  a: {type: constant, value: [1, 2]}
  b: {type: gain, k: [[1, 0, 0]]}
  c: {type: constant, value: [1, 2, 3, 4]}
  d: {type: gain, k: [[1, 0]]}
wires:
  - a.y -> b.u
  - c.y -> d.u
)");
  EXPECT_EQ(widths,
            "test.yaml:7:5: error: width mismatch: a.y has 2 element(s) but b.u expects 3\n"
            "test.yaml:8:5: error: width mismatch: c.y has 4 element(s) but d.u expects 2");
}

}  // namespace
}  // namespace tandem
