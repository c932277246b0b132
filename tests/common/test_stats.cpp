// common/stats.hpp: nearest-rank percentiles and the Wilson interval of a success rate.
#include "common/stats.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace tweezers::common {
namespace {

TEST(Wilson, KnownValues) {
  // 8 of 10: the Wilson 95% interval is [0.490, 0.943].
  const Interval i = wilson_interval(8, 10);
  EXPECT_NEAR(i.low, 0.4902, 1e-3);
  EXPECT_NEAR(i.high, 0.9433, 1e-3);
  const Interval half = wilson_interval(5, 10);
  EXPECT_NEAR(half.low, 0.23659, 1e-5);
  EXPECT_NEAR(half.high, 0.76341, 1e-5);
}

TEST(Wilson, StaysInsideZeroToOneAtTheEnds) {
  const Interval all = wilson_interval(10, 10);
  EXPECT_NEAR(all.high, 1.0, 1e-12);
  EXPECT_NEAR(all.low, 0.7225, 1e-3);
  const Interval none = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.27753, 1e-5);
  const Interval empty = wilson_interval(0, 0);  // no trials: nothing known
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 1.0);
}

TEST(Wilson, NarrowsWithMoreTrialsAndWidensWithZ) {
  const Interval few = wilson_interval(5, 10), many = wilson_interval(500, 1000);
  EXPECT_LT(many.high - many.low, few.high - few.low);
  const Interval z99 = wilson_interval(5, 10, 2.5758293035489);
  EXPECT_LT(z99.low, few.low);
  EXPECT_GT(z99.high, few.high);
}

TEST(StatsSummary, NearestRankPercentiles) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  const Summary s = summarize(v);
  EXPECT_EQ(s.count, 100U);
  EXPECT_DOUBLE_EQ(s.p50, 50.0);
  EXPECT_DOUBLE_EQ(s.p99, 99.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
  EXPECT_EQ(summarize({}).count, 0U);
}

}  // namespace
}  // namespace tweezers::common
