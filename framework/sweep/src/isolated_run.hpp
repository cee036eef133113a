#pragma once
/// Runs in a child process of their own (--isolate, internal to the sweep stage): a run that
/// crashes (a plugin's segfault) takes only its process down, and the sweep goes on.

#include <string>

#include "tandem/embed/sweep.hpp"
#include "tandem/embed/sweep_model.hpp"

namespace tandem::sweep_detail {

/// `model`'s run in a forked child process, its result sent back through a pipe. A signal that
/// interrupts the sweep is passed on to it (the row is then `interrupted`); a child that dies
/// or exits without its result is a failed run that says how ("killed by SIGSEGV").
SweepResult run_isolated(const SweepModel& model, const SweepRun& run, const std::string& log);

}  // namespace tandem::sweep_detail
