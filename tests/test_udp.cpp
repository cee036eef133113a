// The UDP blocks: the packet layout byte by byte, what udp_receive drops and counts (malformed,
// short, old-version, out-of-order, late, lost), its policies for a tick without a packet, and
// lockstep (an exact one-tick delay over loopback), with sockets of the test's own.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <vector>

#include "free_udp_port.hpp"
#include "harness.hpp"
#include "io/udp_packet.hpp"
#include "io/udp_socket.hpp"
#include "tandem/error.hpp"

namespace {

using tandem::io::UdpPacketCheck;
using tandem::io::UdpPacketHeader;

/// The test's end of the link: sends raw datagrams to a port, or receives on its own.
class Peer {
 public:
  Peer() : fd_(socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof local);
    socklen_t size = sizeof local;
    getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &size);
    port_ = ntohs(local.sin_port);
    timeval timeout{2, 0};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  }
  ~Peer() { close(fd_); }
  int port() const { return port_; }

  void send_raw(int port, const std::vector<std::uint8_t>& bytes) const {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(port));
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(
        sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
        static_cast<ssize_t>(bytes.size()));
  }
  /// Sends a valid packet of `values` with sequence number and tick `sequence`.
  void send(int port, std::uint64_t sequence, const std::vector<double>& values) const {
    send_raw(port, packet(sequence, values));
  }
  /// One datagram received (waits at most 2 s; empty if none came).
  std::vector<std::uint8_t> receive() const {
    std::vector<std::uint8_t> bytes(2048);
    const ssize_t size = recv(fd_, bytes.data(), bytes.size(), 0);
    bytes.resize(size > 0 ? static_cast<std::size_t>(size) : 0);
    return bytes;
  }

  static std::vector<std::uint8_t> packet(std::uint64_t sequence,
                                          const std::vector<double>& values) {
    UdpPacketHeader header;
    header.sequence = sequence;
    header.tick = static_cast<std::int64_t>(sequence);
    header.time = 1e-3 * static_cast<double>(sequence);
    header.send_time_ns = tandem::io::realtime_clock_ns();
    header.count = static_cast<std::uint16_t>(values.size());
    std::vector<std::uint8_t> bytes(tandem::io::udp_packet_size(header.count));
    tandem::io::encode_udp_packet(header, values.data(), bytes.data());
    return bytes;
  }

 private:
  int fd_;
  int port_ = 0;
};

/// A diagram of one udp_receive block `rx` on `port`, with `extra` parameters.
std::string receiver(int port, const std::string& extra = "") {
  return tandem::testing::diagram_text(
      {"rx: {type: udp_receive, port: " + std::to_string(port) + ", widths: [2]" + extra + "}"},
      {});
}

double reported(const tandem::Simulator& sim, const std::string& name) {
  for (const auto& entry : sim.report())
    if (entry.name == name) return entry.values.at(0);
  ADD_FAILURE() << "not reported: " << name;
  return -1.0;
}

std::vector<double> output(const tandem::Simulator& sim) {
  const auto y = sim.signal("rx.y1");
  return {y(0), y(1)};
}

TEST(UdpPacket, LayoutIsLittleEndianFieldByField) {
  UdpPacketHeader header;
  header.sequence = 0x0102030405060708ULL;
  header.tick = -2;
  header.time = 0.5;
  header.send_time_ns = 7;
  header.count = 2;
  const double values[] = {1.0, -2.0};
  std::uint8_t bytes[56];
  ASSERT_EQ(tandem::io::encode_udp_packet(header, values, bytes), 56u);
  EXPECT_EQ(std::memcmp(bytes, "TNDM", 4), 0);  // magic
  EXPECT_EQ(bytes[4], 1);                       // version 1, little-endian
  EXPECT_EQ(bytes[5], 0);
  EXPECT_EQ(bytes[6], 2);     // count
  EXPECT_EQ(bytes[8], 0x08);  // sequence, low byte first
  EXPECT_EQ(bytes[15], 0x01);
  EXPECT_EQ(bytes[16], 0xFE);  // tick -2, two's complement
  EXPECT_EQ(bytes[23], 0xFF);
  EXPECT_EQ(bytes[30], 0xE0);  // 0.5 = 0x3FE0000000000000
  EXPECT_EQ(bytes[31], 0x3F);
  EXPECT_EQ(bytes[32], 7);     // send_time_ns
  EXPECT_EQ(bytes[46], 0xF0);  // 1.0 = 0x3FF0000000000000
  EXPECT_EQ(bytes[47], 0x3F);
  EXPECT_EQ(bytes[55], 0xC0);  // -2.0 = 0xC000000000000000

  UdpPacketHeader read;
  double back[2] = {0, 0};
  ASSERT_EQ(tandem::io::decode_udp_packet(bytes, 56, 2, read, back), UdpPacketCheck::kValid);
  EXPECT_EQ(read.sequence, header.sequence);
  EXPECT_EQ(read.tick, -2);
  EXPECT_EQ(read.time, 0.5);
  EXPECT_EQ(read.send_time_ns, 7u);
  EXPECT_EQ(back[0], 1.0);
  EXPECT_EQ(back[1], -2.0);
}

TEST(UdpPacket, EachKindOfBadPacketIsRefusedWithoutTouchingTheValues) {
  const std::vector<std::uint8_t> good = Peer::packet(3, {4.0, 5.0});
  auto check = [](std::vector<std::uint8_t> bytes, int count) {
    UdpPacketHeader header;
    double values[2] = {-1, -1};
    const UdpPacketCheck result =
        tandem::io::decode_udp_packet(bytes.data(), bytes.size(), count, header, values);
    EXPECT_EQ(values[0], -1) << tandem::io::udp_packet_check_text(result);
    return result;
  };
  EXPECT_EQ(check(std::vector<std::uint8_t>(good.begin(), good.begin() + 39), 2),
            UdpPacketCheck::kShort);
  auto magic = good;
  magic[0] = 'X';
  EXPECT_EQ(check(magic, 2), UdpPacketCheck::kBadMagic);
  auto old_version = good;
  old_version[4] = 0;
  EXPECT_EQ(check(old_version, 2), UdpPacketCheck::kBadVersion);
  EXPECT_EQ(check(good, 3), UdpPacketCheck::kBadCount);
  auto truncated = good;
  truncated.pop_back();
  EXPECT_EQ(check(truncated, 2), UdpPacketCheck::kBadSize);
  auto padded = good;
  padded.push_back(0);
  EXPECT_EQ(check(padded, 2), UdpPacketCheck::kBadSize);
}

TEST(UdpReceive, DropsAndCountsMalformedShortOldVersionOutOfOrderLateAndLost) {
  const Peer peer;
  const int port = tandem::testing::free_udp_port();
  auto sim = tandem::testing::simulate(receiver(port, ", initial: [7, 8]"));
  EXPECT_EQ(output(*sim), (std::vector<double>{7, 8}));  // before the first packet

  peer.send(port, 0, {1, 2});
  sim->step();
  EXPECT_EQ(output(*sim), (std::vector<double>{1, 2}));

  // Each bad datagram is dropped: the outputs hold, the tick counts as missing.
  auto short_packet = Peer::packet(1, {9, 9});
  short_packet.resize(20);
  auto old_version = Peer::packet(1, {9, 9});
  old_version[4] = 0;
  peer.send_raw(port, short_packet);
  peer.send_raw(port, old_version);
  peer.send(port, 1, {9, 9, 9});                       // three values for a width of two
  peer.send_raw(port, std::vector<std::uint8_t>(56));  // zeros: no magic
  usleep(2000);
  sim->step();
  EXPECT_EQ(output(*sim), (std::vector<double>{1, 2}));
  EXPECT_EQ(reported(*sim, "udp_malformed"), 4);
  EXPECT_EQ(reported(*sim, "udp_missing_ticks"), 1);

  // Sequence 3 after 0: 1 and 2 are lost; 2 arriving afterwards is out of order, dropped.
  peer.send(port, 3, {3, 3});
  peer.send(port, 2, {2, 2});
  usleep(2000);
  sim->step();
  EXPECT_EQ(output(*sim), (std::vector<double>{3, 3}));
  EXPECT_EQ(reported(*sim, "udp_lost"), 2);
  EXPECT_EQ(reported(*sim, "udp_out_of_order"), 1);

  // Two in one tick: the newest is used, the other was late.
  peer.send(port, 4, {4, 4});
  peer.send(port, 5, {5, 5});
  usleep(2000);
  sim->step();
  EXPECT_EQ(output(*sim), (std::vector<double>{5, 5}));
  EXPECT_EQ(reported(*sim, "udp_late"), 1);
  EXPECT_EQ(reported(*sim, "udp_received"), 4);  // sequences 0, 3, 4, 5
  EXPECT_EQ(reported(*sim, "udp_lost"), 2);
  EXPECT_GT(reported(*sim, "udp_latency_max"), 0.0);
  EXPECT_LT(reported(*sim, "udp_latency_p50"), 0.1);  // loopback: far under 100 ms
}

TEST(UdpReceive, HoldKeepsZeroClearsTheLastValuesWhenATickHasNoPacket) {
  const Peer peer;
  for (const std::string policy : {"hold", "zero"}) {
    const int port = tandem::testing::free_udp_port();
    auto sim = tandem::testing::simulate(receiver(port, ", on_missing: " + policy));
    peer.send(port, 0, {1.5, -2.5});
    usleep(2000);
    sim->step();
    EXPECT_EQ(output(*sim), (std::vector<double>{1.5, -2.5})) << policy;
    sim->step();
    sim->step();
    EXPECT_EQ(output(*sim),
              policy == "hold" ? (std::vector<double>{1.5, -2.5}) : (std::vector<double>{0, 0}))
        << policy;
    EXPECT_EQ(reported(*sim, "udp_missing_ticks"), 2) << policy;
  }
}

TEST(UdpReceive, FailEndsTheRunAfterFailAfterMissingTicksNamingBlockPortAndTime) {
  const int port = tandem::testing::free_udp_port();
  auto sim = tandem::testing::simulate(receiver(port, ", on_missing: fail, fail_after: 3"));
  sim->step();
  sim->step();
  try {
    sim->step();
    FAIL() << "no failure after 3 missing ticks";
  } catch (const tandem::RuntimeFailure& e) {
    EXPECT_EQ(std::string(e.what()),
              "block 'rx' (udp_receive) failed in output() at t = 0.003 s: no packet on UDP port " +
                  std::to_string(port) +
                  " for 3 ticks in a row (on_missing: fail, fail_after: 3); outputs y1..y1 last "
                  "updated at t = 0 s");
  }
}

TEST(UdpReceive, LockstepIsAnExactOneTickDelayOverLoopback) {
  // The block's own packets come back: y[k] = u[k - 1], like unit_delay, for every tick.
  const int port = tandem::testing::free_udp_port();
  auto sim = tandem::testing::simulate(tandem::testing::diagram_text(
      {"wave: {type: sine, amplitude: 2, frequency: 3}", "ramp: {type: ramp, slope: 1}",
       "tx: {type: udp_send, port: " + std::to_string(port) + ", widths: [1, 1], lockstep: true}",
       "rx: {type: udp_receive, port: " + std::to_string(port) +
           ", widths: [1, 1], lockstep: true, initial: [0, 0]}",
       "delay: {type: unit_delay}"},
      {"wave.y -> tx.u1", "ramp.y -> tx.u2", "wave.y -> delay.u"}));
  for (int k = 0; k < 500; ++k) {
    sim->step();
    ASSERT_EQ(sim->signal("rx.y1")(0), sim->signal("delay.y")(0)) << "tick " << sim->tick();
    ASSERT_EQ(sim->signal("rx.y2")(0), static_cast<double>(sim->tick() - 1) / 1000.0);
  }
  EXPECT_EQ(reported(*sim, "udp_received"), 500);
  EXPECT_EQ(reported(*sim, "udp_sent"), 501);  // t = 0 too
  EXPECT_EQ(reported(*sim, "udp_lost"), 0);
}

TEST(UdpReceive, LockstepTakesExactlyThePreviousTicksPacketKeepsTheNextDropsRepeats) {
  const Peer peer;
  const int port = tandem::testing::free_udp_port();
  auto sim = tandem::testing::simulate(receiver(port, ", lockstep: true, timeout: 1"));
  peer.send(port, 1, {1, 1});  // one tick ahead: kept for tick 2
  peer.send(port, 0, {0.5, 0.5});
  peer.send(port, 0, {0.5, 0.5});  // a repeat (a lockstep sender re-sends)
  usleep(2000);
  sim->step();  // tick 1 takes tick 0's packet
  EXPECT_EQ(output(*sim), (std::vector<double>{0.5, 0.5}));
  sim->step();  // tick 2: the kept packet of tick 1
  EXPECT_EQ(output(*sim), (std::vector<double>{1, 1}));
  peer.send(port, 2, {2, 2});
  sim->step();  // the repeat of tick 0 is dropped, tick 2's packet taken
  EXPECT_EQ(output(*sim), (std::vector<double>{2, 2}));
  EXPECT_EQ(reported(*sim, "udp_received"), 3);
  EXPECT_EQ(reported(*sim, "udp_duplicates"), 1);
  EXPECT_EQ(reported(*sim, "udp_lost"), 0);
}

TEST(UdpReceive, LockstepTimesOutNamingTheTickAndPort) {
  const int port = tandem::testing::free_udp_port();
  auto sim = tandem::testing::simulate(
      receiver(port, ", lockstep: true, timeout: 0.05, first_timeout: 0.05"));
  try {
    sim->step();
    FAIL() << "no timeout";
  } catch (const tandem::RuntimeFailure& e) {
    EXPECT_EQ(std::string(e.what()),
              "block 'rx' (udp_receive) failed in output() at t = 0.001 s: lockstep: no packet "
              "of tick 0 on UDP port " +
                  std::to_string(port) + " within 0.05 s (timeout); is the other process running?");
  }
}

TEST(UdpSend, SendsOnePacketPerTickWithTheInputsInOrder) {
  const Peer peer;
  auto sim = tandem::testing::simulate(tandem::testing::diagram_text(
      {"a: {type: constant, value: [1, 2]}", "b: {type: ramp, slope: 1}",
       "tx: {type: udp_send, port: " + std::to_string(peer.port()) + ", widths: [2, 1]}"},
      {"a.y -> tx.u1", "b.y -> tx.u2"}));
  sim->step();
  sim->step();
  for (int k = 0; k < 3; ++k) {
    const auto bytes = peer.receive();
    UdpPacketHeader header;
    double values[3];
    ASSERT_EQ(tandem::io::decode_udp_packet(bytes.data(), bytes.size(), 3, header, values),
              UdpPacketCheck::kValid)
        << "packet " << k;
    EXPECT_EQ(header.sequence, static_cast<std::uint64_t>(k));
    EXPECT_EQ(header.tick, k);
    EXPECT_EQ(header.time, 1e-3 * k);
    EXPECT_EQ(values[0], 1.0);
    EXPECT_EQ(values[1], 2.0);
    EXPECT_DOUBLE_EQ(values[2], 1e-3 * k);
  }
  EXPECT_EQ(reported(*sim, "udp_sent"), 3);
}

TEST(UdpBlocks, BadAddressesWidthsAndInitialValuesAreLocatedErrors) {
  EXPECT_EQ(tandem::testing::compile_error(tandem::testing::diagram_text(
                {"rx: {type: udp_receive, port: 5000, widths: [2], address: localhost}"}, {})),
            "test.yaml:6:61: error: block 'rx', parameter 'address': 'localhost' is not a dotted "
            "IPv4 address");
  EXPECT_NE(tandem::testing::compile_error(
                tandem::testing::diagram_text({"tx: {type: udp_send, port: 5000, widths: [100, "
                                               "100]}"},
                                              {}))
                .find("parameter 'widths': add up to 200 values; a packet holds at most 179"),
            std::string::npos);
  // Widths near INT_MAX are summed without overflow and refused (a fuzzing concern).
  EXPECT_NE(tandem::testing::compile_error(
                tandem::testing::diagram_text({"rx: {type: udp_receive, port: 5000, widths: "
                                               "[2147483647, 2147483647]}"},
                                              {}))
                .find("parameter 'widths': add up to 4294967294 values; a packet holds at most "
                      "179"),
            std::string::npos);
  EXPECT_NE(tandem::testing::compile_error(
                tandem::testing::diagram_text({"rx: {type: udp_receive, port: 5000, widths: "
                                               "[2], initial: [1, 2, 3]}"},
                                              {}))
                .find("parameter 'initial': has 3 elements but widths add up to 2"),
            std::string::npos);
}

TEST(UdpBlocks, APortInUseFailsTheRunAtInitialize) {
  const int port = tandem::testing::free_udp_port();
  auto first = tandem::testing::simulate(receiver(port));
  try {
    tandem::testing::simulate(receiver(port));
    FAIL() << "a second receiver bound the same port";
  } catch (const tandem::RuntimeFailure& e) {
    EXPECT_EQ(std::string(e.what()),
              "block 'rx' (udp_receive) failed in initialize() at t = 0 s: cannot bind UDP "
              "127.0.0.1:" +
                  std::to_string(port) + ": Address already in use");
  }
}

}  // namespace
