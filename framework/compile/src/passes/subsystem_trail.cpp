#include "subsystem_trail.hpp"

#include <vector>

namespace tandem::passes {

std::string subsystem_step(const std::string& instance, const SourceLocation& where) {
  return "in subsystem '" + instance + "' included at " + where.str();
}

DiagramError within_subsystem(const DiagramError& error, const std::string& trail) {
  if (trail.empty()) return error;
  // The marker the trail starts with (error.cpp's de-duplication looks for it too).
  const std::string marker = " (in subsystem '";
  std::vector<DiagramError> placed;
  for (const auto& one : error.errors()) {
    std::string message = one.message();
    const auto at = message.rfind(marker);
    if (at != std::string::npos && message.back() == ')')
      message.insert(at + 2, trail + ", ");  // the outer steps go first
    else
      message += " (" + trail + ")";
    placed.emplace_back(one.where(), message);
  }
  return DiagramError(placed);
}

}  // namespace tandem::passes
