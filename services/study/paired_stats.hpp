#pragma once
// Success rates and paired differences between variants that ran the same trial seeds.
// Plain data in, plain data out.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/stats.hpp"

namespace tweezers::study {

using common::Interval;

// Two variants on the same n seeds: both succeeded, only the variant, only the
// baseline, neither.
struct PairCounts {
  std::size_t both = 0, variant_only = 0, baseline_only = 0, neither = 0;
  std::size_t n() const { return both + variant_only + baseline_only + neither; }
};
PairCounts count_pairs(const std::vector<bool>& variant, const std::vector<bool>& baseline);

struct PairedDifference {
  double difference = 0.0;  // variant's success rate minus the baseline's
  Interval ci95;            // Newcombe's hybrid score interval for paired proportions
  double mcnemar_p = 1.0;   // exact (binomial) McNemar test, two-sided
};
// Newcombe (1998), method 10: from the two Wilson intervals and the correlation of the
// pairs; unlike the Wald interval it stays inside [-1, 1] and behaves at 0 and n.
PairedDifference paired_difference(const PairCounts& c);

// Two-sided exact McNemar p-value: the discordant pairs are Binomial(b + c, 1/2) under
// no difference.
double mcnemar_exact_p(std::size_t b, std::size_t c);

}  // namespace tweezers::study
