#pragma once
// The inner loop of a course leg's nearest-sample search (CoursePath::closest): four running
// minima of the squared distance over every fourth sample, in SSE2 vectors or, where the
// processor has it (asked at run time), one AVX2 vector. Both perform the scalar loop's
// products, sums and comparisons (no FMA), so they find the same sample bit for bit.

#include <cstddef>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
/// The scan takes AVX2 where the processor has it.
#define TANDEM_NEAREST_SAMPLE_AVX2 1
#endif

namespace tandem::phri {

/// Whether this processor runs scan_nearest_lanes_avx2().
inline bool processor_has_avx2() {
#if defined(TANDEM_NEAREST_SAMPLE_AVX2)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

#if defined(__SSE2__)
/// The four lanes of CoursePath::closest() over samples first, first + 4, ... while four remain, in
/// two SSE2 vectors (lanes 0 and 1, lanes 2 and 3); returns the first sample left. A lane keeps its
/// best index as a double (exact: a leg has far fewer than 2^53 samples); min(d, best) is d only
/// when d < best, so a lane keeps the first of equal distances, as the scalar lanes do.
inline std::ptrdiff_t scan_nearest_lanes_sse2(const double* x, const double* y, double px,
                                              double py, std::ptrdiff_t first, std::ptrdiff_t last,
                                              double* lane_distance, std::ptrdiff_t* lane_best) {
  const __m128d vx = _mm_set1_pd(px), vy = _mm_set1_pd(py);
  __m128d best01 = _mm_set1_pd(1e300), best23 = best01;
  __m128d index01 = _mm_set1_pd(static_cast<double>(first)), index23 = index01;
  __m128d at01 = _mm_setr_pd(static_cast<double>(first), static_cast<double>(first + 1));
  __m128d at23 = _mm_add_pd(at01, _mm_set1_pd(2.0));
  const __m128d four = _mm_set1_pd(4.0);
  std::ptrdiff_t k = first;
  for (; k + 3 <= last; k += 4) {
    const __m128d dx01 = _mm_sub_pd(_mm_loadu_pd(x + k), vx);
    const __m128d dy01 = _mm_sub_pd(_mm_loadu_pd(y + k), vy);
    const __m128d dx23 = _mm_sub_pd(_mm_loadu_pd(x + k + 2), vx);
    const __m128d dy23 = _mm_sub_pd(_mm_loadu_pd(y + k + 2), vy);
    const __m128d d01 = _mm_add_pd(_mm_mul_pd(dx01, dx01), _mm_mul_pd(dy01, dy01));
    const __m128d d23 = _mm_add_pd(_mm_mul_pd(dx23, dx23), _mm_mul_pd(dy23, dy23));
    const __m128d better01 = _mm_cmplt_pd(d01, best01);
    const __m128d better23 = _mm_cmplt_pd(d23, best23);
    best01 = _mm_min_pd(d01, best01);
    best23 = _mm_min_pd(d23, best23);
    index01 = _mm_or_pd(_mm_and_pd(better01, at01), _mm_andnot_pd(better01, index01));
    index23 = _mm_or_pd(_mm_and_pd(better23, at23), _mm_andnot_pd(better23, index23));
    at01 = _mm_add_pd(at01, four);
    at23 = _mm_add_pd(at23, four);
  }
  double lane_index[4];
  _mm_storeu_pd(lane_distance, best01);
  _mm_storeu_pd(lane_distance + 2, best23);
  _mm_storeu_pd(lane_index, index01);
  _mm_storeu_pd(lane_index + 2, index23);
  for (int lane = 0; lane < 4; ++lane)
    lane_best[lane] = static_cast<std::ptrdiff_t>(lane_index[lane]);
  return k;
}
#endif

#if defined(TANDEM_NEAREST_SAMPLE_AVX2)
/// scan_nearest_lanes_sse2() with the four lanes in one AVX2 vector, for processors that have it
/// (chosen at run time; no FMA, so the same products and sums, the same bits).
__attribute__((target("avx2"))) inline std::ptrdiff_t scan_nearest_lanes_avx2(
    const double* x, const double* y, double px, double py, std::ptrdiff_t first,
    std::ptrdiff_t last, double* lane_distance, std::ptrdiff_t* lane_best) {
  const __m256d vx = _mm256_set1_pd(px), vy = _mm256_set1_pd(py);
  __m256d best = _mm256_set1_pd(1e300);
  __m256d index = _mm256_set1_pd(static_cast<double>(first));
  __m256d at =
      _mm256_add_pd(_mm256_set1_pd(static_cast<double>(first)), _mm256_setr_pd(0.0, 1.0, 2.0, 3.0));
  const __m256d four = _mm256_set1_pd(4.0);
  std::ptrdiff_t k = first;
  for (; k + 3 <= last; k += 4) {
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(x + k), vx);
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(y + k), vy);
    const __m256d d = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
    const __m256d better = _mm256_cmp_pd(d, best, _CMP_LT_OQ);
    best = _mm256_min_pd(d, best);
    index = _mm256_blendv_pd(index, at, better);
    at = _mm256_add_pd(at, four);
  }
  double lane_index[4];
  _mm256_storeu_pd(lane_distance, best);
  _mm256_storeu_pd(lane_index, index);
  for (int lane = 0; lane < 4; ++lane)
    lane_best[lane] = static_cast<std::ptrdiff_t>(lane_index[lane]);
  return k;
}
#endif

}  // namespace tandem::phri
