#pragma once
/// Test helpers: a diagram from YAML text, compiled and ready to step.

#include <memory>
#include <string>

#include "tandem/simulator.hpp"

namespace tandem::testing {

/// Loads `yaml` (as file "test.yaml"), compiles it and returns an initialized simulator that
/// writes no log file.
std::unique_ptr<Simulator> simulate(const std::string& yaml);

/// The DiagramError message (with location) that compiling `yaml` throws, or "" if none.
std::string compile_error(const std::string& yaml);

}  // namespace tandem::testing
