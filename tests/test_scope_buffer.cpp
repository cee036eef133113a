// The scope's hand-over: ScopeBuffer (the lock-free SPSC ring) on its own and between two
// threads, the simulator pushing each tick's chosen values into it, and find_signal(), which
// names those values.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

#include "harness.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/scope_buffer.hpp"
#include "tandem/embed/simulator.hpp"
#include "tandem/error.hpp"

namespace tandem {
namespace {

TEST(ScopeBuffer, PopsFramesInTheOrderTheyWerePushed) {
  ScopeBuffer buffer(2, 8);
  for (int i = 0; i < 5; ++i) {
    const double frame[2] = {double(i), 10.0 * i};
    EXPECT_TRUE(buffer.push(frame));
  }
  EXPECT_EQ(buffer.size(), 5u);
  std::vector<double> out(2 * 8, -1.0);
  EXPECT_EQ(buffer.pop(out.data(), 3), 3u);  // at most what was asked for
  EXPECT_EQ(std::vector<double>(out.begin(), out.begin() + 6),
            (std::vector<double>{0, 0, 1, 10, 2, 20}));
  EXPECT_EQ(buffer.pop(out.data(), 8), 2u);  // then the rest
  EXPECT_EQ(std::vector<double>(out.begin(), out.begin() + 4), (std::vector<double>{3, 30, 4, 40}));
  EXPECT_EQ(buffer.pop(out.data(), 8), 0u);
  EXPECT_EQ(buffer.size(), 0u);
  EXPECT_EQ(buffer.pushed(), 5u);
  EXPECT_EQ(buffer.dropped(), 0u);
}

TEST(ScopeBuffer, HoldsItsCapacityThenDropsAndCountsWithoutOverwriting) {
  ScopeBuffer buffer(1, 4);
  EXPECT_EQ(buffer.capacity(), 4u);
  EXPECT_EQ(buffer.frame_width(), 1u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(buffer.push_with([&](double* f) { f[0] = i; }));
  bool called = false;
  for (int i = 0; i < 3; ++i)
    EXPECT_FALSE(buffer.push_with([&](double*) { called = true; }));  // full: dropped
  EXPECT_FALSE(called) << "a dropped frame is not written";
  EXPECT_EQ(buffer.dropped(), 3u);
  EXPECT_EQ(buffer.pushed(), 4u);
  std::vector<double> out(4);
  EXPECT_EQ(buffer.pop(out.data(), 1), 1u);  // room for one more
  EXPECT_TRUE(buffer.push_with([](double* f) { f[0] = 99; }));
  EXPECT_FALSE(buffer.push_with([](double* f) { f[0] = 100; }));
  EXPECT_EQ(buffer.dropped(), 4u);
  EXPECT_EQ(buffer.pop(out.data(), 4), 4u);
  EXPECT_EQ(out, (std::vector<double>{1, 2, 3, 99})) << "the oldest frames are kept, in order";
}

TEST(ScopeBuffer, KeepsTheOrderAcrossTheWrapOfTheRing) {
  ScopeBuffer buffer(3, 5);
  std::vector<double> out(3 * 5);
  double next_pushed = 0, next_popped = 0;
  for (int round = 0; round < 50; ++round) {
    const int pushes = 1 + round % 5;
    for (int i = 0; i < pushes; ++i) {
      const double frame[3] = {next_pushed, -next_pushed, next_pushed * 0.5};
      if (buffer.push(frame)) next_pushed += 1;
    }
    const std::size_t popped = buffer.pop(out.data(), 2 + round % 3);
    for (std::size_t f = 0; f < popped; ++f) {
      EXPECT_EQ(out[3 * f], next_popped);
      EXPECT_EQ(out[3 * f + 1], -next_popped);
      EXPECT_EQ(out[3 * f + 2], next_popped * 0.5);
      next_popped += 1;
    }
  }
  EXPECT_GT(next_popped, 50.0);
  EXPECT_EQ(static_cast<double>(buffer.pushed()), next_pushed);
}

TEST(ScopeBuffer, RejectsAZeroFrameWidthOrCapacity) {
  EXPECT_THROW(ScopeBuffer(0, 8), std::invalid_argument);
  EXPECT_THROW(ScopeBuffer(2, 0), std::invalid_argument);
}

/// Frame i is (i, 2i, -i): a consumer that sees anything else saw a torn or stale frame.
void check_frame(const double* frame, std::uint64_t i, bool& ok) {
  const double x = static_cast<double>(i);
  if (frame[0] != x || frame[1] != 2 * x || frame[2] != -x) ok = false;
}

/// Moves `total` frames from a producer thread to a consumer thread through a ring of
/// `capacity` frames. The producer pushes each frame until it is accepted when `retry`, else
/// once. Returns how many the consumer received, all checked in order.
std::uint64_t move_between_threads(ScopeBuffer& buffer, std::uint64_t total, bool retry,
                                   bool& in_order) {
  in_order = true;
  std::uint64_t received = 0;
  std::atomic<bool> producer_done{false};
  std::thread consumer([&] {
    std::vector<double> out(3 * 4096);
    while (true) {
      const bool done = producer_done.load(std::memory_order_acquire);
      const std::size_t count = buffer.pop(out.data(), 4096);
      for (std::size_t f = 0; f < count; ++f) check_frame(&out[3 * f], received++, in_order);
      if (count == 0) {
        if (done) return;
        std::this_thread::yield();
      }
    }
  });
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < total; ++i) {
      const double x = static_cast<double>(i);
      const auto fill = [x](double* frame) {
        frame[0] = x;
        frame[1] = 2 * x;
        frame[2] = -x;
      };
      while (!buffer.push_with(fill) && retry) std::this_thread::yield();
    }
    producer_done.store(true, std::memory_order_release);
  });
  producer.join();
  consumer.join();
  return received;
}

TEST(ScopeBuffer, TwoThreadsMoveAMillionFramesNoneLostWhenThereIsRoom) {
  constexpr std::uint64_t kTotal = 1000000;
  ScopeBuffer roomy(3, kTotal);  // room for all: the producer never finds it full
  bool in_order = false;
  EXPECT_EQ(move_between_threads(roomy, kTotal, false, in_order), kTotal);
  EXPECT_TRUE(in_order) << "every frame arrives whole, once, in order";
  EXPECT_EQ(roomy.dropped(), 0u);
  EXPECT_EQ(roomy.pushed(), kTotal);
}

TEST(ScopeBuffer, TwoThreadsThroughASmallRingLoseOnlyWhatWasDropped) {
  constexpr std::uint64_t kTotal = 1000000;
  ScopeBuffer small(3, 64);
  bool in_order = false;
  // Retrying each refused frame: all arrive; each refusal is counted as a drop.
  EXPECT_EQ(move_between_threads(small, kTotal, true, in_order), kTotal);
  EXPECT_TRUE(in_order);
  EXPECT_EQ(small.pushed(), kTotal);
}

const char* kTwoSignals = R"(
name: scoped
duration: 1
blocks:
  clock: {type: clock}
  both: {type: mux, widths: [1, 1]}
  twice: {type: gain, k: 2}
wires:
  - clock.y -> both.u1
  - clock.y -> twice.u
  - twice.y -> both.u2
log: {signals: [clock.y]}
)";

TEST(SimulatorScope, PushesTAndTheChosenValuesAtTZeroAndEveryStep) {
  CompiledDiagram diagram = compile(load_diagram_text(kTwoSignals, "scoped.yaml"));
  const SourceLocation here{"test", 0, 0};
  const std::vector<LoggedSignal> signals = {find_signal(diagram, "both.y", here),
                                             find_signal(diagram, "twice.y", here),
                                             find_signal(diagram, "both.y[1]", here)};
  EXPECT_EQ(signals[0].width, 2);
  EXPECT_EQ(signals[2].width, 1);
  EXPECT_EQ(signals[2].name, "both.y[1]");
  ScopeBuffer buffer(1 + 2 + 1 + 1, 2048);
  SimulatorOptions options;
  options.write_log = false;
  options.scope = &buffer;
  options.scope_signals = signals;
  Simulator sim(std::move(diagram), options);
  sim.run();
  ASSERT_EQ(buffer.pushed(), 1001u);  // t = 0 and 1000 steps
  std::vector<double> frames(5 * 1001);
  ASSERT_EQ(buffer.pop(frames.data(), 1001), 1001u);
  for (int k = 0; k <= 1000; k += 250) {
    const double* f = &frames[5 * k];
    const double t = k / 1000.0;
    EXPECT_DOUBLE_EQ(f[0], t);
    EXPECT_DOUBLE_EQ(f[1], t);      // both.y[0] = clock
    EXPECT_DOUBLE_EQ(f[2], 2 * t);  // both.y[1]
    EXPECT_DOUBLE_EQ(f[3], 2 * t);  // twice.y
    EXPECT_DOUBLE_EQ(f[4], 2 * t);  // both.y[1] again
  }
}

TEST(SimulatorScope, AFullBufferDropsFramesAndTheRunGoesOn) {
  CompiledDiagram diagram = compile(load_diagram_text(kTwoSignals, "scoped.yaml"));
  ScopeBuffer buffer(2, 100);
  SimulatorOptions options;
  options.write_log = false;
  options.scope = &buffer;
  options.scope_signals = diagram.logged;
  Simulator sim(std::move(diagram), options);
  sim.run();
  EXPECT_EQ(sim.tick(), 1000);
  EXPECT_EQ(buffer.pushed(), 100u);
  EXPECT_EQ(buffer.dropped(), 901u);
}

TEST(SimulatorScope, AFrameWidthThatDoesNotFitTheSignalsIsRefused) {
  CompiledDiagram diagram = compile(load_diagram_text(kTwoSignals, "scoped.yaml"));
  ScopeBuffer buffer(3, 10);  // t + clock.y is 2
  SimulatorOptions options;
  options.write_log = false;
  options.scope = &buffer;
  options.scope_signals = diagram.logged;
  EXPECT_THROW(Simulator(std::move(diagram), options), std::invalid_argument);
}

TEST(FindSignal, NamesOutputsElementsAndSubsystemPorts) {
  const CompiledDiagram figure8 =
      compile(load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_wpra.yaml"));
  const SourceLocation here{"--scope-signals", 0, 0};
  const LoggedSignal pose = find_signal(figure8, "table.pose", here);
  EXPECT_EQ(pose.width, 3);
  const LoggedSignal y = find_signal(figure8, "table.pose[1]", here);
  EXPECT_EQ(y.offset, pose.offset + 1);
  EXPECT_EQ(y.width, 1);
  // role is a subsystem: its exposed output, as log: names it
  const LoggedSignal alpha = find_signal(figure8, "role.alpha", here);
  EXPECT_EQ(alpha.width, 1);
  for (const auto& logged : figure8.logged) {
    const LoggedSignal found = find_signal(figure8, logged.name, here);
    EXPECT_EQ(found.offset, logged.offset) << logged.name;
    EXPECT_EQ(found.width, logged.width) << logged.name;
  }
}

TEST(FindSignal, BadNamesAreBadInputAtTheGivenPlace) {
  const CompiledDiagram diagram = compile(load_diagram_text(kTwoSignals, "scoped.yaml"));
  const SourceLocation here{"--scope-signals", 0, 0};
  const auto message = [&](const std::string& name) {
    try {
      find_signal(diagram, name, here);
    } catch (const DiagramError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("nope.y").find("--scope-signals"), std::string::npos) << message("nope.y");
  EXPECT_NE(message("clock.z"), "");
  EXPECT_NE(message("both.y[2]").find("has 2 elements"), std::string::npos) << message("both.y[2]");
  EXPECT_NE(message("both.y[x]").find("block.port[i]"), std::string::npos);
  EXPECT_NE(message("clock").find("block.port[i]"), std::string::npos);
}

}  // namespace
}  // namespace tandem
