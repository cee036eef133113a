// The math_function block: each function against <cmath>, element-wise on a vector, a tanh
// inside a plant's derivative path, and a refused name.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "harness.hpp"

namespace {

using tandem::testing::compile_error;
using tandem::testing::diagram_text;
using tandem::testing::simulate;

const std::string kRk4 = "{method: ode4}";

double apply(const std::string& function, double u) {
  auto sim = simulate(diagram_text({"u: {type: constant, value: " + std::to_string(u) + "}",
                                    "f: {type: math_function, function: " + function + "}"},
                                   {"u.y -> f.u"}, kRk4));
  return sim->signal("f.y")(0);
}

TEST(BlockMathFunction, EachFunctionIsTheLibrarysOwn) {
  const double u = 0.375;  // exactly representable, inside every function's domain
  EXPECT_EQ(apply("sin", u), std::sin(u));
  EXPECT_EQ(apply("cos", u), std::cos(u));
  EXPECT_EQ(apply("tan", u), std::tan(u));
  EXPECT_EQ(apply("asin", u), std::asin(u));
  EXPECT_EQ(apply("acos", u), std::acos(u));
  EXPECT_EQ(apply("atan", u), std::atan(u));
  EXPECT_EQ(apply("sinh", u), std::sinh(u));
  EXPECT_EQ(apply("cosh", u), std::cosh(u));
  EXPECT_EQ(apply("tanh", u), std::tanh(u));
  EXPECT_EQ(apply("exp", u), std::exp(u));
  EXPECT_EQ(apply("log", u), std::log(u));
  EXPECT_EQ(apply("log10", u), std::log10(u));
  EXPECT_EQ(apply("sqrt", u), std::sqrt(u));
  EXPECT_EQ(apply("abs", -u), u);
  EXPECT_EQ(apply("sign", -u), -1.0);
  EXPECT_EQ(apply("sign", 0.0), 0.0);
  EXPECT_EQ(apply("square", -u), u * u);
  EXPECT_EQ(apply("reciprocal", u), 1.0 / u);
}

TEST(BlockMathFunction, AppliesToEveryElementOfAVector) {
  auto sim = simulate(diagram_text(
      {"u: {type: constant, value: [-1, 0, 2]}", "f: {type: math_function, function: square}"},
      {"u.y -> f.u"}, kRk4));
  ASSERT_EQ(sim->signal("f.y").size(), 3);
  EXPECT_EQ(sim->signal("f.y")(0), 1.0);
  EXPECT_EQ(sim->signal("f.y")(1), 0.0);
  EXPECT_EQ(sim->signal("f.y")(2), 4.0);
}

TEST(BlockMathFunction, ATanhInsideThePlantFollowsItsClosedForm) {
  // x' = -tanh(x) from x(0) = 1: sinh(x(t)) = sinh(1) e^-t.
  auto sim = simulate(
      diagram_text({"x: {type: integrator, x0: 1.0}", "f: {type: math_function, function: tanh}",
                    "minus: {type: gain, k: -1}"},
                   {"x.y -> f.u", "f.y -> minus.u", "minus.y -> x.u"}, kRk4));
  sim->advance_to(2.0);
  EXPECT_NEAR(sim->signal("x.y")(0), std::asinh(std::sinh(1.0) * std::exp(-2.0)), 1e-12);
}

TEST(BlockMathFunction, AnUnknownFunctionIsRefusedWithTheChoices) {
  const std::string error = compile_error(
      diagram_text({"u: {type: constant, value: 1}", "f: {type: math_function, function: tanhh}"},
                   {"u.y -> f.u"}, kRk4));
  EXPECT_NE(error.find("function"), std::string::npos) << error;
  EXPECT_NE(error.find("tanh"), std::string::npos) << error;
}

}  // namespace
