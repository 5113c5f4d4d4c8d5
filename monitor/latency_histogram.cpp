#include "monitor/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace rovsim {

namespace {

const double kLogRatio = std::log(LatencyHistogram::kBinRatio);
const std::size_t kBins = static_cast<std::size_t>(
    std::ceil(std::log(LatencyHistogram::kHighestMs / LatencyHistogram::kLowestMs) / kLogRatio));

}  // namespace

LatencyHistogram::LatencyHistogram() : bins_(kBins, 0) {}

void LatencyHistogram::add(double value_ms) {
  if (!std::isfinite(value_ms)) return;
  min_ = count_ == 0 ? value_ms : std::min(min_, value_ms);
  max_ = count_ == 0 ? value_ms : std::max(max_, value_ms);
  ++count_;
  if (value_ms < kLowestMs) {
    ++below_;
    return;
  }
  const auto bin = static_cast<std::size_t>(std::log(value_ms / kLowestMs) / kLogRatio);
  if (bin >= bins_.size()) {
    ++above_;
    return;
  }
  ++bins_[bin];
}

std::optional<double> LatencyHistogram::percentile(double p) const {
  if (count_ == 0) return std::nullopt;
  const auto rank = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(count_) / 100.0));
  const std::uint64_t k = std::clamp<std::uint64_t>(rank, 1, count_);
  if (k == count_) return max_;  // the largest value, exact
  std::uint64_t seen = below_;
  if (k <= seen) return min_;
  for (std::size_t bin = 0; bin < bins_.size(); ++bin) {
    seen += bins_[bin];
    if (k <= seen) {
      const double centre = kLowestMs * std::exp((static_cast<double>(bin) + 0.5) * kLogRatio);
      return std::clamp(centre, min_, max_);
    }
  }
  return max_;  // among the values above kHighestMs
}

std::optional<double> LatencyHistogram::max() const {
  if (count_ == 0) return std::nullopt;
  return max_;
}

}  // namespace rovsim
