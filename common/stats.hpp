#pragma once
// Latency and timing summaries, and the confidence interval of a success rate. Samples
// are stored (reserved up front by the caller) and sorted once when summarised, so
// percentiles are exact, not estimated.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace tweezers::common {

struct Summary {
  std::size_t count = 0;
  double mean = 0.0;
  double p50 = 0.0;
  double p95 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
  double min = 0.0;
};

// Nearest-rank percentile of already-sorted values; q in [0, 1].
inline double percentile_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double rank = std::ceil(q * static_cast<double>(sorted.size()));
  const std::size_t index = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return sorted[std::min(index, sorted.size() - 1)];
}

inline Summary summarize(std::vector<double> values) {
  Summary s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  s.p50 = percentile_sorted(values, 0.50);
  s.p95 = percentile_sorted(values, 0.95);
  s.p99 = percentile_sorted(values, 0.99);
  s.max = values.back();
  s.min = values.front();
  return s;
}

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

// Wilson score interval for k successes in n trials at z (1.96: 95%); {0, 1} for n = 0.
// Well behaved at k = 0 and k = n, unlike the normal approximation. The trial runner's
// success rates and the study's (and its paired differences) all use this one.
inline Interval wilson_interval(std::size_t k, std::size_t n, double z = 1.959963984540054) {
  if (n == 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / (1.0 + z2 / nn);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace tweezers::common
