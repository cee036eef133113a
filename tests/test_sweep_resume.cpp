// --resume keeps rows only of the same sweep: an OUT.partial of a sweep whose grid values,
// overrides, solver or diagram changed is refused (exit 2, saying what changed and what to do),
// the partial file kept as it was, and a refused --resume leaves no empty OUT.partial behind.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "harness.hpp"
#include "tandem/embed/interruption.hpp"
#include "tandem/embed/sweep.hpp"
#include "tandem/error.hpp"

namespace tandem {
namespace {

namespace fs = std::filesystem;

/// A copy of the mass-spring-damper in the test's folder, for the tests that change it.
std::string copied_diagram() {
  const std::string text = testing::read_file(std::string(TANDEM_SOURCE_DIR) +
                                              "/diagrams/examples/mass_spring_damper.yaml");
  return testing::write_scratch_file("msd.yaml", text);
}

std::string grid_file(const std::string& diagram, const std::string& grid,
                      const std::string& extra = "") {
  return testing::write_scratch_file("grid.yaml",
                                     "diagram: " + diagram + "\ngrid: " + grid + "\n" + extra);
}

/// What a sweep interrupted after its first run leaves: OUT.partial with one finished row.
std::string interrupted_sweep(const std::string& sweep_file, const std::string& out, int shard = 1,
                              int shards = 1) {
  const SweepSpec sweep = load_sweep(sweep_file);
  SweepOptions options;
  options.jobs = 1;
  options.shard = shard;
  options.shards = shards;
  options.on_done = [](const SweepRun&, const SweepResult&, int, int) {
    request_interruption(SIGINT);
  };
  SweepOutcome outcome;
  run_sweep(sweep, options, out, &outcome);
  request_interruption(0);
  EXPECT_EQ(outcome.complete, 1);
  EXPECT_TRUE(fs::exists(out + ".partial"));
  return testing::read_file(out + ".partial");
}

/// The message of the DiagramError that resuming `sweep_file` into `out` throws ("" if none).
std::string resume_error(const std::string& sweep_file, const std::string& out, int shard = 1,
                         int shards = 1) {
  SweepOptions options;
  options.resume = true;
  options.shard = shard;
  options.shards = shards;
  try {
    run_sweep(load_sweep(sweep_file), options, out);
  } catch (const DiagramError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepResume, SameSweepResumesFromItsPartialFile) {
  const std::string sweep = grid_file(copied_diagram(), "{k: [20, 50, 80]}");
  const std::string out = (testing::scratch_folder() / "rows.csv").string();
  const std::string partial = interrupted_sweep(sweep, out);
  EXPECT_EQ(partial.rfind("# tandem resume sweep=", 0), 0u) << partial;
  EXPECT_EQ(resume_error(sweep, out), "");
  const std::string rows = testing::read_file(out);
  EXPECT_EQ(rows.rfind("run,name,seed,status", 0), 0u) << rows;  // plain CSV, no fingerprint
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 4);
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

TEST(SweepResume, RefusesThePartialFileOfASweepWithOtherGridValues) {
  const std::string diagram = copied_diagram();
  const std::string out = (testing::scratch_folder() / "rows.csv").string();
  const std::string partial = interrupted_sweep(grid_file(diagram, "{k: [20, 50, 80]}"), out);
  // The same columns and run names would have matched; the values are not the same.
  const std::string error = resume_error(grid_file(diagram, "{k: [20, 50, 81]}"), out);
  EXPECT_NE(error.find("rows.csv.partial:1:1: error: --resume: these rows are not of this sweep: "
                       "the sweep file"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("changed since they were written"), std::string::npos) << error;
  EXPECT_NE(error.find("remove " + out + ".partial to run the sweep anew, or give another --out"),
            std::string::npos)
      << error;
  EXPECT_EQ(testing::read_file(out + ".partial"), partial);  // kept as it was
  EXPECT_FALSE(fs::exists(out));
}

TEST(SweepResume, RefusesThePartialFileOfASweepWithAnotherSolver) {
  const std::string diagram = copied_diagram();
  const std::string out = (testing::scratch_folder() / "rows.csv").string();
  const std::string partial = interrupted_sweep(grid_file(diagram, "{k: [20, 50, 80]}"), out);
  const std::string error =
      resume_error(grid_file(diagram, "{k: [20, 50, 80]}", "solver: {method: ode4}\n"), out);
  EXPECT_NE(error.find("the sweep file"), std::string::npos) << error;
  EXPECT_EQ(testing::read_file(out + ".partial"), partial);
}

TEST(SweepResume, RefusesThePartialFileWhenTheDiagramChanged) {
  const std::string diagram = copied_diagram();
  const std::string sweep = grid_file(diagram, "{k: [20, 50, 80]}");
  const std::string out = (testing::scratch_folder() / "rows.csv").string();
  const std::string partial = interrupted_sweep(sweep, out);
  std::ofstream(diagram, std::ios::app) << "# a changed line\n";
  const std::string error = resume_error(sweep, out);
  EXPECT_NE(error.find("these rows are not of this sweep: the diagram changed since they were "
                       "written (one of "),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("msd.yaml"), std::string::npos) << error;
  EXPECT_EQ(testing::read_file(out + ".partial"), partial);
}

TEST(SweepResume, RefusesThePartialFileWhenTheDiagramItExtendsChanged) {
  const std::string base = copied_diagram();
  const std::string variant =
      testing::write_scratch_file("variant.yaml", "extends: msd.yaml\nduration: 2\n");
  const std::string sweep = grid_file(variant, "{k: [20, 50, 80]}");
  const std::string out = (testing::scratch_folder() / "rows.csv").string();
  const std::string partial = interrupted_sweep(sweep, out);
  std::ofstream(base, std::ios::app) << "# a changed line in the extended diagram\n";
  const std::string error = resume_error(sweep, out);
  EXPECT_NE(error.find("the diagram changed since they were written"), std::string::npos) << error;
  EXPECT_EQ(testing::read_file(out + ".partial"), partial);
  // The variant's own text counts too, although it has no block of its own.
  const std::string again = interrupted_sweep(sweep, out);
  std::ofstream(variant, std::ios::app) << "# a changed line in the variant\n";
  EXPECT_NE(resume_error(sweep, out).find("the diagram changed"), std::string::npos);
  EXPECT_EQ(testing::read_file(out + ".partial"), again);
}

TEST(SweepResume, AShardResumesFromItsPartialFileAndRefusesAnotherSweeps) {
  const std::string diagram = copied_diagram();
  const std::string sweep = grid_file(diagram, "{k: [20, 30, 40, 50, 60, 70]}");
  const std::string out = (testing::scratch_folder() / "shard.csv").string();
  const std::string partial = interrupted_sweep(sweep, out, 2, 3);
  // The fingerprint, then the shard's table: its `# tandem sweep` line and header.
  EXPECT_NE(partial.find("\n# tandem sweep "), std::string::npos) << partial;
  grid_file(diagram, "{k: [20, 30, 40, 50, 60, 71]}");
  EXPECT_NE(resume_error(sweep, out, 2, 3).find("the sweep file"), std::string::npos);
  EXPECT_EQ(testing::read_file(out + ".partial"), partial);
  grid_file(diagram, "{k: [20, 30, 40, 50, 60, 70]}");
  EXPECT_EQ(resume_error(sweep, out, 2, 3), "");
  const std::string rows = testing::read_file(out);
  EXPECT_EQ(rows.rfind("# tandem sweep ", 0), 0u) << rows;
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 4);  // shard line, header, 2 rows
}

TEST(SweepResume, RefusesAPartialFileWithoutFingerprint) {
  const std::string sweep = grid_file(copied_diagram(), "{k: [20, 50, 80]}");
  const std::string out = (testing::scratch_folder() / "rows.csv").string();
  const std::string partial = interrupted_sweep(sweep, out);
  const std::string without = partial.substr(partial.find('\n') + 1);
  std::ofstream(out + ".partial", std::ios::binary) << without;
  const std::string error = resume_error(sweep, out);
  EXPECT_NE(error.find("does not start with the fingerprint line"), std::string::npos) << error;
  EXPECT_EQ(testing::read_file(out + ".partial"), without);
}

TEST(SweepResume, RefusedResumeOfACompleteTableLeavesNoPartialFile) {
  const std::string diagram = copied_diagram();
  const std::string out = (testing::scratch_folder() / "rows.csv").string();
  const std::string first = grid_file(diagram, "{k: [20, 50, 80]}");
  run_sweep(load_sweep(first), SweepOptions{}, out);
  const std::string table = testing::read_file(out);
  // Another sweep file, written after the table: it may have changed anything.
  const std::string other = grid_file(diagram, "{k: [20, 50, 81]}");
  fs::last_write_time(other, fs::last_write_time(out) + std::chrono::seconds(2));
  std::string error = resume_error(other, out);
  EXPECT_NE(error.find("rows.csv:1:1: error: --resume: these rows may not be of this sweep: " +
                       other + " changed after they were written"),
            std::string::npos)
      << error;
  EXPECT_FALSE(fs::exists(out + ".partial"));
  EXPECT_EQ(testing::read_file(out), table);
  // Older than the table (a copy, a checkout): the rows' values still tell the sweeps apart.
  fs::last_write_time(other, fs::last_write_time(out) - std::chrono::seconds(2));
  error = resume_error(other, out);
  EXPECT_NE(error.find("rows.csv:4:1: error: --resume: run 2 'k=80' is not a run of this sweep"),
            std::string::npos)
      << error;
  EXPECT_FALSE(fs::exists(out + ".partial"));
  EXPECT_EQ(testing::read_file(out), table);
}

TEST(SweepResume, CommandLineRefusalExitsWithTwoAndWritesNothing) {
  const std::string diagram = copied_diagram();
  const std::string out = (testing::scratch_folder() / "rows.csv").string();
  const std::string partial = interrupted_sweep(grid_file(diagram, "{k: [20, 50, 80]}"), out);
  grid_file(diagram, "{k: [20, 50, 80]}", "solver: {method: ode4}\n");
  const testing::CommandResult r = testing::run_tandem("sweep grid.yaml --out rows.csv --resume");
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--resume: these rows are not of this sweep: the sweep file"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(testing::read_file(out + ".partial"), partial);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace tandem
