// format_millisecond_time(): the fast path of a log's time column writes exactly what
// std::to_chars writes, for every whole millisecond below 3000 s and a sample of those below
// 10^5 s, and declines every other value.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "millisecond_time.hpp"

namespace tandem {
namespace {

std::string shortest(double t) {
  char text[64];
  return {text, std::to_chars(text, text + sizeof text, t).ptr};
}

/// The fast path's text, or "(declined)".
std::string fast(double t) {
  char text[64];
  char* const end = format_millisecond_time(text, t);
  return end == nullptr ? "(declined)" : std::string(text, end);
}

TEST(MillisecondTime, EveryWholeMillisecondIsWrittenAsToChars) {
  for (std::int64_t k = 0; k < 3'000'000; ++k) {
    const double t = static_cast<double>(k) / 1000.0;
    ASSERT_EQ(fast(t), shortest(t)) << "k = " << k;
  }
  std::mt19937_64 random(23);
  std::uniform_int_distribution<std::int64_t> any(0, 100'000'000 - 1);
  for (int i = 0; i < 1'000'000; ++i) {
    const double t = static_cast<double>(any(random)) / 1000.0;
    ASSERT_EQ(fast(t), shortest(t)) << t;
  }
}

TEST(MillisecondTime, OtherValuesAreDeclined) {
  for (const double t :
       {-0.0, -0.001, 1.0e5, 123456.0, 0.0005, 1.0 / 3.0, 0.1 + 0.2, 1e-300,
        std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
    EXPECT_EQ(fast(t), "(declined)") << t;
  // Times of other rates: those that are whole milliseconds are written, the others declined.
  for (std::int64_t tick = 0; tick < 100'000; ++tick) {
    const double t = static_cast<double>(tick) / 1024.0;
    const std::string text = fast(t);
    if (text != "(declined)") {
      ASSERT_EQ(text, shortest(t)) << t;
    }
  }
  EXPECT_EQ(fast(1.0 / 1024.0), "(declined)");
  EXPECT_EQ(fast(0.125), "0.125");
}

}  // namespace
}  // namespace tandem
