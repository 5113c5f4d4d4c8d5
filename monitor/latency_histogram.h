// Percentiles of a latency series in fixed memory (issue 8: the monitor must not grow with the
// run): log-spaced bins, each kBinRatio wide, from kLowestMs to kHighestMs.
//
//   percentile(p): nearest rank, k = ⌈p · n / 100⌉ (at least 1), of the values sorted ascending;
//     the bin holding the k-th value is reported by its geometric centre, clamped to the
//     smallest and largest value seen, so it is within √kBinRatio − 1 (0.25 %) of the exact
//     k-th value; the largest (k = n) is exact. Values below kLowestMs (and negative ones: two
//     hosts' clocks) count as the smallest value seen, values above kHighestMs as the largest;
//     non-finite values are not counted.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace rovsim {

class LatencyHistogram {
 public:
  static constexpr double kLowestMs = 1e-3;  // [ms] 1 µs
  static constexpr double kHighestMs = 1e5;  // [ms] 100 s
  static constexpr double kBinRatio = 1.005;

  LatencyHistogram();

  void add(double value_ms);
  std::uint64_t count() const { return count_; }
  // Empty when nothing was added.
  std::optional<double> percentile(double p) const;
  std::optional<double> max() const;

 private:
  std::vector<std::uint64_t> bins_;
  std::uint64_t below_ = 0;  // values < kLowestMs
  std::uint64_t above_ = 0;  // values >= kHighestMs
  std::uint64_t count_ = 0;
  double min_ = 0.0;
  double max_ = 0.0;
};

}  // namespace rovsim
