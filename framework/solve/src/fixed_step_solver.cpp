#include "fixed_step_solver.hpp"

#include <cstdio>

#include "tandem/error.hpp"

namespace tandem {

namespace {
/// From this many states on, the stage sums run as vector passes over the states.
constexpr int kVectorSize = 8;
}  // namespace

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
  double* const k = stages_.data();
  // The loops run over the state's elements innermost, through pointers that alias nothing
  // else, so that they vectorise; each element still gets the same operations in the same
  // order (0 + a_1 k_1 + a_2 k_2 ..., then x + h sum), hence the same bits.
  double* __restrict const y = stage_state_.data();
  double* __restrict const x = x_;
  for (int step = 0; step < substeps_; ++step) {
    const double t0 = t_begin + span * step / substeps_;
    const double t1 = step + 1 == substeps_ ? t_next : t_begin + span * (step + 1) / substeps_;
    const double h = t1 - t0;
    for (int i = 0; i < s; ++i) {
      const double* stage_x = x;
      if (i > 0) {
        const auto& a = table_.a[static_cast<std::size_t>(i)];
        const auto& used = used_[static_cast<std::size_t>(i)];
        const int count = used_count_[static_cast<std::size_t>(i)];
        if (n < kVectorSize) {
          // A few states: one pass, element by element. The derivatives have just been
          // stored one double at a time, and a load of two of them at once would wait for
          // both stores to reach the cache.
          for (int e = 0; e < n; ++e) {
            double sum = 0.0;
            for (int u = 0; u < count; ++u) {
              const int j = used[static_cast<std::size_t>(u)];
              sum += a[static_cast<std::size_t>(j)] * k[j * n + e];
            }
            y[e] = x[e] + h * sum;
          }
        } else {
          for (int e = 0; e < n; ++e) y[e] = 0.0;
          for (int u = 0; u < count; ++u) {
            const int j = used[static_cast<std::size_t>(u)];
            const double coefficient = a[static_cast<std::size_t>(j)];
            const double* __restrict const kj = k + j * n;
            for (int e = 0; e < n; ++e) y[e] += coefficient * kj[e];
          }
          for (int e = 0; e < n; ++e) y[e] = x[e] + h * y[e];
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
    if (n < kVectorSize) {
      for (int e = 0; e < n; ++e) {
        double sum = 0.0;
        for (int i = 0; i < s; ++i) sum += table_.b[static_cast<std::size_t>(i)] * k[i * n + e];
        x[e] += h * sum;
      }
    } else {
      // The stage state is free now: it holds the weighted sum of the stages.
      for (int e = 0; e < n; ++e) y[e] = 0.0;
      for (int i = 0; i < s; ++i) {
        const double weight = table_.b[static_cast<std::size_t>(i)];
        const double* __restrict const ki = k + i * n;
        for (int e = 0; e < n; ++e) y[e] += weight * ki[e];
      }
      for (int e = 0; e < n; ++e) x[e] += h * y[e];
    }
  }
  steps_ += substeps_;
  t_ = t_next;
}

}  // namespace tandem
