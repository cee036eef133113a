// Sweeps: the same rows whatever the job count or sharding, failures recorded, studies
// expanded into subjects x conditions x trials in a balanced Latin square.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "harness.hpp"
#include "tandem/sweep.hpp"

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
  EXPECT_EQ(good.rfind("0,good,1,ok,,10,60", 0), 0u) << good;
  EXPECT_EQ(typo.rfind("1,typo,2,failed,", 0), 0u) << typo;
  EXPECT_NE(typo.find("has no parameter 'kk' (did you mean 'k'?)"), std::string::npos) << typo;
  EXPECT_EQ(also_good.rfind("2,also_good,9,ok,", 0), 0u) << also_good;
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

}  // namespace
}  // namespace tandem
