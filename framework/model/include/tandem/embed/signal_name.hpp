#pragma once
/// How a signal is named, in one place: `block.port` for an output (`role.sharing.robot`
/// through subsystems) and `block.port[i]` for one element of it. Logs' columns, messages, the
/// run summary and the scope all write names this way, and `log:`, `metrics: of:` and
/// `--scope-signals` read them. A signal's unit, and an element's, are told here too.

#include <string>
#include <vector>

namespace tandem {

/// `block.port`.
inline std::string signal_name(const std::string& block, const std::string& port) {
  return block + "." + port;
}

/// `signal[i]`: element `i` of signal `signal`.
inline std::string element_name(const std::string& signal, int i) {
  return signal + "[" + std::to_string(i) + "]";
}

/// The unit of element `i` of a signal of width `width` whose port declares `unit` (one unit,
/// or one per element separated by ", ", as PortDeclaration::unit_text): "" if not known.
inline std::string element_unit(const std::string& unit, int i, int width) {
  std::vector<std::string> units;
  for (std::size_t start = 0;;) {
    const std::size_t comma = unit.find(", ", start);
    units.push_back(unit.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 2;
  }
  if (units.size() == 1) return unit;
  const auto index = static_cast<std::size_t>(i);
  return units.size() == static_cast<std::size_t>(width) && index < units.size() ? units[index]
                                                                                 : "";
}

}  // namespace tandem
