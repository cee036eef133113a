#include "tandem/embed/latency_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tandem {

LatencyHistogram::LatencyHistogram(int bins, std::int64_t bin_width_ns)
    : bin_width_ns_(bin_width_ns) {
  if (bins < 1 || bin_width_ns < 1)
    throw std::invalid_argument("a latency histogram needs at least one bin of positive width");
  counts_.assign(static_cast<std::size_t>(bins), 0);
}

void LatencyHistogram::record(std::int64_t latency_ns) {
  latency_ns = std::max<std::int64_t>(latency_ns, 0);
  ++count_;
  max_ns_ = std::max(max_ns_, latency_ns);
  const std::int64_t bin = latency_ns / bin_width_ns_;
  if (bin >= static_cast<std::int64_t>(counts_.size())) {
    ++overflow_;
  } else {
    ++counts_[static_cast<std::size_t>(bin)];
  }
}

void LatencyHistogram::clear() {
  std::fill(counts_.begin(), counts_.end(), 0);
  count_ = overflow_ = max_ns_ = 0;
}

double LatencyHistogram::percentile(double q) const {
  if (count_ == 0) return 0.0;
  q = std::clamp(q, 0.0, 1.0);
  // The rank of the sample sought, 1-based; at least the first.
  const auto rank = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::ceil(q * static_cast<double>(count_) - 1e-9)));
  std::int64_t seen = 0;
  for (std::size_t bin = 0; bin < counts_.size(); ++bin) {
    seen += counts_[bin];
    if (seen >= rank) {
      const std::int64_t upper = static_cast<std::int64_t>(bin + 1) * bin_width_ns_;
      return 1e-9 * static_cast<double>(std::min(upper, max_ns_));
    }
  }
  return max();  // in the overflow bin
}

}  // namespace tandem
