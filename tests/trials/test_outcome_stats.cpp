#include <gtest/gtest.h>

#include <set>

#include "services/trials/outcome_stats.hpp"
#include "services/trials/report.hpp"

using namespace tweezers::trials;

TEST(Summary, CountsOutcomesAndTimeToGrasp) {
  std::vector<TrialRecord> r = {{1, 0, Outcome::kGrasped, 0.100, 1.0},
                                {2, 0, Outcome::kGrasped, 0.120, 1.0},
                                {3, 0, Outcome::kFlipped, -1.0, 1.0},
                                {4, 0, Outcome::kTimeout, -1.0, 1.0}};
  const auto s = summarize_trials("upward", r, 3, {100.0, 200.0, 300.0}, 2.0);
  EXPECT_EQ(s.trials, 4u);
  EXPECT_EQ(s.grasped, 2u);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.5);
  EXPECT_EQ(s.outcomes[static_cast<int>(Outcome::kFlipped)], 1u);
  EXPECT_EQ(s.outcomes[static_cast<int>(Outcome::kTimeout)], 1u);
  EXPECT_NEAR(s.time_to_grasp_ms.p50, 100.0, 1e-9);
  EXPECT_EQ(s.deadline_misses, 3u);
  EXPECT_DOUBLE_EQ(s.trials_per_second, 2.0);
  const std::string table = format_table({s});
  EXPECT_NE(table.find("flipped=1"), std::string::npos) << table;
  EXPECT_NE(table.find("50.0%"), std::string::npos) << table;
}

TEST(Seeds, ReproducibleAndDistinct) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t s = 0; s < 3; ++s) {
    for (std::uint64_t i = 0; i < 200; ++i) seen.insert(trial_seed(42, s, i));
  }
  EXPECT_EQ(seen.size(), 600u);
  EXPECT_EQ(trial_seed(42, 1, 7), trial_seed(42, 1, 7));
  EXPECT_NE(trial_seed(42, 1, 7), trial_seed(43, 1, 7));
}
