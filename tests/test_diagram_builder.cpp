// The C++ builder: a diagram built in code is the diagram its file says (same checks, same
// messages located at the builder calls, byte-identical logs).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "harness.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/diagram_builder.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/simulator.hpp"

namespace tandem {
namespace {

using testing::read_file;
using testing::scratch_folder;

/// Runs `spec` for `duration` s and returns the bytes of its CSV log.
std::string log_of(DiagramSpec spec, double duration, const std::string& name) {
  spec.duration = duration;
  SimulatorOptions options;
  options.log_file = (scratch_folder() / name).string();
  Simulator simulator(compile(spec), options);
  simulator.run();
  simulator.finish();
  return read_file(options.log_file);
}

/// The mass-spring-damper of diagrams/examples/mass_spring_damper.yaml, written in code.
DiagramBuilder mass_spring_damper() {
  DiagramBuilder b("mass_spring_damper");
  b.rate(1000).duration(10).solver("ode2");
  b.parameter("m", 2.0).parameter("k", 50.0).parameter("c", 1.0);
  b.block("force", "step", {{"time", 1.0}, {"after", 1.0}});
  b.block("accel", "sum", {{"signs", "+--"}});
  b.block("inv_m", "gain", {{"k", "1/$m"}});
  b.block("v", "integrator", {{"x0", 0.0}});
  b.block("x", "integrator", {{"x0", 0.0}});
  b.block("spring", "gain", {{"k", "$k"}});
  b.block("damper", "gain", {{"k", "$c"}});
  b.wire("force.y", "accel.u1").wire("spring.y", "accel.u2").wire("damper.y", "accel.u3");
  b.wire("accel.y", "inv_m.u").wire("inv_m.y", "v.u").wire("v.y", "x.u");
  b.wire("x.y", "spring.u").wire("v.y", "damper.u");
  b.log({"x.y", "v.y"}, "msd.csv");
  return b;
}

TEST(DiagramBuilder, MassSpringDamperLogsTheSameBytesAsItsFile) {
  const std::string from_file =
      log_of(load_diagram_file(std::string(TANDEM_SOURCE_DIR) +
                               "/diagrams/examples/mass_spring_damper.yaml"),
             10.0, "file.csv");
  const std::string built = log_of(mass_spring_damper().build(), 10.0, "built.csv");
  ASSERT_GT(from_file.size(), 10000u);
  EXPECT_EQ(built, from_file);
}

TEST(DiagramBuilder, AMetricIsMeasuredAsInAFile) {
  DiagramBuilder b = mass_spring_damper();
  b.metric("final_x", "x.y", "final");
  SimulatorOptions options;
  options.write_log = false;
  Simulator simulator(compile(b.build()), options);
  simulator.run();
  const Report report = simulator.report();
  // x(10) in closed form: a unit step of force at t = 1 on m = 2, k = 50, c = 1.
  const double m = 2.0, k = 50.0, c = 1.0, tau = 9.0;
  const double wn = std::sqrt(k / m), zeta = c / (2.0 * std::sqrt(k * m));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double expected =
      (1.0 / k) *
      (1.0 - std::exp(-zeta * wn * tau) *
                 (std::cos(wd * tau) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * tau)));
  ASSERT_EQ(report.size(), 1u);
  EXPECT_EQ(report[0].name, "final_x");
  // ode2, as the example file: 1e-6 m of 0.019 m (tools/compare-solvers picked it within 1e-4).
  EXPECT_NEAR(report[0].values.at(0), expected, 1e-6);
}

/// A builder that makes the calls a diagram file's sections say, section by section: how
/// Figure 8 is built in code here without writing its ninety calls out by hand.
DiagramBuilder builder_from(const Value& root, const std::string& folder, const std::string& name,
                            const Value& parameter_values = Value()) {
  DiagramBuilder b(name);
  auto settings_of = [](const Value& map, std::initializer_list<const char*> skip) {
    Settings settings;
    for (const auto& entry : map.entries()) {
      bool skipped = false;
      for (const char* key : skip) skipped = skipped || entry.key.text() == key;
      if (!skipped) settings.emplace_back(entry.key.text(), entry.value);
    }
    return settings;
  };
  for (const auto& entry : root.entries()) {
    const std::string& key = entry.key.text();
    const Value& value = entry.value;
    if (key == "name") continue;  // the builder has its own
    if (key == "rate") b.rate(value.number());
    if (key == "duration") b.duration(value.number());
    if (key == "solver") b.solver(value.find("method")->text(), settings_of(value, {"method"}));
    if (key == "parameters")
      for (const auto& p : value.entries()) {
        // An extension's value replaces the base's, as `extends:` does.
        const Value* given = parameter_values.find(p.key.text());
        b.parameter(p.key.text(), given ? *given : p.value);
      }
    if (key == "blocks")
      for (const auto& block : value.entries()) {
        const std::string& type = block.value.find("type")->text();
        if (type == "subsystem")
          b.subsystem(block.key.text(), folder + "/" + block.value.find("file")->text(),
                      settings_of(block.value, {"type", "file"}));
        else
          b.block(block.key.text(), type, settings_of(block.value, {"type"}));
      }
    if (key == "wires")
      for (const auto& wire : value.elements()) {
        const std::string& text = wire.text();
        const auto arrow = text.find("->");
        auto trim = [](std::string s) {
          s.erase(0, s.find_first_not_of(' '));
          s.erase(s.find_last_not_of(' ') + 1);
          return s;
        };
        b.wire(trim(text.substr(0, arrow)), trim(text.substr(arrow + 2)));
      }
    if (key == "log") {
      std::vector<std::string> signals;
      for (const auto& signal : value.find("signals")->elements()) signals.push_back(signal.text());
      b.log(signals, value.find("file") ? value.find("file")->text() : "");
    }
    if (key == "metrics")
      for (const auto& metric : value.entries())
        b.metric(metric.key.text(), metric.value.find("of")->text(),
                 metric.value.find("kind")->text(), settings_of(metric.value, {"of", "kind"}));
  }
  return b;
}

TEST(DiagramBuilder, Figure8LogsTheSameBytesAsItsFile) {
  const std::string folder = std::string(TANDEM_SOURCE_DIR) + "/diagrams";
  // figure8_wpra.yaml extends figure8.yaml with a condition and a log; the builder makes the
  // base's calls with the extension's parameter values, then sets the extension's log.
  const Value extension =
      load_value_text(read_file(folder + "/figure8_wpra.yaml"), folder + "/figure8_wpra.yaml");
  DiagramBuilder b =
      builder_from(load_value_text(read_file(folder + "/figure8.yaml"), folder + "/figure8.yaml"),
                   folder, "figure8_wpra", *extension.find("parameters"));
  std::vector<std::string> signals;
  for (const auto& signal : extension.find("log")->find("signals")->elements())
    signals.push_back(signal.text());
  b.log(signals, extension.find("log")->find("file")->text());
  const DiagramSpec built = b.build();

  const std::string from_file =
      log_of(load_diagram_file(folder + "/figure8_wpra.yaml"), 4.0, "file.csv");
  const std::string from_builder = log_of(built, 4.0, "built.csv");
  ASSERT_GT(from_file.size(), 100000u);
  EXPECT_EQ(from_builder, from_file);
}

/// The DiagramError message building `b` throws.
std::string error_of(const DiagramBuilder& b) {
  try {
    compile(b.build());
  } catch (const DiagramError& e) {
    return e.what();
  }
  return "";
}

TEST(DiagramBuilder, AnUnknownTypeIsLocatedAtItsBlockCall) {
  DiagramBuilder b("msd");
  b.block("spring", "gian", {{"k", 1.0}});
  EXPECT_EQ(error_of(b),
            "builder 'msd', block 'spring': error: unknown block type 'gian' (did you mean "
            "'gain'?)");
}

TEST(DiagramBuilder, ABadParameterIsLocatedAtItsBlockCall) {
  DiagramBuilder b("msd");
  b.block("lag", "low_pass", {{"cutoff", -1.0}});
  const std::string error = error_of(b);
  EXPECT_NE(error.find("builder 'msd', block 'lag': error: block 'lag', parameter 'cutoff': must "
                       "be > 0"),
            std::string::npos)
      << error;
}

TEST(DiagramBuilder, AnUnknownPortIsLocatedAtItsWireCall) {
  DiagramBuilder b("msd");
  b.block("c", "constant", {{"value", 1.0}}).block("g", "gain", {{"k", 2.0}});
  b.wire("c.out", "g.u");
  const std::string error = error_of(b);
  EXPECT_EQ(error.rfind("builder 'msd', wire 'c.out -> g.u': error: block 'c' (constant) has no "
                        "output port 'out'",
                        0),
            0u)
      << error;
}

TEST(DiagramBuilder, EveryMistakeIsReportedAtOnce) {
  DiagramBuilder b("msd");
  b.block("a", "constant", {{"value", 1.0}}).block("a", "gain");
  b.parameter("2k", 1.0);
  b.wire("a", "b.u");
  const std::string error = error_of(b);
  EXPECT_NE(error.find("builder 'msd', block 'a': error: block 'a' is defined twice"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("builder 'msd', parameter '2k': error: parameter name '2k' is not an "
                       "identifier"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("builder 'msd', wire 'a -> b.u': error: a wire is written"),
            std::string::npos)
      << error;
}

TEST(DiagramBuilder, AnUnknownParameterReferenceIsLocatedAtTheValue) {
  DiagramBuilder b("msd");
  b.parameter("k", 2.0).block("g", "gain", {{"k", "2*$kk"}}).block("c", "constant");
  b.wire("c.y", "g.u");
  const std::string error = error_of(b);
  EXPECT_NE(error.find("builder 'msd', block 'g': error: unknown diagram parameter '$kk' (did you "
                       "mean 'k'?)"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST(DiagramBuilder, ANameGivenTwiceIsAMistakeAsInAFile) {
  DiagramBuilder b("msd");
  b.parameter("k", 1.0).parameter("k", 2.0);
  b.block("g", "gain", {{"k", 1.0}, {"k", 2.0}}).block("c", "constant");
  b.wire("c.y", "g.u");
  const std::string error = error_of(b);
  EXPECT_NE(error.find("builder 'msd', parameter 'k': error: parameter 'k' is given twice"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("builder 'msd', block 'g': error: duplicate key 'k'"), std::string::npos)
      << error;
}

TEST(DiagramBuilder, IntegersOfAnyTypeAreNumbers) {
  const std::size_t width = 3;
  const long seed = 7;
  DiagramBuilder b("ints");
  b.parameter("n", width).parameter("seed", seed).duration(0.01);
  b.block("c", "constant", {{"value", "$n"}}).block("g", "gain", {{"k", "$seed"}});
  b.wire("c.y", "g.u");
  b.metric("out", "g.y", "final");
  SimulatorOptions options;
  options.write_log = false;
  Simulator simulator(compile(b.build()), options);
  simulator.run();
  EXPECT_EQ(simulator.report().at(0).values.at(0), 21.0);
}

}  // namespace
}  // namespace tandem
