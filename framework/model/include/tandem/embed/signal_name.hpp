#pragma once
/// How a signal is named, in one place: `block.port` for an output (`role.sharing.robot`
/// through subsystems) and `block.port[i]` for one element of it. Logs' columns, messages, the
/// run summary and the scope all write names this way, and `log:`, `metrics: of:` and
/// `--scope-signals` read them.

#include <string>

namespace tandem {

/// `block.port`.
inline std::string signal_name(const std::string& block, const std::string& port) {
  return block + "." + port;
}

/// `signal[i]`: element `i` of signal `signal`.
inline std::string element_name(const std::string& signal, int i) {
  return signal + "[" + std::to_string(i) + "]";
}

}  // namespace tandem
