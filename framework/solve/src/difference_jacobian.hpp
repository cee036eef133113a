#pragma once
// A dense Jacobian by forward differences, for the implicit solvers (CVODE's BDF, ARKODE's
// ESDIRK). SUNDIALS has its own, but it allocates a vector header on every call and the step
// loop must not allocate; this one works in the work vectors the solver hands over.

#include <nvector/nvector_serial.h>
#include <sundials/sundials_matrix.h>

#include "tandem/embed/solver.hpp"

namespace tandem {

/// Writes d f / d y of `system` at (t, y) into the dense `jacobian`, where fy = f(t, y). The
/// increments are SUNDIALS' own: sqrt(unit roundoff) |y_j|, at least a minimum scaled by the
/// error weights `weights` and the current step `h`. `perturbed` and `f_perturbed` are work
/// vectors of y's length. Returns false if an evaluation failed.
bool difference_jacobian(ContinuousSystem& system, double t, N_Vector y, N_Vector fy,
                         SUNMatrix jacobian, N_Vector weights, double h, N_Vector perturbed,
                         N_Vector f_perturbed);

}  // namespace tandem
