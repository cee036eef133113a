#pragma once
/// The path of subsystems that leads to a place inside one, as messages give it:
/// `(in subsystem 'drive' included at user.yaml:3:3, in subsystem 'drive.m' included at
/// drive.yaml:2:3)`, outermost first. A message located in a subsystem's file says so, since the
/// same file may be included many times. Internal to the compiler.

#include <string>

#include "tandem/error.hpp"

namespace tandem::passes {

/// One step of a trail: "in subsystem 'INSTANCE' included at WHERE".
std::string subsystem_step(const std::string& instance, const SourceLocation& where);

/// `error` with `trail` (steps joined by ", ", outermost first) put before the trail each of its
/// errors already has, or appended in parentheses to one that has none; `error` itself if
/// `trail` is empty.
DiagramError within_subsystem(const DiagramError& error, const std::string& trail);

}  // namespace tandem::passes
