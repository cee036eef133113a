#pragma once
/// The UDP packet of udp_send and udp_receive: a 40-byte header and the values, every field
/// little-endian whatever the host, so that a robot's controller in any language can read and
/// write it. Encoding and checking never allocate.
///
/// | offset | size | type    | field        | meaning                                          |
/// |-------:|-----:|---------|--------------|--------------------------------------------------|
/// |      0 |    4 | uint32  | magic        | 0x4D444E54, the bytes "TNDM"                     |
/// |      4 |    2 | uint16  | version      | 1 (kUdpVersion); another version is dropped      |
/// |      6 |    2 | uint16  | count        | number n of values that follow                   |
/// |      8 |    8 | uint64  | sequence     | 0 for the sender's first packet, +1 per packet   |
/// |     16 |    8 | int64   | tick         | the sender's major step index when it sent       |
/// |     24 |    8 | float64 | time         | the sender's simulated time, s                   |
/// |     32 |    8 | uint64  | send_time_ns | the sender's CLOCK_MONOTONIC at sending, ns      |
/// |     40 |   8n | float64 | values       | the n values (the inputs u1, u2, ... in order)   |
///
/// A packet is exactly 40 + 8n bytes; n is at most kUdpMaxValues, so that a packet fits one
/// Ethernet frame (1500-byte MTU less 28 bytes of IPv4 and UDP headers). send_time_ns is only
/// comparable with the receiver's clock on the same host (loopback): the receiver's latency
/// figures are meaningful there only.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace tandem::io {

inline constexpr std::uint32_t kUdpMagic = 0x4D444E54;  // "TNDM" read as a little-endian uint32
inline constexpr std::uint16_t kUdpVersion = 1;
inline constexpr std::size_t kUdpHeaderSize = 40;
inline constexpr int kUdpMaxValues = 179;  // 40 + 8 * 179 = 1472 bytes
inline constexpr std::size_t kUdpMaxPacketSize = kUdpHeaderSize + 8 * kUdpMaxValues;

/// The header fields of a packet (magic and version are constants).
struct UdpPacketHeader {
  std::uint64_t sequence = 0;
  std::int64_t tick = 0;
  double time = 0.0;  ///< s
  std::uint64_t send_time_ns = 0;
  std::uint16_t count = 0;
};

/// Why a received datagram was dropped, or kValid.
enum class UdpPacketCheck {
  kValid,
  kShort,       ///< fewer bytes than the 40-byte header
  kBadMagic,    ///< not a tandem packet
  kBadVersion,  ///< a version other than kUdpVersion
  kBadCount,    ///< a count other than the receiver's width
  kBadSize,     ///< its size is not 40 + 8 * count
};

/// Bytes of a packet of `count` values.
constexpr std::size_t udp_packet_size(int count) {
  return kUdpHeaderSize + 8 * static_cast<std::size_t>(count);
}

namespace detail {
inline void put(std::uint8_t* out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out[i] = static_cast<std::uint8_t>(value >> (8 * i));
}
inline std::uint64_t get(const std::uint8_t* in, int bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) value |= static_cast<std::uint64_t>(in[i]) << (8 * i);
  return value;
}
}  // namespace detail

/// Writes the packet of `header` (its count values from `values`) to `out`, which holds at least
/// udp_packet_size(header.count) bytes; returns that size.
inline std::size_t encode_udp_packet(const UdpPacketHeader& header, const double* values,
                                     std::uint8_t* out) {
  detail::put(out + 0, kUdpMagic, 4);
  detail::put(out + 4, kUdpVersion, 2);
  detail::put(out + 6, header.count, 2);
  detail::put(out + 8, header.sequence, 8);
  detail::put(out + 16, static_cast<std::uint64_t>(header.tick), 8);
  detail::put(out + 24, std::bit_cast<std::uint64_t>(header.time), 8);
  detail::put(out + 32, header.send_time_ns, 8);
  for (int i = 0; i < header.count; ++i)
    detail::put(out + kUdpHeaderSize + 8 * static_cast<std::size_t>(i),
                std::bit_cast<std::uint64_t>(values[i]), 8);
  return udp_packet_size(header.count);
}

/// Checks the `size` bytes of `data` as a packet of `expected_count` values; if valid, fills
/// `header` and writes the values to `values` (expected_count of them). An invalid packet
/// writes nothing to `values`.
inline UdpPacketCheck decode_udp_packet(const std::uint8_t* data, std::size_t size,
                                        int expected_count, UdpPacketHeader& header,
                                        double* values) {
  if (size < kUdpHeaderSize) return UdpPacketCheck::kShort;
  if (detail::get(data, 4) != kUdpMagic) return UdpPacketCheck::kBadMagic;
  if (detail::get(data + 4, 2) != kUdpVersion) return UdpPacketCheck::kBadVersion;
  const auto count = static_cast<std::uint16_t>(detail::get(data + 6, 2));
  if (count != expected_count) return UdpPacketCheck::kBadCount;
  if (size != udp_packet_size(count)) return UdpPacketCheck::kBadSize;
  header.count = count;
  header.sequence = detail::get(data + 8, 8);
  header.tick = static_cast<std::int64_t>(detail::get(data + 16, 8));
  header.time = std::bit_cast<double>(detail::get(data + 24, 8));
  header.send_time_ns = detail::get(data + 32, 8);
  for (int i = 0; i < count; ++i)
    values[i] = std::bit_cast<double>(
        detail::get(data + kUdpHeaderSize + 8 * static_cast<std::size_t>(i), 8));
  return UdpPacketCheck::kValid;
}

/// What a check result means, in a few words ("shorter than the header", ...).
inline const char* udp_packet_check_text(UdpPacketCheck check) {
  switch (check) {
    case UdpPacketCheck::kValid:
      return "valid";
    case UdpPacketCheck::kShort:
      return "shorter than the 40-byte header";
    case UdpPacketCheck::kBadMagic:
      return "not a tandem packet (magic)";
    case UdpPacketCheck::kBadVersion:
      return "another version";
    case UdpPacketCheck::kBadCount:
      return "another number of values";
    case UdpPacketCheck::kBadSize:
      return "size not 40 + 8 * count";
  }
  return "?";
}

}  // namespace tandem::io
