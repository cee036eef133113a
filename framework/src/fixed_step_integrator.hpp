#pragma once
// tandem's own fixed-step explicit Runge-Kutta loop (ode1..ode5, and arkode-erk's tables): exactly
// the stages of its Butcher table per step, no error control, no interpolation and no history, so
// held inputs that change at a tick need no restart.

#include <vector>

#include "butcher_table.hpp"
#include "tandem/integrator.hpp"

namespace tandem {

/// Integrates with `table` at `substeps` equal steps per base step. The stage vectors are
/// allocated at construction; advance() does not allocate.
class FixedStepIntegrator final : public Integrator {
 public:
  FixedStepIntegrator(const ButcherTable& table, int substeps, ContinuousSystem& system, double* x,
                      int size, double base_step);
  void reset(double t) override { t_ = t; }
  void advance(double t_next) override;
  bool needs_restart_at_input_changes() const override { return false; }

 private:
  ButcherTable table_;
  ContinuousSystem& system_;
  double* x_;
  int size_;
  int substeps_;
  double t_ = 0.0;
  std::vector<double> stages_;  ///< table.stages vectors k_i of `size` values, one after another
  std::vector<double> stage_state_;
};

}  // namespace tandem
