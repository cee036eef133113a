#pragma once
/// A histogram of latencies with fixed bins, for percentiles of a long run without storing the
/// samples: recording one does not allocate, so it may be called in the step loop.

#include <cstdint>
#include <vector>

namespace tandem {

/// Counts latencies in `bins` bins of `bin_width` ns each ([0, w), [w, 2w), ...) and one
/// overflow bin for those of bins * bin_width ns and more; keeps the exact maximum. A
/// percentile is the upper edge of the bin it falls in, so it is exact to one bin width (1 µs by
/// default) below the overflow, and the maximum when it falls in the overflow bin.
class LatencyHistogram {
 public:
  /// Allocates the bins: `bins` bins of `bin_width_ns` ns (default 10 000 bins of 1 µs, to 10 ms).
  explicit LatencyHistogram(int bins = 10000, std::int64_t bin_width_ns = 1000);

  /// Adds one latency, ns (a negative one counts as 0).
  void record(std::int64_t latency_ns);
  /// Forgets every sample (keeps the bins).
  void clear();

  /// Number of samples recorded.
  std::int64_t count() const { return count_; }
  /// Samples at or beyond the last bin's upper edge (bins * bin width).
  std::int64_t overflow() const { return overflow_; }
  /// Largest latency recorded, s (0 without samples).
  double max() const { return 1e-9 * static_cast<double>(max_ns_); }
  /// The latency below which a fraction `q` (in [0, 1]) of the samples lie, s: the upper edge of
  /// the bin holding the ceil(q * count)-th smallest sample, at most max(); 0 without samples.
  double percentile(double q) const;

 private:
  std::vector<std::int64_t> counts_;
  std::int64_t bin_width_ns_;
  std::int64_t count_ = 0;
  std::int64_t overflow_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace tandem
