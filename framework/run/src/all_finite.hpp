#pragma once
// Whether a run of doubles is all finite, the check every derivative evaluation and every major
// step makes of what the blocks computed.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace tandem {

/// True when none of `values[0..n)` is infinite or NaN. x - x is a zero for a finite x (+0, or
/// -0 when rounding toward -infinity: only the sign bit set) and NaN otherwise; the OR of those
/// bits over the run is a reduction the compiler vectorises (two subtractions and one OR per
/// pair of values), where a loop of std::isfinite costs a comparison and a flag per value.
inline bool all_finite(const double* values, std::size_t n) {
  std::uint64_t any_bits = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double zero_if_finite = values[i] - values[i];
    std::uint64_t bits;
    std::memcpy(&bits, &zero_if_finite, sizeof bits);
    any_bits |= bits;
  }
  return (any_bits << 1) == 0;  // every bit clear but the sign
}

}  // namespace tandem
