#include "fixed_step_solver.hpp"

#include <cstdio>

#include "tandem/error.hpp"

namespace tandem {

FixedStepSolver::FixedStepSolver(const ButcherTable& table, int substeps, ContinuousSystem& system,
                                 double* x, int size, double /*base_step*/)
    : table_(table),
      system_(system),
      x_(x),
      size_(size),
      substeps_(substeps),
      stages_(static_cast<std::size_t>(table.stages) * static_cast<std::size_t>(size)),
      stage_state_(static_cast<std::size_t>(size)) {
  for (int i = 0; i < table_.stages; ++i)
    for (int j = 0; j < i; ++j)
      if (table_.a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] != 0.0)
        used_[static_cast<std::size_t>(i)][static_cast<std::size_t>(used_count_[i]++)] = j;
}

void FixedStepSolver::advance(double t_next) {
  const int n = size_;
  const int s = table_.stages;
  // Each substep starts from the time the previous one reached, and the last ends exactly at
  // t_next, so that rounding does not accumulate over a run.
  const double t_begin = t_;
  const double span = t_next - t_begin;
  double* k = stages_.data();
  double* y = stage_state_.data();
  for (int step = 0; step < substeps_; ++step) {
    const double t0 = t_begin + span * step / substeps_;
    const double t1 = step + 1 == substeps_ ? t_next : t_begin + span * (step + 1) / substeps_;
    const double h = t1 - t0;
    for (int i = 0; i < s; ++i) {
      const double* stage_x = x_;
      if (i > 0) {
        const auto& a = table_.a[static_cast<std::size_t>(i)];
        const auto& used = used_[static_cast<std::size_t>(i)];
        const int count = used_count_[static_cast<std::size_t>(i)];
        for (int e = 0; e < n; ++e) {
          double sum = 0.0;
          for (int u = 0; u < count; ++u) {
            const int j = used[static_cast<std::size_t>(u)];
            sum += a[static_cast<std::size_t>(j)] * k[j * n + e];
          }
          y[e] = x_[e] + h * sum;
        }
        stage_x = y;
      }
      if (!system_.evaluate_derivatives(t0 + table_.c[static_cast<std::size_t>(i)] * h, stage_x,
                                        k + i * n)) {
        char text[400];
        std::snprintf(text, sizeof text,
                      "%.*s failed at t = %.9g s: a derivative is not finite "
                      "(stage %d); %s",
                      static_cast<int>(table_.name.size()), table_.name.data(), t0, i + 1,
                      divergence_hint());
        throw RuntimeFailure(text);
      }
    }
    for (int e = 0; e < n; ++e) {
      double sum = 0.0;
      for (int i = 0; i < s; ++i) sum += table_.b[static_cast<std::size_t>(i)] * k[i * n + e];
      x_[e] += h * sum;
    }
  }
  steps_ += substeps_;
  t_ = t_next;
}

}  // namespace tandem
