#pragma once
// The time column of a log, written fast when it is a whole number of milliseconds: every time
// of a 1 kHz run (tandem's base rate) is one.

#include <cmath>
#include <cstdint>

namespace tandem {

/// Writes `t` (s) at `p` exactly as std::to_chars(p, end, t) does, and returns the end, when t
/// is the double nearest k/1000 for a whole k with 0 <= t < 10^5; otherwise writes nothing and
/// returns nullptr. Why that is to_chars' text: no decimal with fewer significant digits than
/// k/1000 (trailing zeros dropped) lies within half a unit in the last place of t (its nearest
/// such neighbour is at least 10^-3 away, the unit is below 2e-11), so those digits are the
/// shortest that read back as t; and below 10^5 fixed notation is never longer than
/// scientific (ties go to fixed). At most 9 characters.
inline char* format_millisecond_time(char* p, double t) {
  if (!(t >= 0.0 && t < 1.0e5) || std::signbit(t)) return nullptr;
  const auto k = static_cast<std::int64_t>(std::llround(t * 1000.0));
  if (static_cast<double>(k) / 1000.0 != t) return nullptr;
  std::int64_t whole = k / 1000;
  int fraction = static_cast<int>(k % 1000);
  char digits[8];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + whole % 10);
    whole /= 10;
  } while (whole > 0);
  while (n > 0) *p++ = digits[--n];
  if (fraction != 0) {
    *p++ = '.';
    const char decimals[3] = {static_cast<char>('0' + fraction / 100),
                              static_cast<char>('0' + fraction / 10 % 10),
                              static_cast<char>('0' + fraction % 10)};
    int last = 2;
    while (decimals[last] == '0') --last;
    for (int i = 0; i <= last; ++i) *p++ = decimals[i];
  }
  return p;
}

}  // namespace tandem
