#pragma once
/// A sampled signal as the piecewise-linear function through its samples, restricted to a time
/// window [from, to]: what the metric computations (running_statistics.hpp, step_response.hpp)
/// are fed, one first point and then one segment at a time, without storing the samples.

#include <algorithm>
#include <cstddef>
#include <span>

namespace tandem::blocks::metrics {

/// One point of a signal: time t (s) and value u.
struct Sample {
  double t = 0.0;
  double u = 0.0;
};

/// The point at time t of the segment from a to b (linear interpolation; the ends themselves
/// are returned exactly when t is at or beyond them).
inline Sample interpolate(Sample a, Sample b, double t) {
  if (t <= a.t) return a;
  if (t >= b.t) return b;
  return {t, a.u + (b.u - a.u) * ((t - a.t) / (b.t - a.t))};
}

/// Clips the polyline through consecutive samples (t_k, u_k), t_k increasing, to [from, to].
/// A window edge between two samples becomes a point interpolated linearly between them, so
/// the window's pieces are exactly the part of the polyline inside it. Its state is kSize
/// doubles of the caller's storage (a block's discrete state), all zero before the first
/// sample.
class SampleWindow {
  enum Slot : std::size_t { kSeen, kStarted, kPreviousT, kPreviousU, kSlots };

 public:
  static constexpr std::size_t kSize = kSlots;
  using State = std::span<double, kSize>;

  /// `to` may be +infinity (the window lasts as long as samples come).
  SampleWindow(double from, double to) : from_(from), to_(to) {}

  /// Feeds the next sample. Calls `start(Sample)` once, with the window's first point (the
  /// sample at `from`, or interpolated to it), then `segment(Sample a, Sample b)` for each
  /// piece of the polyline inside the window (b.t > a.t, a the end of the previous piece).
  template <class Start, class Segment>
  void add(State s, Sample sample, Start&& start, Segment&& segment) const {
    const Sample previous = s[kSeen] != 0.0 ? Sample{s[kPreviousT], s[kPreviousU]} : sample;
    s[kSeen] = 1.0;
    s[kPreviousT] = sample.t;
    s[kPreviousU] = sample.u;
    const double ta = std::max(previous.t, from_);
    const double tb = std::min(sample.t, to_);
    if (ta > tb) return;  // this piece is before or after the window
    const Sample a = interpolate(previous, sample, ta);
    const Sample b = interpolate(previous, sample, tb);
    if (s[kStarted] == 0.0) {
      s[kStarted] = 1.0;
      start(a);
    }
    if (b.t > a.t) segment(a, b);
  }

  /// Whether a sample at time t would be a new one (no sample yet, or later than the last).
  static bool is_new(std::span<const double, kSize> s, double t) {
    return s[kSeen] == 0.0 || t > s[kPreviousT];
  }
  /// Whether the window has begun (start() was called).
  static bool started(std::span<const double, kSize> s) { return s[kStarted] != 0.0; }

 private:
  double from_;
  double to_;
};

}  // namespace tandem::blocks::metrics
