/// udp_receive: outputs the values of the UDP packets it receives (layout in udp_packet.hpp).

#include <time.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "../parameter_helpers.hpp"
#include "lockstep_resend.hpp"
#include "packet_widths.hpp"
#include "tandem/embed/latency_histogram.hpp"
#include "tandem/registry.hpp"
#include "udp_packet.hpp"
#include "udp_socket.hpp"

namespace tandem::blocks {

namespace {
std::int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1000000000LL + now.tv_nsec;
}
}  // namespace

/// Receives packets (udp_packet.hpp) of sum(widths) values on `address`:`port` and outputs them
/// split as y1..yn. Every datagram is checked; one of the wrong size, magic, version or count is
/// dropped and counted as malformed, never read into the outputs. At tick 0 the outputs are
/// `initial`. The socket is bound in initialize() (a port in use fails the run there).
///
/// Latest mode (default): at each hit the block takes every datagram waiting, without waiting
/// for one, and uses the newest by sequence number. An older or repeated sequence number is
/// dropped (out of order); a valid packet overtaken by a newer one in the same hit was late
/// (received, never used); sequence numbers skipped are lost. A hit with no new packet is a
/// missing tick, handled by `on_missing`: `hold` keeps the last values, `zero` outputs zeros,
/// `fail` holds and ends the run with an error after `fail_after` missing ticks in a row.
///
/// Lockstep mode (`lockstep: true`), for two processes that must advance tick by tick: at its
/// hit k the block outputs the sender's packet of tick k - 1 (one tick of transport delay), and
/// waits for exactly that packet, at most `timeout` (`first_timeout` for the first); every
/// `resend_interval` of waiting it has the process's lockstep udp_send blocks send their last two
/// packets again, so that a packet sent before the peer had bound its port is not waited for in
/// vain. Packets of earlier ticks (re-sent ones) are duplicates, dropped; one of tick k is kept for
/// the next hit; later ones are out of order. The sender must run at the receiver's period. The
/// result does not depend on timing. A timeout ends the run with an error naming the port and the
/// tick.
///
/// Reported (counts, then latencies in s): `udp_received`, `udp_lost`, `udp_late`,
/// `udp_out_of_order`, `udp_duplicates`, `udp_malformed`, `udp_missing_ticks`, `udp_waits`
/// (lockstep hits whose packet was not there yet), `udp_latency_p50`, `_p99`, `_p999`, `_max`:
/// the kernel's arrival stamp minus the sender's send_time_ns of each used packet, both on the
/// wall clock (CLOCK_REALTIME): exact on one host, across hosts only with synchronised clocks.
class UdpReceive final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("udp_receive").summary("outputs the values of received UDP packets, split as y1..yn");
    d.outputs("y", "widths[i]", "received values, y1 first");
    d.parameter("address", &UdpReceive::address_)
        .default_value("127.0.0.1")
        .doc("local IPv4 address to receive on (0.0.0.0: every interface)");
    d.parameter("port", &UdpReceive::port_).in(1, 65535).doc("local UDP port to receive on");
    d.vector("widths").at_least(1).min_size(1).doc("width of each output, positive integers");
    d.vector("initial").default_value(0.0).min_size(1).doc(
        "outputs before the first packet, all widths concatenated; one value is broadcast");
    d.parameter("on_missing", &UdpReceive::on_missing_)
        .default_value("hold")
        .one_of({"hold", "zero", "fail"})
        .doc("a hit without a new packet: keep the last values, output zeros, or fail");
    d.parameter("fail_after", &UdpReceive::fail_after_)
        .default_value(10)
        .at_least(1)
        .doc("on_missing fail: missing ticks in a row that end the run");
    d.parameter("lockstep", &UdpReceive::lockstep_)
        .default_value(false)
        .doc("wait for the packet of the previous tick instead of reading the latest");
    d.parameter("timeout", &UdpReceive::timeout_)
        .default_value(2.0)
        .unit("s")
        .positive()
        .doc("lockstep: longest wait for the packet of a tick");
    d.parameter("first_timeout", &UdpReceive::first_timeout_)
        .default_value(10.0)
        .unit("s")
        .positive()
        .doc("lockstep: longest wait for the first packet (the other process starting)");
    d.parameter("resend_interval", &UdpReceive::resend_interval_)
        .default_value(0.005)
        .unit("s")
        .positive()
        .doc("lockstep: how often a waiting block has the lockstep senders send again");
  }

  explicit UdpReceive(const Parameters& p) : widths_(integer_vector(p, "widths")) {
    p.configure(*this);
    if (!io::is_ipv4_address(address_))
      p.fail("address", "'" + address_ + "' is not a dotted IPv4 address");
    count_ = io::packet_value_count(p, widths_);
    const Eigen::VectorXd initial = p.vector("initial");
    if (initial.size() != 1 && initial.size() != count_)
      p.fail("initial", "has " + std::to_string(initial.size()) +
                            " elements but widths add up to " + std::to_string(count_) +
                            " (give one value to broadcast it)");
    zero_when_missing_ = on_missing_ == "zero";
    fail_when_missing_ = on_missing_ == "fail";
    initial_ = initial.size() == 1 ? Eigen::VectorXd::Constant(count_, initial(0)) : initial;
    declare_output_family(static_cast<int>(widths_.size()));
    for (std::size_t i = 0; i < widths_.size(); ++i)
      set_output_width(static_cast<int>(i), widths_[i]);
    set_sample_time(SampleTime::discrete());
    const auto n = static_cast<std::size_t>(count_);
    held_.assign(n, 0.0);
    staging_.assign(n, 0.0);
    ahead_.assign(n, 0.0);
  }

  void initialize(const Context&) const override {
    if (!socket_.is_open()) socket_.open(address_, port_);
    for (int i = 0; i < count_; ++i) held_[static_cast<std::size_t>(i)] = initial_(i);
    counts_ = Counts{};
    latency_.clear();
    last_sequence_ = -1;
    ahead_tick_ = -1;
    missing_in_a_row_ = 0;
    updated_at_ = 0.0;
  }

  void output(const Context& c) const override {
    const std::int64_t k = std::llround(c.time() / c.period());
    bool zero = false;
    if (k > 0) {
      if (lockstep_) {
        receive_lockstep(k - 1, k == 1 ? first_timeout_ : timeout_);
        updated_at_ = c.time();
      } else if (receive_latest()) {
        missing_in_a_row_ = 0;
        updated_at_ = c.time();
      } else {
        ++counts_.missing_ticks;
        ++missing_in_a_row_;
        zero = zero_when_missing_;
        if (fail_when_missing_ && missing_in_a_row_ >= fail_after_)
          throw std::runtime_error(
              "no packet on UDP port " + std::to_string(port_) + " for " +
              std::to_string(missing_in_a_row_) +
              " ticks in a row (on_missing: fail, fail_after: " + std::to_string(fail_after_) +
              "); outputs y1..y" + std::to_string(widths_.size()) +
              " last updated at t = " + format_number(updated_at_) + " s");
      }
    }
    std::size_t at = 0;
    for (std::size_t i = 0; i < widths_.size(); ++i) {
      auto y = c.output(static_cast<int>(i));
      for (Eigen::Index j = 0; j < y.size(); ++j) y(j) = zero ? 0.0 : held_[at++];
    }
  }

  void report(const Context&, Report& report) const override {
    auto count = [&report](const char* name, std::int64_t value) {
      report.push_back({name, {static_cast<double>(value)}});
    };
    count("udp_received", counts_.received);
    count("udp_lost", counts_.lost);
    count("udp_late", counts_.late);
    count("udp_out_of_order", counts_.out_of_order);
    count("udp_duplicates", counts_.duplicates);
    count("udp_malformed", counts_.malformed);
    count("udp_missing_ticks", counts_.missing_ticks);
    count("udp_waits", counts_.waits);
    report.push_back({"udp_latency_p50", {latency_.percentile(0.50)}});
    report.push_back({"udp_latency_p99", {latency_.percentile(0.99)}});
    report.push_back({"udp_latency_p999", {latency_.percentile(0.999)}});
    report.push_back({"udp_latency_max", {latency_.max()}});
  }

 private:
  struct Counts {
    std::int64_t received = 0, lost = 0, late = 0, out_of_order = 0, duplicates = 0, malformed = 0,
                 missing_ticks = 0, waits = 0;
  };

  /// Takes one waiting datagram into staging_; false if none is waiting. `valid` says whether
  /// it was a well-formed packet (a malformed one is counted here).
  bool take(io::UdpPacketHeader& header, std::uint64_t& arrival_ns, bool& valid) const {
    const long size = socket_.receive(buffer_.data(), buffer_.size(), arrival_ns);
    if (size < 0) return false;
    valid = io::decode_udp_packet(buffer_.data(), static_cast<std::size_t>(size), count_, header,
                                  staging_.data()) == io::UdpPacketCheck::kValid;
    if (!valid) ++counts_.malformed;
    return true;
  }

  /// Counts a packet whose values are used, with its sequence number and latency.
  void accept(const io::UdpPacketHeader& header, std::uint64_t arrival_ns) const {
    ++counts_.received;
    const auto sequence = static_cast<std::int64_t>(header.sequence);
    if (last_sequence_ >= 0 && sequence > last_sequence_ + 1)
      counts_.lost += sequence - last_sequence_ - 1;
    last_sequence_ = sequence;
    latency_.record(static_cast<std::int64_t>(arrival_ns - header.send_time_ns));
  }

  /// Latest mode: takes every waiting datagram; true if a new packet's values are in held_.
  bool receive_latest() const {
    io::UdpPacketHeader header;
    std::uint64_t arrival = 0;
    bool valid = false;
    bool fresh = false;
    while (take(header, arrival, valid)) {
      if (!valid) continue;
      if (static_cast<std::int64_t>(header.sequence) <= last_sequence_) {
        ++counts_.out_of_order;
        continue;
      }
      if (fresh) ++counts_.late;  // the one taken before in this hit is never used
      accept(header, arrival);
      held_.swap(staging_);
      fresh = true;
    }
    return fresh;
  }

  /// Lockstep mode: puts the values of the sender's tick `wanted` into held_, waiting for them.
  void receive_lockstep(std::int64_t wanted, double timeout) const {
    if (ahead_tick_ == wanted) {
      held_.swap(ahead_);
      accept(ahead_header_, ahead_arrival_);
      ahead_tick_ = -1;
      return;
    }
    const std::int64_t start = monotonic_ns();
    const std::int64_t deadline = start + std::llround(timeout * 1e9);
    const std::int64_t interval = std::llround(resend_interval_ * 1e9);
    std::int64_t next_resend = start + interval;
    bool waited = false;
    io::UdpPacketHeader header;
    std::uint64_t arrival = 0;
    bool valid = false;
    for (;;) {
      while (take(header, arrival, valid)) {
        if (!valid) continue;
        if (header.tick == wanted) {
          held_.swap(staging_);
          accept(header, arrival);
          if (waited) ++counts_.waits;
          return;
        }
        if (header.tick < wanted) {
          ++counts_.duplicates;
        } else if (header.tick == wanted + 1 && ahead_tick_ < 0) {
          ahead_.swap(staging_);
          ahead_header_ = header;
          ahead_arrival_ = arrival;
          ahead_tick_ = header.tick;
        } else if (header.tick == ahead_tick_) {
          ++counts_.duplicates;
        } else {
          ++counts_.out_of_order;
        }
      }
      const std::int64_t now = monotonic_ns();
      if (now >= deadline)
        throw std::runtime_error("lockstep: no packet of tick " + std::to_string(wanted) +
                                 " on UDP port " + std::to_string(port_) + " within " +
                                 format_number(timeout) +
                                 " s (timeout); is the other process running?");
      waited = true;
      if (now >= next_resend) {
        io::resend_lockstep_packets();
        next_resend = now + interval;
      }
      socket_.wait(std::min(deadline, next_resend) - now);
    }
  }

  std::vector<int> widths_;
  std::string address_;
  int port_ = 0;
  std::string on_missing_;
  bool zero_when_missing_ = false, fail_when_missing_ = false;  ///< on_missing, decoded
  int fail_after_ = 10;
  bool lockstep_ = false;
  double timeout_ = 2.0;            ///< s
  double first_timeout_ = 10.0;     ///< s
  double resend_interval_ = 0.005;  ///< s
  int count_ = 0;
  Eigen::VectorXd initial_;
  // Run-time state, outside the context's doubles (like a generator's): the socket, the
  // buffers, the counts and the latency histogram.
  mutable io::UdpSocket socket_;
  mutable std::array<std::uint8_t, io::kUdpMaxPacketSize + 1> buffer_{};
  mutable std::vector<double> held_, staging_, ahead_;
  mutable io::UdpPacketHeader ahead_header_;
  mutable std::uint64_t ahead_arrival_ = 0;
  mutable std::int64_t ahead_tick_ = -1;  ///< tick of the packet kept for the next hit, or -1
  mutable std::int64_t last_sequence_ = -1;
  mutable int missing_in_a_row_ = 0;
  mutable double updated_at_ = 0.0;  ///< s
  mutable Counts counts_;
  mutable LatencyHistogram latency_;
};

TANDEM_REGISTER_BLOCK(UdpReceive)

}  // namespace tandem::blocks
