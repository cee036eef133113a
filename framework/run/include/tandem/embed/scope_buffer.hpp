#pragma once
/// ScopeBuffer: a lock-free single-producer/single-consumer ring of fixed-width frames of
/// doubles, the hand-over between a simulation loop (the producer, which must never wait) and
/// whatever shows its signals live (the consumer, on a thread of its own).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace tandem {

/// A ring of `capacity` frames of `frame_width` doubles each, written by one thread and read by
/// one other. Construction allocates the storage; push() and pop() never allocate, lock or
/// wait. When the ring is full, push() drops the frame and counts it (dropped()): the consumer
/// is a view, and a producer that is a control loop does not slow down for it.
///
/// The producer owns the write index and the consumer the read index; each publishes its own
/// with a release store and reads the other's with an acquire load, so the frame a consumer
/// pops is complete. Either side may read pushed(), dropped() and size() at any time.
class ScopeBuffer {
 public:
  /// Storage for `capacity` frames (at least 1) of `frame_width` doubles (at least 1).
  ScopeBuffer(std::size_t frame_width, std::size_t capacity)
      : frame_width_(frame_width), capacity_(capacity) {
    if (frame_width == 0 || capacity == 0)
      throw std::invalid_argument(
          "a scope buffer needs a frame width and a capacity of at least 1");
    storage_ = std::make_unique<double[]>(frame_width_ * capacity_);
  }
  ScopeBuffer(const ScopeBuffer&) = delete;
  ScopeBuffer& operator=(const ScopeBuffer&) = delete;

  /// Doubles per frame.
  std::size_t frame_width() const { return frame_width_; }
  /// Frames the ring holds at most.
  std::size_t capacity() const { return capacity_; }

  /// Producer: appends one frame, which `fill(double* frame)` writes in place (frame_width()
  /// values). Returns false, without calling `fill`, and counts a drop if the ring is full.
  template <class Fill>
  bool push_with(Fill&& fill) {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - cached_tail_ >= capacity_) {
      cached_tail_ = tail_.load(std::memory_order_acquire);
      if (head - cached_tail_ >= capacity_) {
        dropped_.store(dropped_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        return false;
      }
    }
    fill(storage_.get() + (head % capacity_) * frame_width_);
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Producer: appends a copy of `frame` (frame_width() values); false (and a drop counted) if
  /// the ring is full.
  bool push(const double* frame) {
    return push_with(
        [&](double* slot) { std::memcpy(slot, frame, frame_width_ * sizeof(double)); });
  }

  /// Consumer: moves the oldest frames, at most `max_frames`, into `out` (room for
  /// max_frames × frame_width() doubles), oldest first, and returns how many it moved.
  std::size_t pop(double* out, std::size_t max_frames) {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    // Look at the producer's index only when the frames known to be there do not suffice.
    if (cached_head_ - tail < max_frames) cached_head_ = head_.load(std::memory_order_acquire);
    const std::size_t count =
        static_cast<std::size_t>(std::min<std::uint64_t>(cached_head_ - tail, max_frames));
    if (count == 0) return 0;
    const std::size_t first = static_cast<std::size_t>(tail % capacity_);
    const std::size_t before_wrap = std::min(count, capacity_ - first);
    std::memcpy(out, storage_.get() + first * frame_width_,
                before_wrap * frame_width_ * sizeof(double));
    if (count > before_wrap)
      std::memcpy(out + before_wrap * frame_width_, storage_.get(),
                  (count - before_wrap) * frame_width_ * sizeof(double));
    tail_.store(tail + count, std::memory_order_release);
    return count;
  }

  /// Frames pushed so far (not counting dropped ones).
  std::uint64_t pushed() const { return head_.load(std::memory_order_acquire); }
  /// Frames dropped so far because the ring was full.
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  /// Frames waiting to be popped (a snapshot: either side may move on at once).
  std::size_t size() const {
    const std::uint64_t tail = tail_.load(std::memory_order_acquire);
    const std::uint64_t head = head_.load(std::memory_order_acquire);
    return static_cast<std::size_t>(head - std::min(tail, head));
  }

 private:
  static constexpr std::size_t kCacheLine = 64;

  const std::size_t frame_width_;
  const std::size_t capacity_;
  std::unique_ptr<double[]> storage_;
  // The producer's line: its index, its copy of the consumer's, its drop count.
  alignas(kCacheLine) std::atomic<std::uint64_t> head_{0};
  std::uint64_t cached_tail_ = 0;
  std::atomic<std::uint64_t> dropped_{0};
  // The consumer's line.
  alignas(kCacheLine) std::atomic<std::uint64_t> tail_{0};
  std::uint64_t cached_head_ = 0;
};

}  // namespace tandem
