#include "tandem/integrator.hpp"

#include "arkode_erk_table.hpp"
#include "cvode_integrator.hpp"
#include "esdirk_integrator.hpp"
#include "fixed_step_integrator.hpp"

namespace tandem {

std::unique_ptr<Integrator> Integrator::create(const SolverSpec& solver, ContinuousSystem& system,
                                               double* x, int size, double base_step) {
  if (const ButcherTable* table = find_butcher_table(solver.method))
    return std::make_unique<FixedStepIntegrator>(*table, solver.substeps, system, x, size,
                                                 base_step);
  if (solver.method == "arkode-esdirk")
    return std::make_unique<EsdirkIntegrator>(solver, system, x, size, base_step);
  // ARKODE's explicit tables in tandem's loop: ERKStep's numbers (tests/test_fixed_step_solvers
  // .cpp compares them) at a lower cost, and no restart when held inputs jump.
  if (solver.method == "arkode-erk")
    return std::make_unique<FixedStepIntegrator>(arkode_erk_table(solver.order), solver.substeps,
                                                 system, x, size, base_step);
  return std::make_unique<CvodeIntegrator>(solver, system, x, size, base_step);
}

}  // namespace tandem
