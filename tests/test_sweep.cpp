// Sweeps: the same rows whatever the job count or sharding, failures recorded, studies
// expanded into subjects x conditions x trials in a balanced Latin square; `tandem sweep`'s logs
// per run, its check of every override before the first run, its progress lines.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "harness.hpp"
#include "sweep_fingerprint.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/sweep.hpp"

namespace tandem {
namespace {

namespace fs = std::filesystem;

const std::string kMsd =
    std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/mass_spring_damper.yaml";

std::string grid_sweep() {
  return testing::write_scratch_file("grid.yaml", "diagram: " + kMsd + R"(
grid: {k: [20, 50, 80], c: [0.5, 2.0]}
)");
}

/// `tandem ARGUMENTS` run in the test's scratch folder: exit code, stdout, stderr.
struct Cli {
  int code = -1;
  std::string out, err;
};

Cli tandem_command(const std::string& arguments) {
  const fs::path dir = testing::scratch_folder();
  const std::string command = "cd " + dir.string() + " && " + TANDEM_BINARY + " " + arguments +
                              " >" + (dir / "out.txt").string() + " 2>" +
                              (dir / "err.txt").string();
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, testing::read_file(dir / "out.txt"),
          testing::read_file(dir / "err.txt")};
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

std::string run(const SweepSpec& sweep, int jobs, int shard, int shards, const std::string& out) {
  SweepOptions options;
  options.jobs = jobs;
  options.shard = shard;
  options.shards = shards;
  const std::string path = (testing::scratch_folder() / out).string();
  run_sweep(sweep, options, path);
  return path;
}

TEST(Sweep, GridExpandsToTheCartesianProductLastAxisFastest) {
  const SweepSpec sweep = load_sweep(grid_sweep());
  ASSERT_EQ(sweep.runs.size(), 6u);
  EXPECT_EQ(sweep.runs[0].overrides,
            (std::vector<std::pair<std::string, std::string>>{{"k", "20"}, {"c", "0.5"}}));
  EXPECT_EQ(sweep.runs[1].overrides[1].second, "2.0");
  EXPECT_EQ(sweep.runs[5].overrides[0].second, "80");
}

TEST(Sweep, SameRowsWhateverTheJobCountOrSharding) {
  const SweepSpec sweep = load_sweep(grid_sweep());
  const std::string one = testing::read_file(run(sweep, 1, 1, 1, "jobs1.csv"));
  const std::string two = testing::read_file(run(sweep, 2, 1, 1, "jobs2.csv"));
  EXPECT_EQ(one, two);
  const std::string a = run(sweep, 2, 1, 2, "shard1.csv");
  const std::string b = run(sweep, 1, 2, 2, "shard2.csv");
  const std::string merged = (testing::scratch_folder() / "merged.csv").string();
  merge_sweep_csv({b, a}, merged);
  EXPECT_EQ(testing::read_file(merged), one);
  // Rows differ with the parameters: the final displacement is F / k after the transient.
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 7);
  EXPECT_NE(one.find("run,name,seed,status,error,simulated_time,k,c\n"), std::string::npos) << one;
}

TEST(Sweep, ResumeKeepsTheWholeRowsOfAPartialFileAndRunsOnlyTheOthers) {
  const SweepSpec sweep = load_sweep(grid_sweep());
  const std::string reference = testing::read_file(run(sweep, 2, 1, 1, "reference.csv"));
  // What a sweep killed after three rows (out of order, the last one cut short) leaves.
  std::istringstream lines(reference);
  std::vector<std::string> row;
  for (std::string line; std::getline(lines, line);) row.push_back(line + "\n");
  const std::string out = (testing::scratch_folder() / "resumed.csv").string();
  {
    std::ofstream partial(out + ".partial", std::ios::binary);
    // OUT.partial starts with the sweep's fingerprint (test_sweep_resume.cpp).
    partial << sweep_detail::sweep_fingerprint(sweep, load_diagram_file(sweep.diagram)).line();
    partial << row[0] << row[3] << row[1] << row[5].substr(0, 7);
  }
  SweepOptions options;
  options.jobs = 2;
  options.resume = true;
  int runs = 0;
  options.on_done = [&](const SweepRun&, const SweepResult&, int, int) { ++runs; };
  SweepOutcome outcome;
  EXPECT_EQ(run_sweep(sweep, options, out, &outcome), 0);
  EXPECT_EQ(outcome.kept, 2);
  EXPECT_EQ(runs, 4);
  EXPECT_EQ(testing::read_file(out), reference);
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

TEST(Sweep, MergeNamesTheMissingRunsAndTheRowsCutShort) {
  const SweepSpec sweep = load_sweep(grid_sweep());
  const std::string a = run(sweep, 1, 1, 3, "m1.csv");
  const std::string b = run(sweep, 1, 2, 3, "m2.csv");
  const std::string c = run(sweep, 1, 3, 3, "m3.csv");
  EXPECT_EQ(testing::read_file(a).rfind("# tandem sweep ", 0), 0u);
  const std::string merged = (testing::scratch_folder() / "m.csv").string();
  fs::remove(merged);
  try {
    merge_sweep_csv({a, c}, merged);
    ADD_FAILURE() << "merged without shard 2";
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find("run 1 is missing (shard 2/3)"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("run 4 is missing (shard 2/3)"), std::string::npos);
  }
  const std::string text = testing::read_file(b);
  const std::string cut = testing::write_scratch_file("cut.csv", text.substr(0, text.size() - 5));
  try {
    merge_sweep_csv({a, cut, c}, merged);
    ADD_FAILURE() << "merged a cut shard";
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.csv:4:1: error: a row cut short"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(merged));
  merge_sweep_csv({c, b, a}, merged);
  EXPECT_EQ(testing::read_file(merged), testing::read_file(run(sweep, 1, 1, 1, "whole.csv")));
}

TEST(Sweep, AFailedRunIsRecordedAndTheSweepGoesOn) {
  const std::string path = testing::write_scratch_file("runs.yaml", "diagram: " + kMsd + R"(
runs:
  - {name: good, set: {k: 60}}
  - {name: typo, set: {kk: 60}}
  - {name: also_good, set: {k: 70}, seed: 9}
)");
  const SweepSpec sweep = load_sweep(path);
  SweepOptions options;
  options.jobs = 2;
  const std::string out = (testing::scratch_folder() / "runs.csv").string();
  EXPECT_EQ(run_sweep(sweep, options, out), 1);
  std::istringstream rows(testing::read_file(out));
  std::string header, good, typo, also_good;
  std::getline(rows, header);
  std::getline(rows, good);
  std::getline(rows, typo);
  std::getline(rows, also_good);
  // No seed_parameter: nothing gets the seeds, the seed column is empty (test_sweep_seed.cpp).
  EXPECT_EQ(good.rfind("0,good,,ok,,10,60", 0), 0u) << good;
  EXPECT_EQ(typo.rfind("1,typo,,failed,", 0), 0u) << typo;
  EXPECT_NE(typo.find("has no parameter 'kk' (did you mean 'k'?)"), std::string::npos) << typo;
  EXPECT_EQ(also_good.rfind("2,also_good,,ok,", 0), 0u) << also_good;
}

TEST(Sweep, StudyIsSubjectsTimesConditionsTimesTrialsInABalancedLatinSquare) {
  const SweepSpec sweep = load_sweep(std::string(TANDEM_SOURCE_DIR) + "/diagrams/study.yaml");
  ASSERT_EQ(sweep.runs.size(), 162u);
  // Six condition sequences for three conditions; each first position equally often.
  std::set<std::string> sequences;
  std::map<std::string, int> first;
  for (int subject = 0; subject < 18; ++subject) {
    std::string sequence;
    for (int position = 0; position < 3; ++position)
      sequence += sweep.runs[subject * 9 + position * 3].labels.at("condition_name") + " ";
    sequences.insert(sequence);
    ++first[sweep.runs[subject * 9].labels.at("condition_name")];
  }
  EXPECT_EQ(sequences.size(), 6u);
  EXPECT_EQ(first["CRA"], 6);
  EXPECT_EQ(first["WPRA"], 6);
  EXPECT_EQ(first["DPRA"], 6);
  // A subject keeps its drawn parameters across conditions and trials; seeds all differ.
  EXPECT_EQ(sweep.runs[0].overrides.back(), sweep.runs[8].overrides.back());
  EXPECT_NE(sweep.runs[0].overrides.back(), sweep.runs[9].overrides.back());
  std::set<std::uint64_t> seeds;
  for (const auto& r : sweep.runs) seeds.insert(r.seed);
  EXPECT_EQ(seeds.size(), 162u);
}

TEST(Sweep, BadSweepFileIsLocated) {
  const std::string path =
      testing::write_scratch_file("bad.yaml", "diagram: " + kMsd + "\ngird: {k: [1]}\n");
  try {
    load_sweep(path);
    FAIL();
  } catch (const DiagramError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ":2:1: error: unknown sweep setting 'gird' (did you mean 'grid'?)");
  }
}

TEST(Sweep, LogDirWritesEachRunsLogNamedByItsLabelAsTandemRunDoes) {
  const std::string path = testing::write_scratch_file("logs.yaml", "diagram: " + kMsd + R"(
runs:
  - {name: soft spring, set: {k: 20}}
  - {name: stiff, set: {k: 80, c: 2.0}}
  - {name: stiff, set: {k: 90}}
)");
  const fs::path dir = testing::scratch_folder();
  fs::remove_all(dir / "logs");
  const Cli one = tandem_command("sweep " + path + " --out one.csv --jobs 1 --log-dir logs/one");
  ASSERT_EQ(one.code, 0) << one.err;
  const Cli two = tandem_command("sweep " + path + " --out two.csv --jobs 2 --log-dir logs/two");
  ASSERT_EQ(two.code, 0) << two.err;
  // One file per run, named by its label made a file name (and unique); the directory is made.
  const std::vector<std::string> names = {"soft_spring.csv", "stiff.csv", "stiff_2.csv"};
  ASSERT_EQ(files_in(dir / "logs/one"), names);
  ASSERT_EQ(files_in(dir / "logs/two"), names);
  const std::vector<std::string> sets = {"--set k=20", "--set k=80 --set c=2.0", "--set k=90"};
  std::set<std::string> logs;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Cli run = tandem_command("run " + kMsd + " " + sets[i] + " --log run.csv");
    ASSERT_EQ(run.code, 0) << run.err;
    const std::string expected = testing::read_file(dir / "run.csv");
    EXPECT_EQ(expected.rfind("t,x.y,v.y\n", 0), 0u);
    EXPECT_EQ(std::count(expected.begin(), expected.end(), '\n'), 10002);
    // Byte for byte what `tandem run` writes, whatever the job count.
    EXPECT_EQ(testing::read_file(dir / "logs/one" / names[i]), expected) << names[i];
    EXPECT_EQ(testing::read_file(dir / "logs/two" / names[i]), expected) << names[i];
    logs.insert(expected);
  }
  EXPECT_EQ(logs.size(), 3u);  // each run's own log
  // Without --log-dir, no run writes the diagram's log (msd.csv).
  fs::remove(dir / "msd.csv");
  EXPECT_EQ(tandem_command("sweep " + path + " --out none.csv").code, 0);
  EXPECT_FALSE(fs::exists(dir / "msd.csv"));
}

TEST(Sweep, LogNamesAreFileNamesOfTheLabelsAndUnique) {
  SweepSpec sweep;
  for (const char* name : {"a/b c", "a_b_c", "A_B_C", "", "x_2", "x", "x", "ok-1.5"}) {
    SweepRun run;
    run.index = static_cast<int>(sweep.runs.size());
    run.name = name;
    sweep.runs.push_back(run);
  }
  EXPECT_EQ(sweep_log_names(sweep), (std::vector<std::string>{"a_b_c", "a_b_c_2", "A_B_C_3", "run3",
                                                              "x_2", "x", "x_3", "ok-1.5"}));
}

TEST(Sweep, MisspeltGridKeyExitsWithTwoBeforeAnyRunReportedOnceAtTheKey) {
  const std::string path = testing::write_scratch_file(
      "typo.yaml", "diagram: " + kMsd + "\ngrid: {c: [0.5, 2.0], kk: [20, 50, 80]}\n");
  const fs::path dir = testing::scratch_folder();
  fs::remove(dir / "typo.csv");
  fs::remove_all(dir / "logs");
  const Cli r = tandem_command("sweep " + path + " --out typo.csv --jobs 2 --log-dir logs");
  EXPECT_EQ(r.code, 2);
  // Once for the six runs, at the key in the sweep file.
  EXPECT_EQ(r.err, path + ":2:23: error: run c=0.5_kk=20: the diagram " + kMsd +
                       " has no parameter 'kk' (did you mean 'k'?)\n");
  // No run started: no row, no log, no progress.
  EXPECT_FALSE(fs::exists(dir / "typo.csv"));
  EXPECT_FALSE(fs::exists(dir / "logs"));
  EXPECT_EQ(r.out.find("run "), std::string::npos) << r.out;
}

TEST(Sweep, BadValueInOneRunOfAListExitsWithTwoNamingThatRun) {
  const std::string path = testing::write_scratch_file("values.yaml", "diagram: " + kMsd + R"(
runs:
  - {name: good, set: {k: 60}}
  - {name: broken, set: {k: abc}}
  - {name: unchanged, set: {c: 2}}
)");
  const fs::path dir = testing::scratch_folder();
  fs::remove(dir / "values.csv");
  const Cli r = tandem_command("sweep " + path + " --out values.csv");
  EXPECT_EQ(r.code, 2);
  // At the value in the sweep file; the compiler's message follows the run's name. The other
  // runs are fine (a run's overrides do not leak into the next one's check).
  EXPECT_EQ(r.err.rfind(path + ":4:29: error: run broken: block 'spring', parameter 'k': ", 0), 0u)
      << r.err;
  EXPECT_NE(r.err.find("'abc'"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "values.csv"));
}

TEST(Sweep, CheckLocatesEveryBadOverrideAtItsEntryAndPassesGoodSweeps) {
  EXPECT_TRUE(check_sweep(load_sweep(grid_sweep()), {}).empty());
  const std::string path = testing::write_scratch_file("checks.yaml", "diagram: " + kMsd + R"(
seed_parameter: sed
runs:
  - {name: a, set: {spring.kk: 3, damper.k: [1, 2]}}
  - {name: b, set: {sprung.k: 3}}
)");
  std::vector<std::string> messages;
  for (const auto& error : check_sweep(load_sweep(path), {})) messages.push_back(error.what());
  ASSERT_EQ(messages.size(), 4u) << ::testing::PrintToString(messages);
  // The seed's parameter, once although every run has a seed: at seed_parameter.
  EXPECT_EQ(messages[0],
            path + ":2:17: error: run a: the diagram " + kMsd + " has no parameter 'sed'");
  // A block parameter that is not declared: at its key.
  EXPECT_EQ(messages[1], path +
                             ":4:21: error: run a: block 'spring' (gain) has no parameter 'kk' "
                             "(did you mean 'k'?)");
  // A value the compiler refuses elsewhere (at a wire of the gain made wider): at the value.
  EXPECT_EQ(messages[2].rfind(path + ":4:45: error: run a: width mismatch", 0), 0u) << messages[2];
  // A block that does not exist: at its key.
  EXPECT_EQ(messages[3], path + ":5:21: error: run b: the diagram " + kMsd +
                             " has no block 'sprung' (did you mean 'spring'?)");
}

TEST(Sweep, ProgressLinesCountTheFailedRuns) {
  testing::write_scratch_file("blow.yaml", testing::kFailsAtLimitDiagram);
  const std::string path = testing::write_scratch_file(
      "blow_sweep.yaml", "diagram: blow.yaml\ngrid: {limit: [1.0, 0.25, 2.0]}\n");
  const Cli r = tandem_command("sweep " + path + " --out blow.csv --jobs 1 --log-dir blow_logs");
  EXPECT_EQ(r.code, 1) << r.err;
  // Not a terminal: a line per run with runs done, failed so far, elapsed and remaining time.
  std::istringstream lines(r.out);
  std::vector<std::string> progress;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("run ", 0) == 0) progress.push_back(line);
  ASSERT_EQ(progress.size(), 3u) << r.out;
  const std::regex clock(" [0-9]+:[0-9][0-9] elapsed, [0-9]+:[0-9][0-9] left  ");
  EXPECT_TRUE(std::regex_search(progress[0], clock)) << progress[0];
  EXPECT_EQ(progress[0].rfind("run 1/3  0 failed  ", 0), 0u) << progress[0];
  EXPECT_NE(progress[0].find(" left  limit=1.0 ok ("), std::string::npos) << progress[0];
  EXPECT_EQ(progress[1].rfind("run 2/3  1 failed  ", 0), 0u) << progress[1];
  EXPECT_NE(progress[1].find(" left  limit=0.25 failed ("), std::string::npos) << progress[1];
  EXPECT_NE(progress[1].find("non-finite signal e.y"), std::string::npos) << progress[1];
  EXPECT_EQ(progress[2].rfind("run 3/3  1 failed  ", 0), 0u) << progress[2];
  EXPECT_NE(progress[2].find(" left  limit=2.0 ok ("), std::string::npos) << progress[2];
  // The failed run's log holds the steps before the failure (t = 0 .. 0.25 s).
  const std::string log =
      testing::read_file(testing::scratch_folder() / "blow_logs/limit_0.25.csv");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 252);
}

}  // namespace
}  // namespace tandem
