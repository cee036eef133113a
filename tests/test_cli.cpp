// The `tandem` command line as a user runs it: exit codes, messages on stderr, outputs.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness.hpp"

namespace {

namespace fs = std::filesystem;

using Result = tandem::testing::CommandResult;

Result tandem(const std::string& arguments) { return tandem::testing::run_tandem(arguments); }

const std::string kExample =
    std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/mass_spring_damper.yaml";

TEST(Cli, RunPrintsSummaryWritesLogAndJson) {
  const Result r = tandem("run " + kExample + " --duration 2 --log cli.csv --summary cli.json");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2000 steps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("real-time factor"), std::string::npos) << r.out;
  const std::string csv = tandem::testing::read_file(tandem::testing::scratch_folder() / "cli.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x.y,v.y");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2002);
  const std::string json =
      tandem::testing::read_file(tandem::testing::scratch_folder() / "cli.json");
  EXPECT_NE(json.find("\"steps\": 2000"), std::string::npos) << json;
  EXPECT_NE(json.find("\"realtime_factor\": "), std::string::npos) << json;
}

TEST(Cli, SetOverridesADiagramParameter) {
  const Result soft = tandem("run " + kExample + " --duration 3 --no-log --summary soft.json");
  const Result stiff =
      tandem("run " + kExample + " --duration 3 --no-log --set k=500 --summary stiff.json");
  EXPECT_EQ(soft.code, 0);
  EXPECT_EQ(stiff.code, 0);
  auto final_values = [](const std::string& json) { return json.substr(json.find("\"final\"")); };
  const std::string soft_final =
      final_values(tandem::testing::read_file(tandem::testing::scratch_folder() / "soft.json"));
  const std::string stiff_final =
      final_values(tandem::testing::read_file(tandem::testing::scratch_folder() / "stiff.json"));
  EXPECT_NE(soft_final.find("x.y"), std::string::npos) << soft_final;
  EXPECT_NE(soft_final, stiff_final);
}

TEST(Cli, BadDiagramExitsWithTwoAndALocatedMessage) {
  const std::string path = tandem::testing::write_scratch_file("bad_port.yaml", R"Y(blocks:
  src: {type: constant, value: 1}
  g: {type: gain, k: 2}
wires:
  - src.y -> g.in
)Y");
  const Result r = tandem("check " + path);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, path +
                       ":5:5: error: block 'g' (gain) has no input port 'in' (did you mean "
                       "'u'?); its inputs are: u\n");
}

TEST(Cli, BadSetValueIsReportedAtTheSetEvenInsideASubsystem) {
  const std::string figure8 = std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_wpra.yaml";
  const Result r = tandem("check " + figure8 + " --set role.wpra.tau_plu=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("--set role.wpra.tau_plu=1: error: block 'role.wpra' (role_weighted) has "
                        "no parameter 'tau_plu' (did you mean 'tau_plus'?)",
                        0),
            0u)
      << r.err;
}

TEST(Cli, RealtimeRunIsPacedToTheWallClockAndReportsItsPacing) {
  const Result r =
      tandem("run " + kExample + " --duration 0.2 --no-log --realtime --summary rt.json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("real time: 200 steps"), std::string::npos) << r.out;
  const std::string json =
      tandem::testing::read_file(tandem::testing::scratch_folder() / "rt.json");
  EXPECT_EQ(nlohmann::json::parse(json)["pacing"]["steps"], 200) << json;
  // A paced run cannot end before its simulated time has passed on the wall clock.
  const auto at = json.find("\"wall_time\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GE(std::stod(json.substr(at + 13)), 0.199) << json;
}

TEST(Cli, RealtimeRunReportsWakeUpPercentilesAndTheOverrunPolicy) {
  const Result r = tandem("run " + kExample +
                          " --duration 0.2 --no-log --realtime --overrun skip --summary rt2.json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("real time: wake-up latency p50 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("overrun policy skip"), std::string::npos) << r.out;
  const auto pacing = nlohmann::json::parse(
      tandem::testing::read_file(tandem::testing::scratch_folder() / "rt2.json"))["pacing"];
  EXPECT_EQ(pacing["overrun_policy"], "skip");
  // With skip every step sleeps: an overrun to the next period boundary.
  EXPECT_EQ(pacing["wakeups"], 200) << pacing;
  EXPECT_LE(pacing["wake_p50"].get<double>(), pacing["wake_p99"].get<double>());
  EXPECT_LE(pacing["wake_p999"].get<double>(), pacing["max_wake_jitter"].get<double>());
  EXPECT_EQ(tandem("run " + kExample + " --realtime --overrun later").code, 2);
}

TEST(Cli, RtPrioritySaysWhatWasGrantedOrRefused) {
  const Result r = tandem("run " + kExample +
                          " --duration 0.05 --no-log --realtime --rt-priority 10 --summary s.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto scheduling = nlohmann::json::parse(
      tandem::testing::read_file(tandem::testing::scratch_folder() / "s.json"))["scheduling"];
  EXPECT_EQ(scheduling["priority"], 10);
  // Root in a container may or may not be allowed SCHED_FIFO: either is said plainly.
  if (scheduling["priority_granted"].get<bool>()) {
    EXPECT_NE(r.out.find("real-time scheduling: SCHED_FIFO priority 10 granted"), std::string::npos)
        << r.out;
  } else {
    EXPECT_NE(r.err.find("SCHED_FIFO priority 10 refused: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("going on without it"), std::string::npos) << r.err;
    EXPECT_EQ(tandem("run " + kExample + " --duration 0.05 --rt-priority 10 --rt-require").code, 1);
  }
  EXPECT_EQ(tandem("run " + kExample + " --rt-priority 100").code, 2);  // outside 1..99
  EXPECT_EQ(tandem("run " + kExample + " --rt-require").code, 2);       // needs --rt-priority
}

TEST(Cli, ScopeServesWhileTheRunGoesAndReportsWhatItSent) {
  // No page opens: the run ends at once, with every sample drained and none dropped.
  const Result r = tandem("run " + kExample +
                          " --duration 3 --no-log --scope 0 --scope-signals x.y,v.y[0] "
                          "--scope-window 2 --summary scope.json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("scope: http://127.0.0.1:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("scope: 3001 samples"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 dropped"), std::string::npos) << r.out;
  const auto summary = nlohmann::json::parse(
      tandem::testing::read_file(tandem::testing::scratch_folder() / "scope.json"));
  EXPECT_EQ(summary["scope"]["samples"], 3001) << summary.dump();
  EXPECT_EQ(summary["scope"]["pages"], 0) << summary.dump();
}

TEST(Cli, BadScopeArgumentsExitWithTwo) {
  const Result unknown = tandem("run " + kExample + " --scope 0 --scope-signals x.y,nope.y");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("--scope-signals: error:"), std::string::npos) << unknown.err;
  const Result element = tandem("run " + kExample + " --scope 0 --scope-signals x.y[1]");
  EXPECT_EQ(element.code, 2);
  EXPECT_NE(element.err.find("has 1 element"), std::string::npos) << element.err;
  EXPECT_EQ(tandem("run " + kExample + " --scope-signals x.y").code, 2);  // needs --scope
  EXPECT_EQ(tandem("run " + kExample + " --scope 0 --scope-window 0").code, 2);
  EXPECT_EQ(tandem("run " + kExample + " --scope 70000").code, 2);
}

TEST(Cli, MissingFileExitsWithTwo) {
  const Result r = tandem("run does_not_exist.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("does_not_exist.yaml: error: cannot open diagram file"), std::string::npos)
      << r.err;
}

TEST(Cli, BadArgumentsExitWithTwo) {
  EXPECT_EQ(tandem("run").code, 2);
  EXPECT_EQ(tandem("fly " + kExample).code, 2);
  EXPECT_EQ(tandem("run " + kExample + " --duration -1").code, 2);
  EXPECT_EQ(tandem("run " + kExample + " --set nonsense").code, 2);
}

TEST(Cli, FailureWhileRunningExitsWithOne) {
  const std::string path = tandem::testing::write_scratch_file("blowup.yaml", R"Y(duration: 1
blocks:
  clock: {type: clock}
  e: {type: expression, expr: "sqrt(0.25 - u1)"}
wires:
  - clock.y -> e.u1
log: {file: blowup.csv, signals: [e.y]}
)Y");
  const Result r = tandem("run " + path);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(path + ": error: non-finite signal e.y"), std::string::npos) << r.err;
  // The rows before the failure (t = 0 .. 0.25 s) are in the log.
  const std::string csv =
      tandem::testing::read_file(tandem::testing::scratch_folder() / "blowup.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 252);
}

TEST(Cli, CheckPrintsTheExecutionOrderAndRates) {
  const Result r = tandem("check " + kExample);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("7 blocks, 2 continuous states"), std::string::npos) << r.out;
  // The integrators have no feed-through, so they come before the gains that read them.
  EXPECT_LT(r.out.find(" x "), r.out.find(" spring "));
  EXPECT_LT(r.out.find(" spring "), r.out.find(" accel "));
  EXPECT_LT(r.out.find(" accel "), r.out.find(" inv_m "));
  EXPECT_NE(r.out.find("discrete 0.001 s"), std::string::npos) << r.out;
}

/// A diagram with formulas: of diagram parameters, of block parameters, in a vector, passed to
/// a subsystem instance, and a block parameter left at its default.
void write_formula_diagram() {
  tandem::testing::write_scratch_file(
      "formula_inner.yaml",
      "parameters:\n  gain: 1\ninputs: {u: g.u}\noutputs: {y: g.y}\n"
      "blocks:\n  g: {type: gain, k: 2*$gain}\n");
  tandem::testing::write_scratch_file(
      "formula.yaml",
      "name: formula\nparameters:\n  stiffness: 100\n  wn: sqrt($stiffness/4)\n  mode: fast\n"
      "blocks:\n  step: {type: step, after: 2}\n  plant: {type: gain, k: 4*$stiffness}\n"
      "  mix: {type: constant, value: [1, $wn]}\n"
      "  inner: {type: subsystem, file: formula_inner.yaml, gain: $wn}\n"
      "wires:\n  - step.y -> plant.u\n  - plant.y -> inner.u\n");
}

TEST(Cli, CheckParametersListsEveryValueEvaluatedWithItsFormula) {
  write_formula_diagram();
  const Result r = tandem("check formula.yaml --parameters");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out,
            "formula: 4 blocks, 0 continuous states, 0 discrete states, base step 0.001 s, solver "
            "cvode-bdf\n"
            "diagram parameters:\n"
            "  stiffness = 100\n"
            "  wn = 5  (= sqrt($stiffness/4))\n"
            "  mode = fast\n"
            "  inner.gain = 5  (= $wn)\n"
            "block parameters:\n"
            "  step.after = 2\n"
            "  step.time = 1  (default)\n"
            "  step.before = 0  (default)\n"
            "  plant.k = 400  (= 4*$stiffness)\n"
            "  mix.value = [1, 5]  (= [1, $wn])\n"
            "  inner.g.k = 10  (= 2*$gain)\n");
  // A --set is evaluated into everything that depends on it.
  const Result set = tandem("check formula.yaml --parameters --set stiffness=400");
  EXPECT_EQ(set.code, 0) << set.err;
  EXPECT_NE(set.out.find("  wn = 10  (= sqrt($stiffness/4))\n"), std::string::npos) << set.out;
  EXPECT_NE(set.out.find("  plant.k = 1600  (= 4*$stiffness)\n"), std::string::npos) << set.out;
  EXPECT_NE(set.out.find("  inner.g.k = 20  (= 2*$gain)\n"), std::string::npos) << set.out;
}

TEST(Cli, RunSummaryRecordsTheEvaluatedParametersAndTheirFormulas) {
  write_formula_diagram();
  const Result r =
      tandem("run formula.yaml --duration 0.01 --no-log --set stiffness=400 --summary p.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto summary = nlohmann::json::parse(
      tandem::testing::read_file(tandem::testing::scratch_folder() / "p.json"));
  EXPECT_EQ(summary["diagram_parameters"],
            nlohmann::json::parse(R"j({"stiffness": 400, "wn": 10, "mode": "fast",
                                      "inner.gain": 10})j"))
      << summary.dump();
  EXPECT_EQ(summary["block_parameters"],
            nlohmann::json::parse(R"j({"step.after": 2, "step.time": 1, "step.before": 0,
                                      "plant.k": 1600, "mix.value": [1, 10], "inner.g.k": 20})j"))
      << summary.dump();
  EXPECT_EQ(summary["formulas"],
            nlohmann::json::parse(R"j({"wn": "sqrt($stiffness/4)", "inner.gain": "$wn",
                                      "plant.k": "4*$stiffness", "mix.value": "[1, $wn]",
                                      "inner.g.k": "2*$gain"
})j")) << summary.dump();
}

TEST(Cli, GraphIsValidDotThatGraphvizRenders) {
  const Result r = tandem("graph " + kExample + " -o msd.dot");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string dot = tandem::testing::read_file(tandem::testing::scratch_folder() / "msd.dot");
  EXPECT_NE(dot.find("\"x\":\"out_y\" -> \"spring\":\"in_u\""), std::string::npos) << dot;
  if (std::system("command -v dot >/dev/null 2>&1") != 0) GTEST_SKIP() << "graphviz not installed";
  const std::string command = "dot -Tsvg " +
                              (tandem::testing::scratch_folder() / "msd.dot").string() + " -o " +
                              (tandem::testing::scratch_folder() / "msd.svg").string();
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_NE(tandem::testing::read_file(tandem::testing::scratch_folder() / "msd.svg").find("<svg"),
            std::string::npos);
}

TEST(Cli, BlocksListsEveryTypeWithPortsAndParameters) {
  const Result text = tandem("blocks");
  EXPECT_EQ(text.code, 0);
  for (const char* type : {"constant",
                           "step",
                           "ramp",
                           "sine",
                           "clock",
                           "gain",
                           "sum",
                           "product",
                           "saturation",
                           "dead_zone",
                           "mux",
                           "demux",
                           "selector",
                           "integrator",
                           "state_space",
                           "transfer_function",
                           "low_pass",
                           "unit_delay",
                           "zero_order_hold",
                           "discrete_integrator",
                           "expression"})
    EXPECT_NE(("\n" + text.out).find(std::string("\n") + type + " - "), std::string::npos) << type;
  const Result json = tandem("blocks --json");
  EXPECT_EQ(json.code, 0);
  const auto catalog = nlohmann::json::parse(json.out);
  const auto gain = std::find_if(catalog.begin(), catalog.end(),
                                 [](const auto& entry) { return entry["type"] == "gain"; });
  ASSERT_NE(gain, catalog.end());
  const auto& k = (*gain)["parameters"][0];
  EXPECT_EQ(k["name"], "k");
  EXPECT_EQ(k["type"], "matrix");
  EXPECT_EQ(k["required"], true);
}

}  // namespace
