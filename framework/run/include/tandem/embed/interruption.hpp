#pragma once
/// Clean interruption of runs and sweeps by SIGINT and SIGTERM: the first signal asks every
/// simulator to stop at the end of its current step (so logs keep only whole rows and the
/// summary is written, marked interrupted); a second one ends the process at once, with exit
/// code 128 + signal and no row torn (logs are written in whole rows into files that only take
/// their names when complete: durable_file.hpp). In a phase that writes nothing and polls
/// nothing (loading, compiling: InterruptionPhase), the first signal ends the process at once.

namespace tandem {

/// Installs the handlers of SIGINT and SIGTERM (once; the command line does).
void install_interruption_handlers();
/// The signal that asked to stop (SIGINT or SIGTERM), or 0. Lock-free, cheap to read every step.
int interruption_signal();
/// Asks to stop as a signal would (for tests and embedders); 0 clears it.
void request_interruption(int signal);
/// 130 for SIGINT, 143 for SIGTERM: the shell's code of a process ended by that signal.
int interruption_exit_code(int signal);

/// What the first SIGINT/SIGTERM does while this lives (scopes nest; the innermost counts).
/// With a phase (a string literal naming it and what became of the outputs, say "loading and
/// compiling the diagram; nothing was written"), the work under way writes nothing and
/// nothing polls interruption_signal(): the handler prints `tandem: interrupted by SIGTERM
/// while PHASE` and ends the process with 128 + signal at once (within microseconds, however
/// long loading a diagram takes). A signal that came before an immediate phase began ends the
/// process at its start. With nullptr, the signal only asks (the work under way polls and
/// stops cleanly: a run, a sweep).
/// Only the handlers of install_interruption_handlers() read it: an embedder that installs
/// none is never ended by it.
class InterruptionPhase {
 public:
  explicit InterruptionPhase(const char* immediate_phase);
  /// Puts back the phase that was before.
  ~InterruptionPhase();
  /// This scope's phase becomes `immediate_phase` from now on, as if constructed with it
  /// (once a run's outputs are complete, freeing its memory need not be waited for).
  void become(const char* immediate_phase);
  InterruptionPhase(const InterruptionPhase&) = delete;
  InterruptionPhase& operator=(const InterruptionPhase&) = delete;

 private:
  const char* previous_;
};

}  // namespace tandem
