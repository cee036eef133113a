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
      stage_state_(static_cast<std::size_t>(size)),
      advance_(advance_for(size)) {
  for (int i = 0; i < table_.stages; ++i)
    for (int j = 0; j < i; ++j)
      if (table_.a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] != 0.0)
        used_[static_cast<std::size_t>(i)][static_cast<std::size_t>(used_count_[i]++)] = j;
}

template <int N>
void FixedStepSolver::advance_with(double t_next) {
  // N > 0: that many states, known here, so that the loops over them unroll into straight
  // code (the derivatives have just been stored one double at a time, and a vector load of two
  // would wait for both stores). N == 0: size_ states, the loops innermost over them through
  // pointers that alias nothing else, so that they vectorise. Either way each element gets the
  // same operations in the same order (0 + a_1 k_1 + a_2 k_2 ..., then x + h sum): the same
  // bits.
  const int n = N > 0 ? N : size_;
  const int s = table_.stages;
  // Each substep starts from the time the previous one reached, and the last ends exactly at
  // t_next, so that rounding does not accumulate over a run.
  const double t_begin = t_;
  const double span = t_next - t_begin;
  double* const k = stages_.data();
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
        if constexpr (N > 0) {
          double sum[N];
          for (int e = 0; e < N; ++e) sum[e] = 0.0;
          for (int u = 0; u < count; ++u) {
            const int j = used[static_cast<std::size_t>(u)];
            const double coefficient = a[static_cast<std::size_t>(j)];
            for (int e = 0; e < N; ++e) sum[e] += coefficient * k[j * N + e];
          }
          for (int e = 0; e < N; ++e) y[e] = x[e] + h * sum[e];
        } else if (count == 0) {
          for (int e = 0; e < n; ++e) y[e] = x[e] + h * 0.0;
        } else {
          // The first and the last term share their passes with the start and the end of the
          // sum (RK4's stages have one term: one pass).
          const auto term = [&](int u, double*& stage) {
            const int j = used[static_cast<std::size_t>(u)];
            stage = k + j * n;
            return a[static_cast<std::size_t>(j)];
          };
          double* first;
          const double a_first = term(0, first);
          if (count == 1) {
            const double* __restrict const k0 = first;
            for (int e = 0; e < n; ++e) y[e] = x[e] + h * (0.0 + a_first * k0[e]);
          } else {
            const double* __restrict const k0 = first;
            for (int e = 0; e < n; ++e) y[e] = 0.0 + a_first * k0[e];
            for (int u = 1; u + 1 < count; ++u) {
              double* middle;
              const double a_u = term(u, middle);
              const double* __restrict const ku = middle;
              for (int e = 0; e < n; ++e) y[e] += a_u * ku[e];
            }
            double* last;
            const double a_last = term(count - 1, last);
            const double* __restrict const kl = last;
            for (int e = 0; e < n; ++e) y[e] = x[e] + h * (y[e] + a_last * kl[e]);
          }
        }
        stage_x = y;
      }
      if (!system_.evaluate_derivatives(t0 + table_.c[static_cast<std::size_t>(i)] * h, stage_x,
                                        k + i * n))
        fail(t0, i);
    }
    if constexpr (N > 0) {
      double sum[N];
      for (int e = 0; e < N; ++e) sum[e] = 0.0;
      for (int i = 0; i < s; ++i) {
        const double weight = table_.b[static_cast<std::size_t>(i)];
        for (int e = 0; e < N; ++e) sum[e] += weight * k[i * N + e];
      }
      for (int e = 0; e < N; ++e) x[e] += h * sum[e];
    } else {
      // The stage state is free now: it holds the weighted sum of the stages, the first term
      // with its start and the last with the update of x.
      const double* __restrict const k0 = k;
      const double b0 = table_.b[0];
      for (int e = 0; e < n; ++e) y[e] = 0.0 + b0 * k0[e];
      for (int i = 1; i + 1 < s; ++i) {
        const double weight = table_.b[static_cast<std::size_t>(i)];
        const double* __restrict const ki = k + i * n;
        for (int e = 0; e < n; ++e) y[e] += weight * ki[e];
      }
      if (s > 1) {
        const double b_last = table_.b[static_cast<std::size_t>(s - 1)];
        const double* __restrict const kl = k + (s - 1) * n;
        for (int e = 0; e < n; ++e) x[e] += h * (y[e] + b_last * kl[e]);
      } else {
        for (int e = 0; e < n; ++e) x[e] += h * y[e];
      }
    }
  }
  steps_ += substeps_;
  t_ = t_next;
}

void FixedStepSolver::fail(double t0, int stage) const {
  char text[400];
  std::snprintf(text, sizeof text,
                "%.*s failed at t = %.9g s: a derivative is not finite "
                "(stage %d); %s",
                static_cast<int>(table_.name.size()), table_.name.data(), t0, stage + 1,
                divergence_hint());
  throw RuntimeFailure(text);
}

FixedStepSolver::Advance FixedStepSolver::advance_for(int size) {
  switch (size) {
    case 1:
      return &FixedStepSolver::advance_with<1>;
    case 2:
      return &FixedStepSolver::advance_with<2>;
    case 3:
      return &FixedStepSolver::advance_with<3>;
    case 4:
      return &FixedStepSolver::advance_with<4>;
    case 5:
      return &FixedStepSolver::advance_with<5>;
    case 6:
      return &FixedStepSolver::advance_with<6>;
    case 7:
      return &FixedStepSolver::advance_with<7>;
    default:
      return &FixedStepSolver::advance_with<0>;
  }
}

}  // namespace tandem
