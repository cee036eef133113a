#pragma once
/// The `widths` parameter of the UDP blocks: how many values their packets carry.

#include <cstdint>
#include <string>
#include <vector>

#include "tandem/parameters.hpp"
#include "udp_packet.hpp"

namespace tandem::io {

/// The sum of `widths` (the ports' widths, each at least 1): the values of one packet. Summed
/// in 64 bits, so that widths near INT_MAX are refused, not overflowed; fails at `widths`
/// when the sum exceeds kUdpMaxValues.
inline int packet_value_count(const Parameters& p, const std::vector<int>& widths) {
  std::int64_t count = 0;
  for (const int width : widths) count += width;
  if (count > kUdpMaxValues)
    p.fail("widths", "add up to " + std::to_string(count) + " values; a packet holds at most " +
                         std::to_string(kUdpMaxValues));
  return static_cast<int>(count);
}

}  // namespace tandem::io
