#pragma once
// tandem's own fixed-step explicit Runge-Kutta loop (ode1..ode5, and arkode-erk's tables): exactly
// the stages of its Butcher table per step, no error control, no interpolation and no history, so
// held inputs that change at a tick need no restart.

#include <array>
#include <vector>

#include "butcher_table.hpp"
#include "tandem/embed/solver.hpp"

namespace tandem {

/// Integrates with `table` at `substeps` equal steps per base step. The stage vectors are
/// allocated at construction; advance() does not allocate.
class FixedStepSolver final : public Solver {
 public:
  FixedStepSolver(const ButcherTable& table, int substeps, ContinuousSystem& system, double* x,
                  int size, double base_step);
  void reset(double t) override { t_ = t; }
  void advance(double t_next) override { (this->*advance_)(t_next); }
  bool needs_restart_at_input_changes() const override { return false; }
  bool first_evaluation_at_the_state() const override { return true; }
  /// An explicit method diverges when the step is too long for the plant's fastest mode, and
  /// the numbers alone do not say so.
  const char* divergence_hint() const override {
    return "if the plant is stiff, the step is too long for an explicit method: give more "
           "substeps, or use arkode-esdirk or cvode-bdf";
  }
  SolverStatistics statistics() const override { return {steps_, steps_ * table_.stages, 0, 0, 0}; }

 private:
  ButcherTable table_;
  /// For each stage, the earlier stages with a non-zero coefficient (RK4 has one each).
  std::array<std::array<int, ButcherTable::kMaxStages>, ButcherTable::kMaxStages> used_{};
  std::array<int, ButcherTable::kMaxStages> used_count_{};
  ContinuousSystem& system_;
  double* x_;
  int size_;
  int substeps_;
  double t_ = 0.0;
  long steps_ = 0;
  std::vector<double> stages_;  ///< table.stages vectors k_i of `size` values, one after another
  std::vector<double> stage_state_;
  /// One step from t_ to t_next: advance_with<N> for N = 1..7 states, <0> for any number.
  using Advance = void (FixedStepSolver::*)(double);
  Advance advance_;

  template <int N>
  void advance_with(double t_next);
  static Advance advance_for(int size);
  /// Throws the RuntimeFailure of a derivative that is not finite at stage `stage` (from 0).
  [[noreturn]] void fail(double t0, int stage) const;
};

}  // namespace tandem
