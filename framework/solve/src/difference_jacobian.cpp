#include "difference_jacobian.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem {

bool difference_jacobian(ContinuousSystem& system, double t, N_Vector y, N_Vector fy,
                         SUNMatrix jacobian, N_Vector weights, double h, N_Vector perturbed,
                         N_Vector f_perturbed) {
  const sunindextype n = N_VGetLength(y);
  const realtype round = std::numeric_limits<realtype>::epsilon();
  const realtype srur = std::sqrt(round);
  const realtype fnorm = N_VWrmsNorm(fy, weights);
  const realtype min_inc =
      fnorm != 0.0 ? 1000.0 * std::abs(h) * round * static_cast<realtype>(n) * fnorm : 1.0;
  N_VScale(1.0, y, perturbed);
  double* yp = N_VGetArrayPointer(perturbed);
  const double* w = N_VGetArrayPointer(weights);
  const double* f0 = N_VGetArrayPointer(fy);
  double* f1 = N_VGetArrayPointer(f_perturbed);
  for (sunindextype j = 0; j < n; ++j) {
    const realtype y_j = yp[j];
    const realtype inc = std::max(srur * std::abs(y_j), min_inc / w[j]);
    yp[j] = y_j + inc;
    if (!system.evaluate_derivatives(t, yp, f1)) return false;
    yp[j] = y_j;
    double* column = SUNDenseMatrix_Column(jacobian, j);
    for (sunindextype i = 0; i < n; ++i) column[i] = (f1[i] - f0[i]) / inc;
  }
  return true;
}

}  // namespace tandem
