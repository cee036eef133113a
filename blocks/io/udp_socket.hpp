#pragma once
/// A non-blocking IPv4 UDP socket for the io blocks: opened and bound once, before the run;
/// sending, receiving and waiting with a timeout do not allocate.

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace tandem::io {

/// True if `address` is a dotted IPv4 address ("127.0.0.1", "0.0.0.0").
bool is_ipv4_address(const std::string& address);

/// The wall clock (CLOCK_REALTIME), ns since 1970: what a packet's send_time_ns holds, and what
/// the kernel stamps a received datagram with (SO_TIMESTAMPNS).
std::uint64_t realtime_clock_ns();

/// One UDP socket, closed by the destructor. Not copyable.
class UdpSocket {
 public:
  UdpSocket() = default;
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Opens a non-blocking socket bound to `address`:`port` (port 0: any free one) that stamps
  /// each received datagram with its arrival time. Throws std::runtime_error naming the address,
  /// the port and the reason (a port in use, say).
  void open(const std::string& address, int port);
  bool is_open() const { return fd_ >= 0; }
  /// The port the socket is bound to.
  int local_port() const;

  /// Where send() sends to (an IPv4 address, checked by is_ipv4_address()).
  void set_destination(const std::string& address, int port);
  /// Sends one datagram without waiting; false if the system refused it (errno says why).
  bool send(const std::uint8_t* data, std::size_t size) const;

  /// Takes one waiting datagram into `buffer` without waiting. Returns its full size (more than
  /// `capacity` if it was truncated), or -1 if none is waiting; `arrival_ns` gets the kernel's
  /// arrival stamp (realtime_clock_ns() when the kernel gave none).
  long receive(std::uint8_t* buffer, std::size_t capacity, std::uint64_t& arrival_ns) const;
  /// Waits at most `timeout_ns` for a datagram; true if one is waiting.
  bool wait(std::int64_t timeout_ns) const;

 private:
  int fd_ = -1;
  sockaddr_in destination_{};
};

}  // namespace tandem::io
