#pragma once
// What the tests that compare two ways of running a diagram byte for byte share: the whole
// signal buffer of a run, a diagram on another solver, and the comparison.

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/signal_recorder.hpp"
#include "tandem/embed/simulator.hpp"

namespace tandem {

/// The whole signal buffer at t = 0 and after each of `ticks` major steps of `spec`, run with
/// `options` (without a log; the recorder is this function's).
inline std::vector<double> signal_trajectory(const DiagramSpec& spec, int ticks,
                                             SimulatorOptions options) {
  auto compiled = std::make_shared<const CompiledDiagram>(compile(spec));
  LoggedSignal all;
  all.name = "all";
  all.width = compiled->signal_size;
  SignalRecorder recorder({all}, ticks + 1);
  options.write_log = false;
  options.recorder = &recorder;
  Simulator sim(compiled, options);
  sim.initialize();
  for (int tick = 0; tick < ticks; ++tick) sim.step();
  return recorder.release();
}

/// `spec` with the solver written as YAML ("{method: ode2}").
inline DiagramSpec with_solver(DiagramSpec spec, const std::string& solver) {
  spec.solver = load_diagram_text("blocks: {}\nsolver: " + solver, "solver").solver;
  return spec;
}

/// Whether `a` and `b` hold the same bytes.
inline bool same_bytes(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace tandem
