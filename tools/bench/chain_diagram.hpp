#pragma once
/// A generated test diagram of any size, written as a user writes one (one `name: {...}` line
/// per block, one `"a.y -> b.u"` line per wire): a step source and then `stages` stages of a
/// gain and a sum, 1 + 2 stages blocks in all. Used by the scaling benchmark
/// (tools/bench/scale_bench.cpp) and by a test that runs a large chain to its analytic value.
///
/// Stage i computes g_i = k y_{i-1} (gain, `k: $k`, a diagram parameter) and
/// y_i = g_i + u (sum, `signs: "++"`), with y_0 = u the source (1 from t = 0), so that the last
/// sum's output is y_n = u (k^(n+1) - 1) / (k - 1): every block of the chain changes it.

#include <cstdio>
#include <string>

namespace tandem::bench {

/// The last block of a chain of `stages` stages (`s<stages>`, or the source when 0).
inline std::string chain_last_block(int stages) {
  return stages == 0 ? "source" : "s" + std::to_string(stages);
}

/// The YAML text of a chain of `stages` stages with gain `k` (written with %.17g, so that it
/// reads back as the same double), at 1 kHz for `duration` s, logging the last sum to
/// chain.csv.
inline std::string chain_diagram_yaml(int stages, double k, double duration = 1.0) {
  char k_text[32], duration_text[32];
  std::snprintf(k_text, sizeof k_text, "%.17g", k);
  std::snprintf(duration_text, sizeof duration_text, "%.17g", duration);
  std::string text;
  text.reserve(static_cast<std::size_t>(stages) * 96 + 512);
  text += "# A generated chain of " + std::to_string(stages) +
          " gain/sum stages (tools/bench/chain_diagram.hpp)\n";
  text += "name: chain_" + std::to_string(stages) + "\n";
  text += "rate: 1000\n";
  text += std::string("duration: ") + duration_text + "\n";
  text += "solver: {method: arkode-erk, order: 4}\n";
  text += std::string("parameters: {k: ") + k_text + "}\n";
  text += "blocks:\n";
  text += "  source: {type: step, time: 0.0, after: 1.0}\n";
  for (int i = 1; i <= stages; ++i) {
    const std::string n = std::to_string(i);
    text += "  g" + n + ": {type: gain, k: $k}\n";
    text += "  s" + n + ": {type: sum, signs: \"++\"}\n";
  }
  text += "wires:\n";
  for (int i = 1; i <= stages; ++i) {
    const std::string n = std::to_string(i);
    const std::string previous = i == 1 ? "source" : "s" + std::to_string(i - 1);
    text += "  - " + previous + ".y -> g" + n + ".u\n";
    text += "  - g" + n + ".y -> s" + n + ".u1\n";
    text += "  - source.y -> s" + n + ".u2\n";
  }
  text += "log: {file: chain.csv, signals: [" + chain_last_block(stages) + ".y]}\n";
  return text;
}

}  // namespace tandem::bench
