// ARKODE ERKStep at a fixed step: explicit Runge-Kutta, `substeps` steps per base step (the
// reference implementation of arkode-erk; see erk_integrator.hpp).

#include "erk_solver.hpp"

#include <arkode/arkode_erkstep.h>

#include <cstdio>

namespace tandem {

namespace {
int erk_rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* system = static_cast<ContinuousSystem*>(user);
  return system->evaluate_derivatives(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : -1;
}

void quiet(int, const char*, const char*, char* message, void* user) {
  std::snprintf(static_cast<char*>(user), 512, "%s", message);
}
}  // namespace

ErkSolver::ErkSolver(const SolverSpec& solver, ContinuousSystem& system, double* x, int size,
                     double base_step)
    : state_(x, size), substep_(base_step / solver.substeps) {
  memory_ = ERKStepCreate(erk_rhs, 0.0, state_.vector(), state_.context());
  if (memory_ == nullptr) throw RuntimeFailure("cannot create the ARKODE ERKStep solver");
  ERKStepSetUserData(memory_, &system);
  ERKStepSetErrHandlerFn(memory_, quiet, message_);
  ERKStepSetOrder(memory_, solver.order);
  ERKStepSetFixedStep(memory_, substep_);
  ERKStepSetMaxNumSteps(memory_, solver.substeps + 10);
}

ErkSolver::~ErkSolver() { ERKStepFree(&memory_); }

void ErkSolver::reset(double t) {
  t_ = t;
  ERKStepReset(memory_, t, state_.vector());
}

void ErkSolver::advance(double t_next) {
  ERKStepSetStopTime(memory_, t_next);
  realtype reached = t_;
  const int flag = ERKStepEvolve(memory_, t_next, state_.vector(), &reached, ARK_NORMAL);
  if (flag < 0) {
    char text[700];
    std::snprintf(text, sizeof text, "arkode-erk failed at t = %.9g s (flag %d): %s", t_, flag,
                  message_);
    throw RuntimeFailure(text);
  }
  t_ = t_next;
}

SolverStatistics ErkSolver::statistics() const {
  SolverStatistics s;
  ERKStepGetNumSteps(memory_, &s.steps);
  ERKStepGetNumRhsEvals(memory_, &s.derivative_evaluations);
  return s;
}

}  // namespace tandem
