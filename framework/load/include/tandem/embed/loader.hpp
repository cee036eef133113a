#pragma once
/// The loader: YAML text (or a value tree built in code) to DiagramSpec, and `--set` overrides.
/// Every error is a DiagramError with the file, line and column of the offending text.

#include <string>

#include "tandem/embed/diagram_spec.hpp"

namespace tandem {

class PhaseClock;

/// Loads and checks the structure of a diagram file. `clock`, if given, gets a lap for each
/// phase (reading, the YAML checks and parse, the sections); diagrams it includes are untimed.
DiagramSpec load_diagram_file(const std::string& path, PhaseClock* clock = nullptr);
/// Loads a diagram from text; `file_name` is used in error locations.
DiagramSpec load_diagram_text(const std::string& text, const std::string& file_name);

/// The diagram that `root` (a map of the sections a diagram file has) describes, read and
/// checked as a file is; values without a location of their own are placed at `file`, which
/// also names the diagram in messages. Relative `file:`, `extends:` and plugin paths are taken
/// from `folder` ("" for the working directory).
DiagramSpec read_diagram(const Value& root, const std::string& file,
                         const std::string& folder = "");

/// Sets the settings a `solver:` map gives (method, rtol, atol, order, substeps, max_steps) on
/// `solver`, checked against solver_declaration() (an order the method has, bounds); the
/// others keep their values. Errors are DiagramErrors at the values (at `file` for a value
/// without a place of its own).
void apply_solver_settings(SolverSpec& solver, const Value& settings, const std::string& file);

/// YAML text as a value tree (the first document), checked as a diagram file is (size, depth,
/// aliases, duplicate keys); `file_name` is used in locations.
Value load_value_text(const std::string& text, const std::string& file_name);

/// Applies one `NAME=VALUE` override: a diagram parameter (`k=60`) or a block parameter
/// (`spring.k=60`). VALUE is parsed as YAML. Throws DiagramError (located at `where`) if the
/// name does not exist.
void apply_override(DiagramSpec& spec, const std::string& assignment);
/// The same with the value given: `name` is `k`, `spring.k`, `role.dpra.hysteresis`. Errors
/// are located at the value's location (or at "--set NAME" if it has none).
void apply_override(DiagramSpec& spec, const std::string& name, const Value& value);
/// VALUE of a `--set ASSIGNMENT` read as YAML, located at the override ("--set ASSIGNMENT").
Value parse_override_value(const std::string& text, const std::string& assignment);

/// The entries of a `metrics:` section written in `file` (a diagram's or a sweep file's).
/// Throws DiagramError with every bad entry.
std::vector<MetricSpec> read_metrics_section(const Value& node, const std::string& file);

}  // namespace tandem
