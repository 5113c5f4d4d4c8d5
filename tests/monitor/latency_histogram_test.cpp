#include "monitor/latency_histogram.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// Nearest rank of the exact values: the k-th smallest, k = ⌈p · n / 100⌉.
double exact_percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p * values.size() / 100.0));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

// 100 000 latencies spread like a loop's (log-normal around 0.5 ms with a tail): every
// percentile is within 0.25 % of the exact one (0.3 % with the rounding of the bins' edges).
TEST(LatencyHistogramTest, PercentilesAreWithinAQuarterPercentOfExact) {
  std::mt19937 rng(7);
  std::lognormal_distribution<double> spread(std::log(0.5), 0.8);
  std::vector<double> values;
  LatencyHistogram histogram;
  for (int k = 0; k < 100000; ++k) {
    values.push_back(spread(rng));
    histogram.add(values.back());
  }
  EXPECT_EQ(histogram.count(), values.size());
  for (double p : {1.0, 10.0, 50.0, 90.0, 99.0, 99.9}) {
    const double exact = exact_percentile(values, p);
    EXPECT_NEAR(*histogram.percentile(p), exact, 0.003 * exact) << "p" << p;
  }
  EXPECT_EQ(*histogram.max(), *std::max_element(values.begin(), values.end()));
}

// Below 1 µs (and negative, from two hosts' clocks) counts as the smallest value seen, beyond
// 100 s as the largest; min and max stay exact; a single value is reported exactly.
TEST(LatencyHistogramTest, ValuesOutsideTheBinsAreTheExtremes) {
  LatencyHistogram histogram;
  EXPECT_FALSE(histogram.percentile(50.0).has_value());
  EXPECT_FALSE(histogram.max().has_value());
  histogram.add(0.7);
  EXPECT_EQ(*histogram.percentile(50.0), 0.7);
  histogram.add(-2.0);
  histogram.add(5e5);
  EXPECT_EQ(*histogram.percentile(1.0), -2.0);
  EXPECT_NEAR(*histogram.percentile(50.0), 0.7, 0.003 * 0.7);
  EXPECT_EQ(*histogram.percentile(99.0), 5e5);
  EXPECT_EQ(*histogram.max(), 5e5);
  histogram.add(std::nan(""));
  histogram.add(std::numeric_limits<double>::infinity());
  EXPECT_EQ(histogram.count(), 3u);
}

// The largest value is reported exactly wherever it falls in its bin.
TEST(LatencyHistogramTest, TopRankIsTheExactMaximum) {
  LatencyHistogram histogram;
  histogram.add(0.5);
  histogram.add(2.0);  // in the upper half of its bin: the bin's centre would be 1.9952
  EXPECT_EQ(*histogram.percentile(99.0), 2.0);
  EXPECT_EQ(*histogram.percentile(100.0), 2.0);
}

}  // namespace
}  // namespace rovsim
