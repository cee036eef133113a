#pragma once
/// Makes the solver a diagram's `solver:` section names.

#include <memory>

#include "tandem/embed/diagram_spec.hpp"
#include "tandem/embed/solver.hpp"

namespace tandem {

/// The solver named by `solver.method` (ode1..ode5, arkode-erk, arkode-esdirk, cvode-bdf) with
/// its settings, for `size` states of `system` stored at `x`, stepping `base_step` s a tick.
std::unique_ptr<Solver> make_solver(const SolverSpec& solver, ContinuousSystem& system, double* x,
                                    int size, double base_step);

}  // namespace tandem
