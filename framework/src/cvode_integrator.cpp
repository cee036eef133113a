#include "cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tandem {

namespace {
int cvode_rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* system = &static_cast<CvodeIntegrator*>(user)->system();
  return system->evaluate_derivatives(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : -1;
}

// A finite-difference dense Jacobian like CVODE's own (same increments), but working in the
// vectors CVODE hands over: its built-in one allocates a vector header on every call, and the
// step loop must not allocate.
int cvode_jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* user,
                   N_Vector ewt, N_Vector perturbed, N_Vector f_perturbed) {
  auto* self = static_cast<CvodeIntegrator*>(user);
  void* memory = self->memory();
  CVodeGetErrWeights(memory, ewt);
  realtype h = 0.0;
  CVodeGetCurrentStep(memory, &h);
  const sunindextype n = N_VGetLength(y);
  const realtype round = std::numeric_limits<realtype>::epsilon();
  const realtype srur = std::sqrt(round);
  const realtype fnorm = N_VWrmsNorm(fy, ewt);
  const realtype min_inc =
      fnorm != 0.0 ? 1000.0 * std::abs(h) * round * static_cast<realtype>(n) * fnorm : 1.0;
  N_VScale(1.0, y, perturbed);
  double* yp = N_VGetArrayPointer(perturbed);
  const double* w = N_VGetArrayPointer(ewt);
  const double* f0 = N_VGetArrayPointer(fy);
  const double* f1 = N_VGetArrayPointer(f_perturbed);
  for (sunindextype j = 0; j < n; ++j) {
    const realtype y_j = yp[j];
    const realtype inc = std::max(srur * std::abs(y_j), min_inc / w[j]);
    yp[j] = y_j + inc;
    if (!self->system().evaluate_derivatives(t, yp, N_VGetArrayPointer(f_perturbed))) return -1;
    yp[j] = y_j;
    double* column = SUNDenseMatrix_Column(jacobian, j);
    for (sunindextype i = 0; i < n; ++i) column[i] = (f1[i] - f0[i]) / inc;
  }
  return 0;
}

void quiet(int, const char*, const char*, char* message, void* user) {
  std::snprintf(static_cast<char*>(user), 512, "%s", message);
}
}  // namespace

CvodeIntegrator::CvodeIntegrator(const SolverSpec& solver, ContinuousSystem& system, double* x,
                                 int size, double base_step)
    : state_(x, size), system_(system) {
  memory_ = CVodeCreate(CV_BDF, state_.context());
  if (memory_ == nullptr) throw RuntimeFailure("cannot create the CVODE solver");
  CVodeSetErrHandlerFn(memory_, quiet, message_);
  if (CVodeInit(memory_, cvode_rhs, 0.0, state_.vector()) != CV_SUCCESS)
    throw RuntimeFailure("cannot initialise CVODE");
  CVodeSetUserData(memory_, this);
  CVodeSStolerances(memory_, solver.rtol, solver.atol);
  CVodeSetMaxNumSteps(memory_, solver.max_steps);
  CVodeSetMaxStep(memory_, base_step);
  jacobian_ = SUNDenseMatrix(size, size, state_.context());
  linear_solver_ = SUNLinSol_Dense(state_.vector(), jacobian_, state_.context());
  if (jacobian_ == nullptr || linear_solver_ == nullptr ||
      CVodeSetLinearSolver(memory_, linear_solver_, jacobian_) != CV_SUCCESS)
    throw RuntimeFailure("cannot attach the dense linear solver to CVODE");
  CVodeSetJacFn(memory_, cvode_jacobian);
}

CvodeIntegrator::~CvodeIntegrator() {
  CVodeFree(&memory_);
  SUNLinSolFree(linear_solver_);
  SUNMatDestroy(jacobian_);
}

void CvodeIntegrator::reset(double t) {
  t_ = t;
  CVodeReInit(memory_, t, state_.vector());
}

void CvodeIntegrator::advance(double t_next) {
  CVodeSetStopTime(memory_, t_next);
  realtype reached = t_;
  const int flag = CVode(memory_, t_next, state_.vector(), &reached, CV_NORMAL);
  if (flag < 0) {
    char text[700];
    std::snprintf(text, sizeof text, "cvode-bdf failed at t = %.9g s (flag %d): %s", t_, flag,
                  message_);
    throw RuntimeFailure(text);
  }
  t_ = t_next;
}

}  // namespace tandem
