#include "services/study/paired_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "services/study/seeds.hpp"
#include "services/trials/outcome_stats.hpp"

namespace ts = tweezers::study;

TEST(StudyStats, McNemarExactIsTheBinomialTail) {
  // 2 P(X <= 2), X ~ Bin(14, 1/2) = 2 (1 + 14 + 91) / 2^14.
  EXPECT_NEAR(ts::mcnemar_exact_p(12, 2), 212.0 / 16384.0, 1e-12);
  EXPECT_NEAR(ts::mcnemar_exact_p(2, 12), 212.0 / 16384.0, 1e-12);
  EXPECT_DOUBLE_EQ(ts::mcnemar_exact_p(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(ts::mcnemar_exact_p(3, 3), 1.0);  // capped at 1
  EXPECT_LT(ts::mcnemar_exact_p(0, 200), 1e-50);     // no overflow at large counts
}

TEST(StudyStats, NewcombePairedIntervalOnAWorkedExample) {
  // Both 36, variant only 12, baseline only 2, neither 0 (Newcombe's paired example
  // (a)): difference 0.2, interval from the published method-10 formula.
  ts::PairCounts c;
  c.both = 36;
  c.variant_only = 12;
  c.baseline_only = 2;
  c.neither = 0;
  const auto d = ts::paired_difference(c);
  EXPECT_NEAR(d.difference, 0.2, 1e-12);
  EXPECT_NEAR(d.ci95.low, 0.0569, 1e-4);
  EXPECT_NEAR(d.ci95.high, 0.3404, 1e-4);
  EXPECT_NEAR(d.mcnemar_p, 212.0 / 16384.0, 1e-12);
}

TEST(StudyStats, IdenticalOutcomesGiveNoDifference) {
  const std::vector<bool> same = {true, false, true, true};
  const auto c = ts::count_pairs(same, same);
  EXPECT_EQ(c.both, 3u);
  EXPECT_EQ(c.neither, 1u);
  const auto d = ts::paired_difference(c);
  EXPECT_DOUBLE_EQ(d.difference, 0.0);
  EXPECT_LT(d.ci95.low, 0.0);
  EXPECT_GT(d.ci95.high, 0.0);
  EXPECT_DOUBLE_EQ(d.mcnemar_p, 1.0);
  EXPECT_THROW(ts::count_pairs({true}, {true, false}), std::invalid_argument);
}

TEST(StudyStats, AllLostIsMinusOneWithinBounds) {
  ts::PairCounts c;
  c.baseline_only = 20;
  const auto d = ts::paired_difference(c);
  EXPECT_DOUBLE_EQ(d.difference, -1.0);
  EXPECT_GE(d.ci95.low, -1.0);
  // No correlation term (phi = 0 with an empty margin): -1 + sqrt(2) * Wilson(0, 20).high.
  EXPECT_NEAR(d.ci95.high, -1.0 + std::sqrt(2.0) * tweezers::common::wilson_interval(0, 20).high,
              1e-12);
  EXPECT_LT(d.ci95.high, -0.75);
}

TEST(StudySeeds, ShardsPartitionTheTrialsByIndex) {
  std::vector<int> seen(10, 0);
  for (int i = 0; i < 3; ++i)
    for (auto k : ts::shard_indexes(10, {i, 3})) ++seen[k];
  for (int s : seen) EXPECT_EQ(s, 1);
  EXPECT_EQ(ts::shard_indexes(10, {1, 3}), (std::vector<std::size_t>{1, 4, 7}));
  EXPECT_TRUE(ts::shard_indexes(2, {3, 4}).empty());
}

TEST(StudySeeds, ParseShardRefusesNonsense) {
  const auto s = ts::parse_shard("2/4");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  for (const char* bad : {"4/4", "-1/4", "1/0", "1", "a/b", "1/4x", ""})
    EXPECT_ANY_THROW(ts::parse_shard(bad)) << bad;
}

TEST(StudySeeds, SeedsAreTheTrialRunnersDerivation) {
  // The same splitmix64 mix as tweezers-trials, so a study's baseline cell
  // reruns with `tweezers-trials --seed S`; a change here breaks that pairing.
  for (std::uint64_t base : {1ULL, 4711ULL, ~0ULL})
    for (std::uint64_t s = 0; s < 3; ++s)
      for (std::uint64_t i = 0; i < 50; ++i)
        ASSERT_EQ(ts::trial_seed(base, s, i), tweezers::trials::trial_seed(base, s, i));
  EXPECT_NE(ts::trial_seed(4711, 0, 0), ts::trial_seed(4711, 0, 1));
}
