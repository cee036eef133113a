// The cost of one run of a sweep: the 1,000-run sweep of a 10-tick mass-spring-damper (its
// spring constant on a grid), run as a sweep runs it (SweepModel: loaded once, compiled once,
// each run's blocks built from its values) against the way every run used to be made (load
// the file, apply the overrides, compile, run), in the same benchmark binary. Time is per
// sweep of 1,000 runs: milliseconds per sweep are microseconds per run.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/simulator.hpp"
#include "tandem/embed/sweep.hpp"
#include "tandem/embed/sweep_model.hpp"

namespace {

constexpr int kRuns = 1000;

/// The sweep file (and its 10-tick diagram) in a folder of the benchmark's own.
std::string sweep_file() {
  static const std::string path = [] {
    const auto folder = std::filesystem::temp_directory_path() / "tandem_bench_sweep";
    std::filesystem::create_directories(folder);
    std::ifstream in(std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/mass_spring_damper.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("duration: 10 "), 13, "duration: 0.01");  // 10 ticks
    std::ofstream(folder / "msd.yaml") << text;
    std::string grid = "diagram: msd.yaml\ngrid:\n  k: [";
    for (int i = 0; i < kRuns; ++i) grid += (i ? ", " : "") + std::to_string(40.0 + 0.05 * i);
    std::ofstream(folder / "sweep.yaml") << grid << "]\n";
    return (folder / "sweep.yaml").string();
  }();
  return path;
}

/// Runs as the sweep runs them: one SweepModel for the sweep, then each run.
void BM_SweepRunShared(benchmark::State& state) {
  const tandem::SweepSpec sweep = tandem::load_sweep(sweep_file());
  for (auto _ : state) {
    const tandem::SweepModel model(sweep);
    for (const auto& run : sweep.runs) {
      const tandem::SweepResult result = model.run(run);
      if (!result.ok) state.SkipWithError(result.error.c_str());
    }
  }
  state.SetItemsProcessed(state.iterations() * kRuns);  // runs per second
}
BENCHMARK(BM_SweepRunShared)->Unit(benchmark::kMillisecond);

/// The baseline: each run loads the diagram, applies its overrides and compiles.
void BM_SweepRunRecompiled(benchmark::State& state) {
  const tandem::SweepSpec sweep = tandem::load_sweep(sweep_file());
  for (auto _ : state) {
    for (const auto& run : sweep.runs) {
      tandem::DiagramSpec spec = tandem::load_diagram_file(sweep.diagram);
      for (const auto& [name, value] : run.overrides)
        tandem::apply_override(spec, name + "=" + value);
      tandem::SimulatorOptions options;
      options.write_log = false;
      tandem::Simulator simulator(tandem::compile(spec), options);
      simulator.run();
      benchmark::DoNotOptimize(simulator.report());
    }
  }
  state.SetItemsProcessed(state.iterations() * kRuns);  // runs per second
}
BENCHMARK(BM_SweepRunRecompiled)->Unit(benchmark::kMillisecond);

}  // namespace
