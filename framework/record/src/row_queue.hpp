#pragma once
// A bounded single-producer, single-consumer queue of fixed-width rows of doubles: the step
// loop copies a log row in, a writer thread takes it out. Its memory is allocated once; the
// producer never allocates and never drops a row (when the queue is full it waits).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>

namespace tandem {

/// Rows of `width` doubles in a ring of `capacity` rows. One thread calls the producer half
/// (next_slot, publish), one other thread the consumer half (front, pop).
class RowQueue {
 public:
  /// The ring is left uninitialised: its pages are mapped as rows first reach them, so that a
  /// short run does not pay for zeroing megabytes it never uses (1000 page faults, 2 ms).
  RowQueue(std::size_t width, std::size_t capacity)
      : width_(width), capacity_(capacity), storage_(new double[width * capacity]) {}

  std::size_t width() const { return width_; }

  /// Where the next row goes; waits while the queue is full (the consumer is behind), unless
  /// `give_up` becomes true (then nullptr).
  double* next_slot(const std::atomic<bool>& give_up) {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    while (head - tail_.load(std::memory_order_acquire) >= capacity_) {
      if (give_up.load(std::memory_order_acquire)) return nullptr;
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    return storage_.get() + (head % capacity_) * width_;
  }
  /// Makes the row written at next_slot() visible to the consumer.
  void publish() {
    head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }

  /// Rows published so far, for a fatal-signal handler to tell when all have been written.
  const std::atomic<std::uint64_t>& published() const { return head_; }

  /// The oldest row not yet popped, or nullptr if there is none.
  const double* front() const {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return nullptr;
    return storage_.get() + (tail % capacity_) * width_;
  }
  /// Frees the row front() returned.
  void pop() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

 private:
  std::size_t width_;
  std::size_t capacity_;
  std::unique_ptr<double[]> storage_;
  alignas(64) std::atomic<std::uint64_t> head_{0};  ///< rows published
  alignas(64) std::atomic<std::uint64_t> tail_{0};  ///< rows popped
};

}  // namespace tandem
