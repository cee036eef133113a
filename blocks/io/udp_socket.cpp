#include "udp_socket.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tandem::io {

namespace {
sockaddr_in ipv4(const std::string& address, int port) {
  sockaddr_in result{};
  result.sin_family = AF_INET;
  result.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, address.c_str(), &result.sin_addr) != 1)
    throw std::runtime_error("'" + address + "' is not an IPv4 address");
  return result;
}
}  // namespace

bool is_ipv4_address(const std::string& address) {
  in_addr parsed{};
  return inet_pton(AF_INET, address.c_str(), &parsed) == 1;
}

std::uint64_t realtime_clock_ns() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<std::uint64_t>(now.tv_sec) * 1000000000ULL +
         static_cast<std::uint64_t>(now.tv_nsec);
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpSocket::open(const std::string& address, int port) {
  const sockaddr_in local = ipv4(address, port);
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0)
    throw std::runtime_error(std::string("cannot open a UDP socket: ") + std::strerror(errno));
  const int on = 1;
  setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const int error = errno;
    ::close(fd);
    throw std::runtime_error("cannot bind UDP " + address + ":" + std::to_string(port) + ": " +
                             std::strerror(error));
  }
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

int UdpSocket::local_port() const {
  sockaddr_in bound{};
  socklen_t size = sizeof bound;
  if (fd_ < 0 || getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &size) != 0) return 0;
  return ntohs(bound.sin_port);
}

void UdpSocket::set_destination(const std::string& address, int port) {
  destination_ = ipv4(address, port);
}

bool UdpSocket::send(const std::uint8_t* data, std::size_t size) const {
  return ::sendto(fd_, data, size, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&destination_),
                  sizeof destination_) == static_cast<ssize_t>(size);
}

long UdpSocket::receive(std::uint8_t* buffer, std::size_t capacity,
                        std::uint64_t& arrival_ns) const {
  iovec part{buffer, capacity};
  alignas(cmsghdr) unsigned char control[CMSG_SPACE(sizeof(timespec))];
  msghdr message{};
  message.msg_iov = &part;
  message.msg_iovlen = 1;
  message.msg_control = control;
  message.msg_controllen = sizeof control;
  // MSG_TRUNC: the full size of a datagram larger than the buffer, so that it is seen as such.
  const ssize_t size = ::recvmsg(fd_, &message, MSG_DONTWAIT | MSG_TRUNC);
  if (size < 0) return -1;
  arrival_ns = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec stamp{};
      std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
      arrival_ns = static_cast<std::uint64_t>(stamp.tv_sec) * 1000000000ULL +
                   static_cast<std::uint64_t>(stamp.tv_nsec);
    }
  }
  if (arrival_ns == 0) arrival_ns = realtime_clock_ns();
  return static_cast<long>(size);
}

bool UdpSocket::wait(std::int64_t timeout_ns) const {
  pollfd watched{fd_, POLLIN, 0};
  const timespec timeout{static_cast<time_t>(timeout_ns / 1000000000LL),
                         static_cast<long>(timeout_ns % 1000000000LL)};
  return ::ppoll(&watched, 1, &timeout, nullptr) > 0 && (watched.revents & POLLIN) != 0;
}

}  // namespace tandem::io
