#pragma once
/// The continuous-time solver interface: advances the diagram's continuous state over one base
/// step. Implementations (made by make_solver(), solver_factory.hpp): tandem's own fixed-step
/// explicit Runge-Kutta loop (ode1..ode5, arkode-erk), and SUNDIALS' ARKODE (ARKStep with an
/// ESDIRK table) and CVODE (BDF).

#include <memory>

#include "tandem/embed/diagram_spec.hpp"

namespace tandem {

/// What a solver integrates: xdot = f(t, x). Returns false if f is not finite at (t, x).
class ContinuousSystem {
 public:
  virtual ~ContinuousSystem() = default;
  virtual bool evaluate_derivatives(double t, const double* x, double* xdot) = 0;
  /// Evaluates the zero-crossing functions at (t, x) into g (for a solver that locates
  /// crossings itself, Solver::watch_crossings). Returns false if a value is not finite.
  virtual bool evaluate_crossings(double t, const double* x, double* g) {
    (void)t;
    (void)x;
    (void)g;
    return true;
  }
};

/// What a solver did over a run: its own steps, evaluations of f and, for the implicit
/// solvers, Newton iterations, Jacobian evaluations and factorisations (LU decompositions).
struct SolverStatistics {
  long steps = 0;
  long derivative_evaluations = 0;  ///< calls of f, Jacobian columns included
  long newton_iterations = 0;
  long jacobian_evaluations = 0;
  long factorisations = 0;
};

/// Advances x over [t, t_next]. The state vector is owned by the caller and wrapped, not
/// copied; nothing is allocated after construction.
class Solver {
 public:
  virtual ~Solver() = default;
  /// Restarts at (t, x), discarding history: used at t = 0 and after a discontinuity.
  virtual void reset(double t) = 0;
  /// Integrates to t_next; x is updated in place. Throws RuntimeFailure on solver failure.
  virtual void advance(double t_next) = 0;
  /// Whether a jump of the held (discrete) inputs must restart the solver with reset(): true
  /// for methods that keep a history (CVODE's BDF). When false, the simulator does not even
  /// compare the held inputs between ticks.
  virtual bool needs_restart_at_input_changes() const { return true; }
  /// Whether advance() first evaluates the derivatives at the time it was last brought to and
  /// at the state buffer it was given, as the last step left it (an explicit Runge-Kutta
  /// method's first stage): the system may then reuse what it computed there at its major step.
  virtual bool first_evaluation_at_the_state() const { return false; }
  /// What to add to a message about a non-finite value when this method may be the cause (an
  /// explicit method diverging on a stiff plant), or nullptr.
  virtual const char* divergence_hint() const { return nullptr; }
  /// Whether the solver finds the crossings of the system's zero-crossing functions itself
  /// (CVODE's root finding), after watch_crossings(); else the simulator locates them.
  virtual bool locates_crossings() const { return false; }
  /// Watches `count` functions (ContinuousSystem::evaluate_crossings), function i for the sign
  /// changes of `directions[i]` (+1 rising, -1 falling, 0 either). Only where
  /// locates_crossings().
  virtual void watch_crossings(int count, const int* directions) {
    (void)count;
    (void)directions;
  }
  /// Where locates_crossings(): integrates towards t_next and stops at the first crossing,
  /// returning the time reached (t_next if none) with x there; `crossed[i]` is then +1 or -1
  /// where function i crossed rising or falling, 0 elsewhere.
  virtual double advance_to_crossing(double t_next, int* crossed) {
    (void)crossed;
    advance(t_next);
    return t_next;
  }
  /// The counts since construction.
  virtual SolverStatistics statistics() const = 0;
};

}  // namespace tandem
