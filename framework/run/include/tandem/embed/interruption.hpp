#pragma once
/// Clean interruption of runs and sweeps by SIGINT and SIGTERM: the first signal asks every
/// simulator to stop at the end of its current step (so logs keep only whole rows and the
/// summary is written, marked interrupted); a second one ends the process at once, with exit
/// code 128 + signal and no row torn (logs are written in whole rows into files that only take
/// their names when complete: durable_file.hpp).

namespace tandem {

/// Installs the handlers of SIGINT and SIGTERM (once; the command line does).
void install_interruption_handlers();
/// The signal that asked to stop (SIGINT or SIGTERM), or 0. Lock-free, cheap to read every step.
int interruption_signal();
/// Asks to stop as a signal would (for tests and embedders); 0 clears it.
void request_interruption(int signal);
/// 130 for SIGINT, 143 for SIGTERM: the shell's code of a process ended by that signal.
int interruption_exit_code(int signal);

}  // namespace tandem
