#include "esdirk_solver.hpp"

#include <arkode/arkode_arkstep.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdio>

#include "difference_jacobian.hpp"

namespace tandem {

namespace {
int esdirk_rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto& system = static_cast<EsdirkSolver*>(user)->system();
  return system.evaluate_derivatives(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : -1;
}

int esdirk_jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* user,
                    N_Vector weights, N_Vector perturbed, N_Vector f_perturbed) {
  auto* self = static_cast<EsdirkSolver*>(user);
  ARKStepGetErrWeights(self->memory(), weights);
  realtype h = 0.0;
  ARKStepGetCurrentStep(self->memory(), &h);
  return difference_jacobian(self->system(), t, y, fy, jacobian, weights, h, perturbed, f_perturbed)
             ? 0
             : -1;
}

ARKODE_DIRKTableID esdirk_table(int order) {
  switch (order) {
    case 2:
      return ARKODE_TRBDF2_3_3_2;
    case 3:
      return ARKODE_ARK324L2SA_DIRK_4_2_3;
    case 5:
      return ARKODE_ARK548L2SA_DIRK_8_4_5;
    default:
      return ARKODE_ARK436L2SA_DIRK_6_3_4;
  }
}

void quiet(int, const char*, const char*, char* message, void* user) {
  std::snprintf(static_cast<char*>(user), 512, "%s", message);
}
}  // namespace

EsdirkSolver::EsdirkSolver(const SolverSpec& solver, ContinuousSystem& system, double* x, int size,
                           double base_step)
    : state_(x, size), system_(system), order_(solver.order) {
  memory_ = ARKStepCreate(nullptr, esdirk_rhs, 0.0, state_.vector(), state_.context());
  if (memory_ == nullptr) throw RuntimeFailure("cannot create the ARKODE ARKStep solver");
  ARKStepSetUserData(memory_, this);
  ARKStepSetErrHandlerFn(memory_, quiet, message_);
  if (ARKStepSetTableNum(memory_, esdirk_table(order_), ARKODE_ERK_NONE) != ARK_SUCCESS)
    throw RuntimeFailure("cannot set the ESDIRK table of order " + std::to_string(order_));
  ARKStepSStolerances(memory_, solver.rtol, solver.atol);
  ARKStepSetFixedStep(memory_, base_step / solver.substeps);
  ARKStepSetMaxNumSteps(memory_, solver.substeps + 10);
  ARKStepSetMaxNonlinIters(memory_, kMaxNewtonIterations);
  ARKStepSetLSetupFrequency(memory_, kJacobianPeriod);
  ARKStepSetJacEvalFrequency(memory_, kJacobianPeriod);
  jacobian_ = SUNDenseMatrix(size, size, state_.context());
  linear_solver_ = SUNLinSol_Dense(state_.vector(), jacobian_, state_.context());
  if (jacobian_ == nullptr || linear_solver_ == nullptr ||
      ARKStepSetLinearSolver(memory_, linear_solver_, jacobian_) != ARKLS_SUCCESS)
    throw RuntimeFailure("cannot attach the dense linear solver to ARKStep");
  ARKStepSetJacFn(memory_, esdirk_jacobian);
}

EsdirkSolver::~EsdirkSolver() {
  ARKStepFree(&memory_);
  SUNLinSolFree(linear_solver_);
  SUNMatDestroy(jacobian_);
}

void EsdirkSolver::reset(double t) {
  t_ = t;
  ARKStepReset(memory_, t, state_.vector());
}

void EsdirkSolver::advance(double t_next) {
  ARKStepSetStopTime(memory_, t_next);
  realtype reached = t_;
  const int flag = ARKStepEvolve(memory_, t_next, state_.vector(), &reached, ARK_NORMAL);
  if (flag < 0) {
    char text[700];
    std::snprintf(text, sizeof text, "arkode-esdirk failed at t = %.9g s (flag %d): %s", t_, flag,
                  message_);
    throw RuntimeFailure(text);
  }
  t_ = t_next;
}

SolverStatistics EsdirkSolver::statistics() const {
  SolverStatistics s;
  long explicit_evaluations = 0, implicit_evaluations = 0, jacobian_columns = 0;
  ARKStepGetNumSteps(memory_, &s.steps);
  ARKStepGetNumRhsEvals(memory_, &explicit_evaluations, &implicit_evaluations);
  ARKStepGetNumNonlinSolvIters(memory_, &s.newton_iterations);
  ARKStepGetNumJacEvals(memory_, &s.jacobian_evaluations);
  ARKStepGetNumLinSolvSetups(memory_, &s.factorisations);
  // The Jacobian is tandem's own (difference_jacobian): one evaluation per state and column.
  jacobian_columns = s.jacobian_evaluations * N_VGetLength(state_.vector());
  s.derivative_evaluations = explicit_evaluations + implicit_evaluations + jacobian_columns;
  return s;
}

}  // namespace tandem
