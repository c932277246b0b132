#include "services/study/paired_stats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tweezers::study {

PairCounts count_pairs(const std::vector<bool>& variant, const std::vector<bool>& baseline) {
  if (variant.size() != baseline.size())
    throw std::invalid_argument("paired outcomes of different lengths");
  PairCounts c;
  for (std::size_t i = 0; i < variant.size(); ++i) {
    if (variant[i] && baseline[i])
      ++c.both;
    else if (variant[i])
      ++c.variant_only;
    else if (baseline[i])
      ++c.baseline_only;
    else
      ++c.neither;
  }
  return c;
}

double mcnemar_exact_p(std::size_t b, std::size_t c) {
  const std::size_t m = b + c;
  if (m == 0) return 1.0;
  const std::size_t k = std::min(b, c);
  // P(X <= k) for X ~ Bin(m, 1/2), summed in logs so large m does not overflow.
  double tail = 0.0;
  for (std::size_t i = 0; i <= k; ++i) {
    const double log_term =
        std::lgamma(static_cast<double>(m) + 1.0) - std::lgamma(static_cast<double>(i) + 1.0) -
        std::lgamma(static_cast<double>(m - i) + 1.0) - static_cast<double>(m) * std::log(2.0);
    tail += std::exp(log_term);
  }
  return std::min(1.0, 2.0 * tail);
}

PairedDifference paired_difference(const PairCounts& c) {
  PairedDifference d;
  const std::size_t n = c.n();
  if (n == 0) return {0.0, {-1.0, 1.0}, 1.0};
  const double nn = static_cast<double>(n);
  const std::size_t k1 = c.both + c.variant_only;   // variant successes
  const std::size_t k2 = c.both + c.baseline_only;  // baseline successes
  const double p1 = static_cast<double>(k1) / nn, p2 = static_cast<double>(k2) / nn;
  const Interval w1 = common::wilson_interval(k1, n), w2 = common::wilson_interval(k2, n);
  const double a = static_cast<double>(c.both), b = static_cast<double>(c.variant_only);
  const double cc = static_cast<double>(c.baseline_only), dd = static_cast<double>(c.neither);
  const double denom = (a + b) * (cc + dd) * (a + cc) * (b + dd);
  const double phi = denom > 0.0 ? (a * dd - b * cc) / std::sqrt(denom) : 0.0;
  d.difference = p1 - p2;
  const double dl1 = p1 - w1.low, du1 = w1.high - p1, dl2 = p2 - w2.low, du2 = w2.high - p2;
  d.ci95.low =
      d.difference - std::sqrt(std::max(0.0, dl1 * dl1 - 2.0 * phi * dl1 * du2 + du2 * du2));
  d.ci95.high =
      d.difference + std::sqrt(std::max(0.0, du1 * du1 - 2.0 * phi * du1 * dl2 + dl2 * dl2));
  d.ci95.low = std::max(-1.0, d.ci95.low);
  d.ci95.high = std::min(1.0, d.ci95.high);
  d.mcnemar_p = mcnemar_exact_p(c.variant_only, c.baseline_only);
  return d;
}

}  // namespace tweezers::study
