// The sweep table's `seed` column: a run's seed where it reaches the diagram (the sweep names a
// seed_parameter:), empty where nothing in the diagram gets it.

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "harness.hpp"
#include "tandem/embed/sweep.hpp"

namespace tandem {
namespace {

/// The `seed` field of each row of the sweep `text` (its file written in the test's folder).
std::vector<std::string> seeds_of(const std::string& text) {
  testing::write_scratch_file("seeded.yaml", R"Y(duration: 0.01
parameters: {s: 1}
blocks:
  c: {type: constant, value: $s}
log: {signals: [c.y]}
)Y");
  const std::string sweep = testing::write_scratch_file("sweep.yaml", text);
  const std::string out = (testing::scratch_folder() / "rows.csv").string();
  run_sweep(load_sweep(sweep), SweepOptions{}, out);
  std::istringstream lines(testing::read_file(out));
  std::vector<std::string> seeds;
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("run,name,seed,status,", 0), 0u) << line;
  while (std::getline(lines, line)) {
    const std::size_t first = line.find(','), second = line.find(',', first + 1);
    seeds.push_back(line.substr(second + 1, line.find(',', second + 1) - second - 1));
  }
  return seeds;
}

TEST(SweepSeed, ColumnHoldsTheSeedGivenToTheSeedParameter) {
  const std::vector<std::string> seeds = seeds_of(
      "diagram: seeded.yaml\nseed_parameter: s\nruns:\n  - {name: a, seed: 7}\n"
      "  - {name: b, seed: 9}\n");
  EXPECT_EQ(seeds, (std::vector<std::string>{"7", "9"}));
}

TEST(SweepSeed, ColumnIsEmptyWhenNothingInTheDiagramGetsTheSeed) {
  EXPECT_EQ(seeds_of("diagram: seeded.yaml\nruns:\n  - {name: a, seed: 7}\n"
                     "  - {name: b, set: {s: 2}}\n"),
            (std::vector<std::string>{"", ""}));
  EXPECT_EQ(seeds_of("diagram: seeded.yaml\ngrid: {s: [1, 2, 3]}\n"),
            (std::vector<std::string>{"", "", ""}));
}

}  // namespace
}  // namespace tandem
