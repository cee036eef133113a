#include "tandem/embed/solver_factory.hpp"

#include "arkode_erk_table.hpp"
#include "cvode_solver.hpp"
#include "esdirk_solver.hpp"
#include "fixed_step_solver.hpp"

namespace tandem {

std::unique_ptr<Solver> make_solver(const SolverSpec& solver, ContinuousSystem& system, double* x,
                                    int size, double base_step) {
  if (const ButcherTable* table = find_butcher_table(solver.method))
    return std::make_unique<FixedStepSolver>(*table, solver.substeps, system, x, size, base_step);
  if (solver.method == "arkode-esdirk")
    return std::make_unique<EsdirkSolver>(solver, system, x, size, base_step);
  // ARKODE's explicit tables in tandem's loop: ERKStep's numbers (tests/test_fixed_step_solvers
  // .cpp compares them) at a lower cost, and no restart when held inputs jump.
  if (solver.method == "arkode-erk")
    return std::make_unique<FixedStepSolver>(arkode_erk_table(solver.order), solver.substeps,
                                             system, x, size, base_step);
  return std::make_unique<CvodeSolver>(solver, system, x, size, base_step);
}

}  // namespace tandem
