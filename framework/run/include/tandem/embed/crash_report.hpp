#pragma once
/// What a crash says: handlers of the fatal signals (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT)
/// that, from a block's code (a plugin's bad pointer), print which block and hook were running
/// and at what simulated time, keep the CSV logs' rows up to the last whole step under a name
/// of their own (`run.crashed.csv`, open_logs.hpp) and say where, then end the process by the
/// same signal with its default action (the exit status stays the signal's: 139 for SIGSEGV
/// in a shell). Everything the handler does is async-signal-safe: write(2) of fixed buffers,
/// atomics, nanosleep, rename(2).

namespace tandem {

/// Installs the handlers (the command line does, once), on an alternate stack so that a stack
/// overflow is reported too.
void install_crash_handlers();

}  // namespace tandem
