#include <gtest/gtest.h>

#include "sim/world/lockstep.hpp"

namespace tweezers::sim {
namespace {

using State = LockstepGate::State;

TEST(Lockstep, MatchingCommandAnswersTheFrame) {
  LockstepGate g(50'000'000);
  EXPECT_EQ(g.poll(0), State::kIdle);
  g.frame_sent(7, 1000);
  EXPECT_EQ(g.poll(2000), State::kWaiting);
  EXPECT_FALSE(g.command_arrived(6));  // stale: from the frame before
  EXPECT_EQ(g.state(), State::kWaiting);
  EXPECT_TRUE(g.command_arrived(7));
  EXPECT_EQ(g.poll(3000), State::kAnswered);
  EXPECT_EQ(g.stale(), 1u);
  EXPECT_EQ(g.answered(), 1u);
  EXPECT_EQ(g.misses(), 0u);
}

TEST(Lockstep, TimeoutCountsOneMissPerFrame) {
  LockstepGate g(1000);
  g.frame_sent(1, 0);
  EXPECT_EQ(g.remaining_ns(400), 600u);
  EXPECT_EQ(g.poll(999), State::kWaiting);
  EXPECT_EQ(g.poll(1000), State::kTimedOut);
  EXPECT_EQ(g.poll(5000), State::kTimedOut);
  EXPECT_EQ(g.misses(), 1u);
  // The late answer no longer counts as an answer.
  EXPECT_FALSE(g.command_arrived(1));
  EXPECT_EQ(g.stale(), 1u);
  g.frame_sent(2, 6000);
  EXPECT_TRUE(g.command_arrived(2));
}

TEST(Lockstep, ADuplicateAnswerIsStale) {
  LockstepGate g(1000);
  g.frame_sent(3, 0);
  EXPECT_TRUE(g.command_arrived(3));
  EXPECT_FALSE(g.command_arrived(3));
  EXPECT_EQ(g.answered(), 1u);
  EXPECT_EQ(g.stale(), 1u);
}

TEST(Lockstep, ResetDropsTheWaitButKeepsCounters) {
  LockstepGate g(1000);
  g.frame_sent(3, 0);
  g.poll(2000);
  g.reset();
  EXPECT_EQ(g.state(), State::kIdle);
  EXPECT_EQ(g.misses(), 1u);
  EXPECT_EQ(g.remaining_ns(0), 0u);
}

}  // namespace
}  // namespace tweezers::sim
