// The lockstep protocol with plain numbers: the driver's image clock, start handshake,
// gate and first-frame repeats, and the followers' trial and repeat rules, including one
// exchange of frames between a driver and a follower.
#include <gtest/gtest.h>

#include <cstdint>

#include "runtime/lockstep_clock.hpp"

namespace tweezers::runtime {
namespace {

using State = LockstepClock::State;
using Timeout = LockstepClock::Timeout;

LockstepClock with_timeout(std::uint64_t timeout_ns) {
  return LockstepClock({.timeout_ns = timeout_ns});
}

TEST(LockstepClock, FramesAreExposedOnePeriodApartFromTheBase) {
  LockstepClock c({}, 1'000'000);
  EXPECT_EQ(c.expose(2'000'000), 1'000'000u);
  EXPECT_EQ(c.expose(2'000'000), 3'000'000u);
  EXPECT_EQ(c.last_exposure_ns(), 3'000'000u);
  // A trial's start does not move the grid: the next frame is one period on.
  c.start_trial(9);
  EXPECT_EQ(c.expose(4'000'000), 5'000'000u);
}

TEST(LockstepClock, ATrialStartsOnItsOwnPeersStatusOnly) {
  LockstepClock c;
  c.start_trial(4);
  EXPECT_FALSE(c.peer_ready(3));  // the previous trial's status
  EXPECT_TRUE(c.peer_ready(4));
  EXPECT_EQ(c.trial_id(), 4u);
}

TEST(LockstepClock, MatchingCommandAnswersTheFrame) {
  LockstepClock g = with_timeout(50'000'000);
  EXPECT_EQ(g.poll(0), State::kIdle);
  g.frame_sent(7, 1000);
  EXPECT_EQ(g.poll(2000), State::kWaiting);
  EXPECT_FALSE(g.command_arrived(6));  // stale: from the frame before
  EXPECT_EQ(g.state(), State::kWaiting);
  EXPECT_TRUE(g.command_arrived(7));
  EXPECT_EQ(g.poll(3000), State::kAnswered);
  EXPECT_EQ(g.stale(), 1u);
  EXPECT_EQ(g.answered_commands(), 1u);
  EXPECT_EQ(g.misses(), 0u);
}

TEST(LockstepClock, TimeoutCountsOneMissPerFrame) {
  LockstepClock g = with_timeout(1000);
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

TEST(LockstepClock, ADuplicateAnswerIsStale) {
  LockstepClock g = with_timeout(1000);
  g.frame_sent(3, 0);
  EXPECT_TRUE(g.command_arrived(3));
  EXPECT_FALSE(g.command_arrived(3));
  EXPECT_EQ(g.answered_commands(), 1u);
  EXPECT_EQ(g.stale(), 1u);
}

TEST(LockstepClock, ResetDropsTheWaitButKeepsCounters) {
  LockstepClock g = with_timeout(1000);
  g.frame_sent(3, 0);
  g.poll(2000);
  g.reset();
  EXPECT_EQ(g.state(), State::kIdle);
  EXPECT_EQ(g.misses(), 1u);
  EXPECT_EQ(g.remaining_ns(0), 0u);
}

TEST(LockstepClock, OnlyTheFirstFrameIsRepeatedAndOnlyAsOftenAsConfigured) {
  LockstepClock c({.timeout_ns = 1000, .first_frame_repeats = 2});
  c.start_trial(1);
  EXPECT_EQ(c.timed_out(0), Timeout::kRepeatFrame);
  EXPECT_EQ(c.timed_out(0), Timeout::kRepeatFrame);
  EXPECT_EQ(c.timed_out(0), Timeout::kMiss);
  EXPECT_EQ(c.timed_out(5), Timeout::kMiss);
  // The next trial may repeat its first frame again.
  c.start_trial(2);
  EXPECT_EQ(c.timed_out(0), Timeout::kRepeatFrame);
  EXPECT_EQ(c.timed_out(1), Timeout::kMiss);
}

TEST(LockstepClock, AFollowerResetsWhenTheFramesTrialChanges) {
  LockstepClock f;
  EXPECT_FALSE(f.follow(0));  // a camera's frames: no trial
  EXPECT_FALSE(f.following_a_trial());
  EXPECT_TRUE(f.follow(5));
  EXPECT_FALSE(f.follow(5));
  EXPECT_TRUE(f.following_a_trial());
  EXPECT_TRUE(f.follow(6));
  EXPECT_FALSE(f.follow(0));  // back to no trial: nothing to reset for
  EXPECT_FALSE(f.following_a_trial());
}

TEST(LockstepClock, AFollowerAnswersARepeatAgainOnlyWithinItsTrial) {
  LockstepClock f;
  f.follow(0);
  f.answered(10);
  EXPECT_FALSE(f.is_repeat(10)) << "a camera's frames are never repeats";
  f.follow(1);
  EXPECT_FALSE(f.is_repeat(10)) << "the last trial's frame is not this one's";
  f.answered(11);
  EXPECT_TRUE(f.is_repeat(11));
  EXPECT_FALSE(f.is_repeat(12));
  f.follow(2);
  EXPECT_FALSE(f.is_repeat(11));
}

TEST(LockstepClock, AJointStateGoesWithTheFrameItIsStampedWith) {
  EXPECT_TRUE(LockstepClock::state_matches(2000, 2000));
  EXPECT_TRUE(LockstepClock::state_matches(4000, 2000));
  EXPECT_FALSE(LockstepClock::state_matches(0, 2000));
}

// One trial of four frames between a driver and a follower: the first frame goes
// unanswered (a link still matching) and is sent again with its seq and stamp; the
// follower answers the copy again without counting a new frame; a late frame is a miss.
TEST(LockstepClock, ADriverAndAFollowerRunATrial) {
  const std::uint64_t period = 2'000'000;
  LockstepClock driver({.timeout_ns = 50'000'000}, 100);
  LockstepClock follower;
  driver.start_trial(1);
  ASSERT_TRUE(driver.peer_ready(1));
  std::uint64_t seq = 1, now = 0, measured = 0;
  const std::uint64_t first_exposure = driver.expose(period);
  driver.frame_sent(seq, now);
  // The follower's answer is lost; the frame times out and goes again.
  ASSERT_EQ(driver.poll(now += 50'000'000), State::kTimedOut);
  ASSERT_EQ(driver.timed_out(0), Timeout::kRepeatFrame);
  EXPECT_EQ(driver.last_exposure_ns(), first_exposure);
  driver.frame_sent(seq, now);
  for (int copy = 0; copy < 2; ++copy) {
    if (follower.follow(1)) measured = 0;
    if (!follower.is_repeat(seq)) {
      ++measured;
      follower.answered(seq);
    }
  }
  EXPECT_EQ(measured, 1u) << "the repeat was measured again";
  EXPECT_TRUE(driver.command_arrived(seq));
  for (std::uint64_t index = 1; index < 4; ++index) {
    const std::uint64_t exposure = driver.expose(period);
    EXPECT_EQ(exposure, first_exposure + index * period);
    driver.frame_sent(++seq, now += 1'000'000);
    follower.follow(1);
    ASSERT_FALSE(follower.is_repeat(seq));
    follower.answered(seq);
    if (index == 3) {
      ASSERT_EQ(driver.poll(now + 50'000'000), State::kTimedOut);
      EXPECT_EQ(driver.timed_out(index), Timeout::kMiss);
      EXPECT_FALSE(driver.command_arrived(seq)) << "a late answer is stale";
    } else {
      EXPECT_TRUE(driver.command_arrived(seq));
    }
  }
  EXPECT_EQ(driver.misses(), 2u);  // the first frame's timeout and the last frame's
  EXPECT_EQ(driver.answered_commands(), 3u);
  EXPECT_EQ(driver.stale(), 1u);
}

}  // namespace
}  // namespace tweezers::runtime
