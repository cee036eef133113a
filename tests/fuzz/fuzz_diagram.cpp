// libFuzzer target: arbitrary bytes as a diagram's text, loaded and compiled, and, when that
// succeeds, a few steps of a run. Bad input is expected and must be refused with a
// tandem::DiagramError (or, while running, a tandem::RuntimeFailure); anything else (another
// exception, a crash, a hang, a leak, a sanitizer report) is a finding. Built by the `fuzz`
// preset (TANDEM_BUILD_FUZZERS, clang only) and run by tools/fuzz.
//
// The text is named "fuzz.yaml", so `extends:` and subsystem `file:` paths are relative to the
// working directory: tools/fuzz runs in a copy of diagrams/, so that the seeds' references
// resolve and nothing of the source tree is touched.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/simulator.hpp"
#include "tandem/error.hpp"

namespace {

/// Drops the `plugins:` of `spec` and of its subsystems: a fuzzed path could name any shared
/// library on the machine, and dlopen() runs its initialisers; that is the user's choice, not a
/// bug of tandem. The plugin loader has its own tests (test_plugins.cpp).
void drop_plugins(tandem::DiagramSpec& spec) {
  spec.plugins.clear();
  for (auto& block : spec.blocks)
    for (auto& inner : block.subsystem) drop_plugins(inner);
}

/// At most this many base steps of a compiled diagram are run: enough to reach every block's
/// initialize(), output(), update() and the solvers, short enough for thousands of inputs a
/// second.
constexpr int kMaxSteps = 50;

/// Whether the diagram talks to the network (the UDP blocks). Such a diagram is compiled, so
/// that its parameters are fuzzed, but not run: a lockstep receiver waits seconds for a peer by
/// design, and a fuzzed address and port would send packets to anyone. The blocks' run-time
/// behaviour has its own tests (test_udp.cpp).
bool uses_network(const tandem::CompiledDiagram& compiled) {
  return std::any_of(compiled.blocks.begin(), compiled.blocks.end(), [](const auto& block) {
    return block.type == "udp_send" || block.type == "udp_receive";
  });
}

void run_briefly(tandem::CompiledDiagram compiled) {
  if (uses_network(compiled)) return;
  // A long run is what the diagram asks for, not a bug: the solvers' work per step is bounded
  // here so that -timeout reports real hangs only.
  auto& solver = compiled.spec.solver;
  solver.max_steps = std::min(solver.max_steps, 1000);
  solver.substeps = std::min(solver.substeps, 100);
  tandem::SimulatorOptions options;
  options.write_log = false;  // never write files
  tandem::Simulator simulator(std::move(compiled), options);
  simulator.initialize();
  const auto steps = std::min<std::int64_t>(simulator.total_ticks(), kMaxSteps);
  for (std::int64_t i = 0; i < steps && !simulator.stopped_early(); ++i) simulator.step();
  (void)simulator.report();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tandem::CompiledDiagram compiled;
  try {
    tandem::DiagramSpec spec = tandem::load_diagram_text(text, "fuzz.yaml");
    drop_plugins(spec);
    compiled = tandem::compile(spec);
  } catch (const tandem::DiagramError&) {
    return 0;  // refused with a located message: what bad input should get
  }
  try {
    run_briefly(std::move(compiled));
  } catch (const tandem::RuntimeFailure&) {
    // a solver failure, a non-finite signal, a block's error: reported, not a crash
  } catch (const tandem::DiagramError&) {
    // e.g. a block parameter only checked when the run starts
  }
  return 0;
}
