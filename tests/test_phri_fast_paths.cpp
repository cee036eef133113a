// The phri helpers' fast paths give the same bits as the plain computations they replace:
// wrap_angle() as std::remainder(angle, 2 pi), and CoursePath::project() (four-lane scan of
// the samples, the last answer kept) as one scan of the samples in order. Figure 8's results
// therefore do not move by a bit.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "phri/course_path.hpp"
#include "phri/planar_kinematics.hpp"

namespace tandem {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(PhriFastPaths, WrapAngleIsStdRemainderBitForBit) {
  std::vector<double> angles = {0.0,
                                -0.0,
                                M_PI,
                                -M_PI,
                                2 * M_PI,
                                -2 * M_PI,
                                3 * M_PI,
                                -3 * M_PI,
                                9.0,
                                -9.0,
                                1e6,
                                -1e6,
                                1e-300,
                                std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  for (double edge : {M_PI, 3 * M_PI, 9.0, 2 * M_PI})
    for (double sign : {1.0, -1.0}) {
      angles.push_back(std::nextafter(sign * edge, 0.0));
      angles.push_back(std::nextafter(sign * edge, sign * 100.0));
    }
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> near(-12.0, 12.0), far(-1e4, 1e4);
  for (int i = 0; i < 200000; ++i) angles.push_back(i % 10 == 0 ? far(random) : near(random));
  for (double angle : angles) {
    const double expected = std::remainder(angle, 2.0 * M_PI);
    const double got = phri::wrap_angle(angle);
    if (std::isnan(expected)) {
      EXPECT_TRUE(std::isnan(got)) << angle;
    } else {
      ASSERT_TRUE(same_bits(got, expected))
          << std::hexfloat << angle << ": " << got << " against " << expected;
    }
  }
}

TEST(PhriFastPaths, ProjectIsOneScanInOrderBitForBit) {
  Eigen::MatrixXd parking(6, 3);  // Figure 8's course (diagrams/figure8.yaml)
  parking << 1.5, 1.2, 0.0, 1.5, 5.0, 0.0, 4.6, 6.0, -1.5708, 6.0, 3.2, 0.0, 4.0, 1.6, -1.5708, 1.5,
      1.2, 0.0;
  const phri::CoursePath path(parking);
  std::mt19937_64 random(11);
  std::normal_distribution<double> offset(0.0, 0.05), wide(0.0, 1.0);
  for (int leg = 0; leg < path.legs(); ++leg) {
    const double length = path.length(leg);
    std::uniform_real_distribution<double> along(0.0, length);
    for (int i = 0; i < 3000; ++i) {
      const double arc = along(random);
      const phri::Vector2 on = path.at(leg, arc).pose.tail<2>();
      const phri::Vector2 position =
          on + (i % 7 == 0 ? phri::Vector2(wide(random), wide(random))
                           : phri::Vector2(offset(random), offset(random)));
      const double guess = std::clamp(arc + offset(random), 0.0, length);
      const double fast = path.project(leg, position, guess);
      EXPECT_EQ(path.project(leg, position, guess), fast);  // the kept answer
      ASSERT_TRUE(same_bits(fast, path.project_in_order(leg, position, guess)))
          << "leg " << leg << " at " << position.transpose() << " guess " << guess;
      // The SSE2 lanes of a processor without AVX2 (this one may have it).
      ASSERT_TRUE(same_bits(fast, path.project_without_avx2(leg, position, guess)))
          << "leg " << leg << " at " << position.transpose() << " guess " << guess;
    }
  }
}

TEST(PhriFastPaths, MinimumJerkPhaseSolvesTheProfileToRounding) {
  // Against 50 halvings of [0, 1] (what it replaced, to within 2^-50) and against the profile
  // itself: p(q) = 10 q^3 - 15 q^4 + 6 q^5 gives the fraction back to rounding.
  auto bisection = [](double fraction) {
    double low = 0.0, high = 1.0;
    for (int i = 0; i < 50; ++i) {
      const double q = 0.5 * (low + high);
      const double p = q * q * q * (10.0 + q * (-15.0 + 6.0 * q));
      (p < fraction ? low : high) = q;
    }
    return 0.5 * (low + high);
  };
  std::vector<double> fractions = {0.0, 1e-300, 1e-12, 1e-6, 0.5, 1.0 - 1e-12, 1.0, -0.1, 1.1};
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int i = 0; i < 100000; ++i) fractions.push_back(uniform(random));
  for (double fraction : fractions) {
    const double q = phri::SpeedProfile::minimum_jerk_phase(fraction);
    ASSERT_GE(q, 0.0);
    ASSERT_LE(q, 1.0);
    const double clamped = std::clamp(fraction, 0.0, 1.0);
    const double p = q * q * q * (10.0 + q * (-15.0 + 6.0 * q));
    // p's own rounding near the ends (where it is flat and 1 - p cancels) is about 1e-15: the
    // phase is found to that, and where p is steep, also to the bisection's 2^-50.
    EXPECT_NEAR(p, clamped, 1e-14) << fraction;
    if (clamped > 0.01 && clamped < 0.99) {
      EXPECT_NEAR(q, bisection(clamped), 1e-14) << fraction;
    }
  }
}

}  // namespace
}  // namespace tandem
