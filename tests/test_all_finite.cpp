// all_finite(): the check of every derivative evaluation and every major step, against
// std::isfinite at every position of runs of every length up to past a vector's width.

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace tandem
