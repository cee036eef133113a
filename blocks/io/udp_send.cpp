/// udp_send: sends its inputs each period as one UDP packet (layout in udp_packet.hpp).

#include <array>
#include <cmath>
#include <vector>

#include "../parameter_helpers.hpp"
#include "lockstep_resend.hpp"
#include "packet_widths.hpp"
#include "tandem/registry.hpp"
#include "udp_packet.hpp"
#include "udp_socket.hpp"

namespace tandem::blocks {

/// Sends u1..un, concatenated, as one packet (udp_packet.hpp) to `address`:`port` at every hit
/// of its period, from the output hook: the packet of tick k carries the values of tick k and
/// is on its way before the tick's later blocks run. The socket is opened in initialize(), from
/// `local_port` on every interface; sending never waits (a datagram the system refuses is
/// counted, not retried). With `lockstep` the block keeps its last two packets for a lockstep
/// udp_receive of the same process to send again while it waits (lockstep_resend.hpp).
///
/// Reported: `udp_sent` (packets sent) and `udp_send_failures` (refused by the system).
class UdpSend final : public Block, public io::Resender {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("udp_send").summary("sends u1..un each period as one UDP packet");
    d.inputs("u", "widths[i]", "values to send, u1 first");
    d.parameter("address", &UdpSend::address_)
        .default_value("127.0.0.1")
        .doc("IPv4 address of the receiver");
    d.parameter("port", &UdpSend::port_).in(1, 65535).doc("UDP port of the receiver");
    d.parameter("local_port", &UdpSend::local_port_)
        .default_value(0)
        .in(0, 65535)
        .doc("UDP port to send from (0: any free one)");
    d.vector("widths").at_least(1).min_size(1).doc("width of each input, positive integers");
    d.parameter("lockstep", &UdpSend::lockstep_)
        .default_value(false)
        .doc("keep the last two packets for a lockstep udp_receive to send again");
  }

  explicit UdpSend(const Parameters& p) : widths_(integer_vector(p, "widths")) {
    p.configure(*this);
    if (!io::is_ipv4_address(address_))
      p.fail("address", "'" + address_ + "' is not a dotted IPv4 address");
    count_ = io::packet_value_count(p, widths_);
    declare_input_family(static_cast<int>(widths_.size()));
    for (std::size_t i = 0; i < widths_.size(); ++i)
      set_input_width(static_cast<int>(i), widths_[i]);
    set_sample_time(SampleTime::discrete());
    values_.assign(static_cast<std::size_t>(count_), 0.0);
    if (lockstep_) io::add_lockstep_sender(this);
  }
  ~UdpSend() override {
    if (lockstep_) io::remove_lockstep_sender(this);
  }

  void initialize(const Context&) const override {
    if (!socket_.is_open()) {
      socket_.open("0.0.0.0", local_port_);
      socket_.set_destination(address_, port_);
    }
    sequence_ = 0;
    sent_ = failures_ = 0;
    sizes_ = {0, 0};
  }

  void output(const Context& c) const override {
    Eigen::Index offset = 0;
    for (std::size_t i = 0; i < widths_.size(); ++i) {
      const auto u = c.input(static_cast<int>(i));
      for (Eigen::Index j = 0; j < u.size(); ++j)
        values_[static_cast<std::size_t>(offset + j)] = u(j);
      offset += u.size();
    }
    io::UdpPacketHeader header;
    header.sequence = sequence_++;
    header.tick = std::llround(c.time() / c.period());
    header.time = c.time();
    header.send_time_ns = io::realtime_clock_ns();
    header.count = static_cast<std::uint16_t>(count_);
    // The newest packet overwrites the one before the last (lockstep re-sends the last two).
    newest_ ^= 1;
    sizes_[newest_] = io::encode_udp_packet(header, values_.data(), packets_[newest_].data());
    if (socket_.send(packets_[newest_].data(), sizes_[newest_])) {
      ++sent_;
    } else {
      ++failures_;
    }
  }

  void resend() const override {
    for (const int slot : {newest_ ^ 1, newest_})  // the older first
      if (sizes_[slot] > 0) socket_.send(packets_[slot].data(), sizes_[slot]);
  }

  void report(const Context&, Report& report) const override {
    report.push_back({"udp_sent", {static_cast<double>(sent_)}});
    report.push_back({"udp_send_failures", {static_cast<double>(failures_)}});
  }

 private:
  using Packet = std::array<std::uint8_t, io::kUdpMaxPacketSize>;

  std::vector<int> widths_;
  std::string address_;
  int port_ = 0;
  int local_port_ = 0;
  bool lockstep_ = false;
  int count_ = 0;
  // Run-time state, outside the context's doubles (like a generator's): the socket, the
  // packets and the counts.
  mutable io::UdpSocket socket_;
  mutable std::vector<double> values_;
  mutable std::array<Packet, 2> packets_{};
  mutable std::array<std::size_t, 2> sizes_{0, 0};
  mutable int newest_ = 0;  ///< the slot of the latest packet
  mutable std::uint64_t sequence_ = 0;
  mutable std::int64_t sent_ = 0;
  mutable std::int64_t failures_ = 0;
};

TANDEM_REGISTER_BLOCK(UdpSend)

}  // namespace tandem::blocks
