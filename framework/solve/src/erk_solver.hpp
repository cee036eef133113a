#pragma once
// ARKODE's ERKStep at a fixed step per base step (order and substeps from the solver section).
// Not what `arkode-erk` runs (that is ARKODE's table in FixedStepSolver): kept as the
// reference the fixed-step loop is tested against, ERKStep itself.

#include "sundials_vector.hpp"
#include "tandem/embed/solver.hpp"

namespace tandem {

class ErkSolver final : public Solver {
 public:
  ErkSolver(const SolverSpec& solver, ContinuousSystem& system, double* x, int size,
            double base_step);
  ~ErkSolver() override;
  void reset(double t) override;
  void advance(double t_next) override;
  SolverStatistics statistics() const override;

 private:
  SundialsVector state_;
  void* memory_ = nullptr;
  double substep_;
  double t_ = 0.0;
  char message_[512] = {};
};

}  // namespace tandem
