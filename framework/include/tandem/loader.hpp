#pragma once
/// The loader: YAML text to DiagramSpec, and `--set` overrides. Every error is a DiagramError
/// with the file, line and column of the offending text.

#include <string>

#include "tandem/diagram_spec.hpp"

namespace tandem {

class PhaseClock;

/// Loads and checks the structure of a diagram file. `clock`, if given, gets a lap for each
/// phase (reading, the YAML checks and parse, the sections); diagrams it includes are untimed.
DiagramSpec load_diagram_file(const std::string& path, PhaseClock* clock = nullptr);
/// Loads a diagram from text; `file_name` is used in error locations.
DiagramSpec load_diagram_text(const std::string& text, const std::string& file_name);

/// Applies one `NAME=VALUE` override: a diagram parameter (`k=60`) or a block parameter
/// (`spring.k=60`). VALUE is parsed as YAML. Throws DiagramError (located at `where`) if the
/// name does not exist.
void apply_override(DiagramSpec& spec, const std::string& assignment);

/// The entries of a `metrics:` section written in `file` (a diagram's or a sweep file's).
/// Throws DiagramError with every bad entry.
std::vector<MetricSpec> read_metrics_section(const YAML::Node& node, const std::string& file);

}  // namespace tandem
