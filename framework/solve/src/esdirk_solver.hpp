#pragma once
// ARKODE's ARKStep with an ESDIRK table at a fixed step: an implicit one-step method for stiff
// plants at a bounded cost per tick. Not restarted when held inputs jump (a one-step method
// has no history to invalidate), so the Jacobian and its factorisation are kept across ticks.

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <cstdint>

#include "sundials_vector.hpp"
#include "tandem/embed/solver.hpp"

namespace tandem {

/// `substeps` ESDIRK steps of order `solver.order` (2: TR-BDF2, 3: ARK3(2)4L[2]SA, 4:
/// ARK4(3)6L[2]SA, 5: ARK5(4)8L[2]SA, Kennedy and Carpenter) per base step; Newton's method
/// with a dense direct linear solver, converged to solver.rtol and solver.atol. The Jacobian is
/// re-evaluated every kJacobianPeriod steps, or at once when Newton converges slowly.
class EsdirkSolver final : public Solver {
 public:
  /// Steps between Jacobian evaluations, and between factorisations, when Newton converges.
  static constexpr int kJacobianPeriod = 50;
  /// Newton iterations allowed per stage (the start transient of a stiff plant needs more
  /// than ARKODE's default of 3).
  static constexpr int kMaxNewtonIterations = 8;

  EsdirkSolver(const SolverSpec& solver, ContinuousSystem& system, double* x, int size,
               double base_step);
  ~EsdirkSolver() override;
  void reset(double t) override;
  void advance(double t_next) override;
  bool needs_restart_at_input_changes() const override { return false; }

  ContinuousSystem& system() { return system_; }
  void* memory() { return memory_; }
  SolverStatistics statistics() const override;

 private:
  SundialsVector state_;
  ContinuousSystem& system_;
  SUNMatrix jacobian_ = nullptr;
  SUNLinearSolver linear_solver_ = nullptr;
  void* memory_ = nullptr;
  int order_;
  double t_ = 0.0;
  char message_[512] = {};
};

}  // namespace tandem
