// all_finite(): the check of every derivative evaluation and every major step, against
// std::isfinite at every position of runs of every length up to past a vector's width.

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <limits>
#include <vector>

#include "all_finite.hpp"

namespace tandem {
namespace {

TEST(AllFinite, FindsEveryKindOfNonFiniteValueAtEveryPosition) {
  const double specials[] = {
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN()};
  // Finite values that are not ordinary: the largest, the smallest subnormal, both zeros.
  const double finite[] = {1.0,
                           -0.0,
                           0.0,
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::denorm_min(),
                           -3.5e-300};
  for (std::size_t n = 0; n <= 19; ++n) {
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = finite[i % std::size(finite)];
    EXPECT_TRUE(all_finite(values.data(), n)) << n;
    for (std::size_t at = 0; at < n; ++at)
      for (const double special : specials) {
        std::vector<double> bad = values;
        bad[at] = special;
        EXPECT_FALSE(all_finite(bad.data(), n)) << "n " << n << " at " << at << " " << special;
        EXPECT_TRUE(all_finite(bad.data(), at)) << "the values before it are finite";
      }
  }
}

TEST(AllFinite, FiniteValuesAreFiniteInEveryRoundingMode) {
  // x - x is -0 (the sign bit set) when rounding toward -infinity: a block or an FMU that
  // leaves the rounding mode changed must not make every finite value count as not finite.
  // Volatile: the values are read at run time, under the mode set.
  volatile double one = 1.0, big = 1e300;
  for (const int mode : {FE_TONEAREST, FE_DOWNWARD, FE_UPWARD, FE_TOWARDZERO}) {
    ASSERT_EQ(std::fesetround(mode), 0) << mode;
    const double values[] = {one, -big, 0.5 * one, one, -one, big, one, one, one};
    const bool finite = all_finite(values, std::size(values));
    double bad[] = {one, -big, 0.5 * one, one, -one, big, one, one, one};
    bad[5] = std::numeric_limits<double>::infinity();
    const bool infinite_found = !all_finite(bad, std::size(bad));
    std::fesetround(FE_TONEAREST);
    EXPECT_TRUE(finite) << "rounding mode " << mode;
    EXPECT_TRUE(infinite_found) << "rounding mode " << mode;
  }
}

}  // namespace
}  // namespace tandem
