#pragma once
/// Test helpers: a diagram from YAML text, compiled and ready to step.

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "tandem/embed/simulator.hpp"

namespace tandem::testing {

/// Loads `yaml` (as file "test.yaml"), compiles it and returns an initialized simulator that
/// writes no log file.
std::unique_ptr<Simulator> simulate(const std::string& yaml);

/// A diagram's text at 1 kHz, 10 s: each entry of `blocks` is one `name: {...}` line and each
/// entry of `wires` one `a.y -> b.u` line; `solver` is the solver section (RK4 by default).
std::string diagram_text(std::initializer_list<std::string> blocks,
                         std::initializer_list<std::string> wires,
                         const std::string& solver = "{method: arkode-erk, order: 4, substeps: 1}");

/// A folder of the running test's own, under the temp directory and named after the suite and
/// the test: ctest runs tests in parallel processes, so no two tests share a file.
std::filesystem::path scratch_folder();

/// Writes `text` to file `name` in scratch_folder() and returns its path.
std::string write_scratch_file(const std::string& name, const std::string& text);

/// The whole content of a file, byte for byte ("" if it cannot be read).
std::string read_file(const std::string& path);

/// A 0.5 s diagram whose expression sqrt(limit - t) turns non-finite at t = `limit` (a
/// diagram parameter, default 1): a run that fails when a sweep sets limit below 0.5.
inline constexpr const char* kFailsAtLimitDiagram = R"Y(duration: 0.5
parameters: {limit: 1.0}
blocks:
  clock: {type: clock}
  lim: {type: constant, value: $limit}
  e: {type: expression, expr: "sqrt(u2 - u1)", inputs: 2}
wires:
  - clock.y -> e.u1
  - lim.y -> e.u2
log: {file: blow.csv, signals: [e.y]}
)Y";

/// What a run of the tandem program printed and its exit code.
struct CommandResult {
  int code = -1;
  std::string out, err;
};

/// Runs `tandem ARGUMENTS` (the built binary) in scratch_folder().
CommandResult run_tandem(const std::string& arguments);

/// Starts `tandem ARGUMENTS` (the built binary, no shell) in scratch_folder(), its stdout to
/// /dev/null and its stderr to the file stderr_path_of_started(); returns its pid, for the
/// caller to signal and wait for.
int start_tandem(const std::vector<std::string>& arguments);
/// Where start_tandem() sends the program's stderr.
std::filesystem::path stderr_path_of_started();

/// The DiagramError message (with location) that compiling `yaml` throws, or "" if none.
std::string compile_error(const std::string& yaml);

}  // namespace tandem::testing
