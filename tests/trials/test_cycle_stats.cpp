#include "services/trials/cycle_stats.hpp"

#include <gtest/gtest.h>

namespace tweezers::trials {
namespace {

// A frame written at t0 (us, > 0: a zero stamp means "not stamped"), its features +300,
// command +400, applied +450.
CycleStamps frame(std::uint64_t seq, std::uint64_t t0_us) {
  return {seq, 0, t0_us * 1000, (t0_us + 300) * 1000, (t0_us + 400) * 1000, (t0_us + 450) * 1000};
}

TEST(CycleStats, SplitsTheFrameCycleIntoStages) {
  CycleStats c;
  c.add(frame(1, 1), true);
  c.add(frame(2, 1001), false);
  c.add(frame(3, 2001), false);
  const CycleBreakdown b = c.summarize();
  EXPECT_EQ(b.tracker_us.count, 3u);
  EXPECT_DOUBLE_EQ(b.tracker_us.p50, 300.0);
  EXPECT_DOUBLE_EQ(b.servo_us.p50, 100.0);
  EXPECT_DOUBLE_EQ(b.command_us.p50, 50.0);
  ASSERT_EQ(b.cycle_us.count, 2u);
  EXPECT_DOUBLE_EQ(b.cycle_us.p50, 1000.0);
  EXPECT_DOUBLE_EQ(b.sim_us.p50, 550.0);  // applied at +450, next frame at +1000
}

TEST(CycleStats, DoesNotChainAcrossTrialsOrGaps) {
  CycleStats c;
  c.add(frame(1, 1), true);
  c.add(frame(2, 1001), false);
  c.add(frame(3, 900000), true);   // a new trial: the runner's pause is not a cycle
  c.add(frame(5, 901000), false);  // frame 4's stamps never reached the runner
  c.add(frame(6, 902000), false);
  const CycleBreakdown b = c.summarize();
  ASSERT_EQ(b.cycle_us.count, 2u);
  EXPECT_DOUBLE_EQ(b.cycle_us.max, 1000.0);
  EXPECT_EQ(b.tracker_us.count, 5u);
}

TEST(CycleStats, SkipsStagesWithMissingOrReversedStamps) {
  CycleStats c;
  CycleStamps s = frame(1, 1);
  s.features_pub_ns = 0;  // a hold command sent without features
  c.add(s, true);
  CycleStamps r = frame(2, 1001);
  r.applied_ns = r.command_pub_ns - 1;  // clocks of two hosts
  c.add(r, false);
  const CycleBreakdown b = c.summarize();
  EXPECT_EQ(b.tracker_us.count, 1u);
  EXPECT_EQ(b.servo_us.count, 1u);
  EXPECT_EQ(b.command_us.count, 1u);
  EXPECT_EQ(b.sim_us.count, 1u);
  EXPECT_TRUE(CycleStats().empty());
}

}  // namespace
}  // namespace tweezers::trials
