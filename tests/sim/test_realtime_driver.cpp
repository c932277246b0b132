// The real-time driver's plain rules (sim/node/realtime_driver.hpp): the tick clock for a
// camera rate, skipped ticks, stale commands.
#include <gtest/gtest.h>

#include "sim/node/realtime_driver.hpp"

namespace tweezers::sim {
namespace {

TEST(RealtimeDriver, AWholeNumberOfStateTicksPerFrame) {
  const TickClock c500 = tick_clock(500.0, 1000.0);
  EXPECT_EQ(c500.ticks_per_frame, 2);
  EXPECT_EQ(c500.tick_ns, 1'000'000u);
  const TickClock c300 = tick_clock(300.0, 1000.0);
  EXPECT_EQ(c300.ticks_per_frame, 3);
  EXPECT_DOUBLE_EQ(c300.tick_s, 1.0 / 900.0);
  EXPECT_EQ(c300.tick_ns, 1'111'111u);
  // A camera faster than the state rate: a state with every frame.
  const TickClock c2000 = tick_clock(2000.0, 1000.0);
  EXPECT_EQ(c2000.ticks_per_frame, 1);
  EXPECT_EQ(c2000.tick_ns, 500'000u);
}

TEST(RealtimeDriver, OnlyTicksLostByMoreThanATickAreSkipped) {
  const std::uint64_t tick = 1'000'000;
  EXPECT_EQ(ticks_to_skip(10'000'000, 10'000'000, tick), 0u);
  EXPECT_EQ(ticks_to_skip(10'900'000, 10'000'000, tick), 0u) << "late within a tick";
  EXPECT_EQ(ticks_to_skip(11'000'000, 10'000'000, tick), 0u);
  EXPECT_EQ(ticks_to_skip(11'500'000, 10'000'000, tick), 1u);
  EXPECT_EQ(ticks_to_skip(15'200'000, 10'000'000, tick), 5u);
  EXPECT_EQ(ticks_to_skip(9'000'000, 10'000'000, tick), 0u) << "early";
}

TEST(RealtimeDriver, OldOrOutOfOrderCommandsAreStale) {
  msgs::Trace applied;
  applied.frame_seq(20);
  msgs::JointCommand c;
  c.trace().frame_seq(21);
  c.trace().command_pub_ns(1'000'000'000);
  const std::uint64_t max_age = 50'000'000;
  EXPECT_FALSE(stale_in_realtime(c, applied, max_age, 1'010'000'000));
  EXPECT_FALSE(stale_in_realtime(c, applied, max_age, 1'050'000'000)) << "at the age limit";
  EXPECT_TRUE(stale_in_realtime(c, applied, max_age, 1'050'000'001)) << "written too long ago";
  c.trace().frame_seq(19);
  EXPECT_TRUE(stale_in_realtime(c, applied, max_age, 1'010'000'000)) << "an older frame's";
  c.trace().frame_seq(20);
  EXPECT_FALSE(stale_in_realtime(c, applied, max_age, 1'010'000'000)) << "the same frame's";
}

}  // namespace
}  // namespace tweezers::sim
