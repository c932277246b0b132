#include <gtest/gtest.h>

#include "services/servo/grasp.hpp"

namespace tweezers::servo {
namespace {

constexpr std::uint64_t kMs = 1'000'000;

GraspParams params() {
  return {.timeout_s = 0.2,
          .lost_s = 0.01,
          .on_target_px = 5.0,
          .relative_speed_px_s = 200.0,
          .close_time_s = 0.05,
          .settle_speed = 0.01,
          .min_hold_gap = 0.004,
          .verify_time_s = 0.02,
          .hold_px = 8.0};
}

GraspInput on_target(std::uint64_t t, double gap) {
  return {.now_ns = t,
          .target_valid = true,
          .error_px = 1.0,
          .relative_speed = 50.0,
          .may_close = true,
          .grip_opening = gap};
}

TEST(Grasp, GoesThroughCloseAndVerifyToDone) {
  GraspMachine g(params());
  std::uint64_t t = 1000 * kMs;
  EXPECT_EQ(g.update({.now_ns = t, .grip_opening = 0.015}), GraspState::kWait);
  GraspInput far = on_target(t += 2 * kMs, 0.015);
  far.error_px = 50.0;
  EXPECT_EQ(g.update(far), GraspState::kApproach);
  EXPECT_EQ(g.update(on_target(t += 2 * kMs, 0.015)), GraspState::kClose);
  EXPECT_TRUE(g.closing());
  // The actuator lags a step: the gap not moving yet is not "closed".
  EXPECT_EQ(g.update(on_target(t += 2 * kMs, 0.015)), GraspState::kClose);
  EXPECT_EQ(g.update(on_target(t += 2 * kMs, 0.012)), GraspState::kClose);
  EXPECT_EQ(g.update(on_target(t += 2 * kMs, 0.010)), GraspState::kClose);
  EXPECT_EQ(g.update(on_target(t += 2 * kMs, 0.010)), GraspState::kVerify);  // on the grain
  for (int i = 0; i < 9; ++i)
    EXPECT_EQ(g.update(on_target(t += 2 * kMs, 0.010)), GraspState::kVerify);
  EXPECT_EQ(g.update(on_target(t += 2 * kMs, 0.010)), GraspState::kDone);
  EXPECT_STREQ(g.reason(), "");
}

TEST(Grasp, DoesNotCloseWhileTheStrategyForbidsOrTheSpeedIsHigh) {
  GraspMachine g(params());
  std::uint64_t t = 1000 * kMs;
  GraspInput in = on_target(t, 0.015);
  in.may_close = false;
  g.update(in);
  in.now_ns = t += 2 * kMs;
  EXPECT_EQ(g.update(in), GraspState::kApproach);
  in.may_close = true;
  in.relative_speed = 500.0;
  in.now_ns = t += 2 * kMs;
  EXPECT_EQ(g.update(in), GraspState::kApproach);
}

// The downward case closes ahead with its own tolerance for that frame (the error then
// is the one predicted at the arms' touch).
TEST(Grasp, AFrameMayCarryItsOwnClosingTolerance) {
  GraspMachine g(params());
  std::uint64_t t = 1000 * kMs;
  GraspInput in = on_target(t, 0.015);
  g.update(in);
  in.error_px = 9.0;  // outside the configured 5 px
  in.now_ns = t += 2 * kMs;
  EXPECT_EQ(g.update(in), GraspState::kApproach);
  in.on_target_px = 8.0;  // still outside
  in.now_ns = t += 2 * kMs;
  EXPECT_EQ(g.update(in), GraspState::kApproach);
  in.on_target_px = 10.0;
  in.now_ns = t += 2 * kMs;
  EXPECT_EQ(g.update(in), GraspState::kClose);
}

TEST(Grasp, FailsAfterTheTimeoutFromFirstSight) {
  GraspMachine g(params());
  std::uint64_t t = 1000 * kMs;
  GraspInput in = on_target(t, 0.015);
  in.error_px = 40.0;
  g.update(in);
  for (int i = 0; i < 100; ++i) {
    in.now_ns = t += 2 * kMs;
    g.update(in);
  }
  EXPECT_EQ(g.state(), GraspState::kApproach);  // exactly 200 ms: still allowed
  in.now_ns = t += 2 * kMs;
  EXPECT_EQ(g.update(in), GraspState::kFailed);
  EXPECT_STREQ(g.reason(), "timeout");
  g.reset();
  EXPECT_EQ(g.state(), GraspState::kWait);
}

TEST(Grasp, FailsWhenTheTargetIsLost) {
  GraspMachine g(params());
  std::uint64_t t = 1000 * kMs;
  GraspInput in = on_target(t, 0.015);
  in.error_px = 40.0;
  g.update(in);
  in.target_valid = false;
  in.now_ns = t += 8 * kMs;
  EXPECT_EQ(g.update(in), GraspState::kApproach);  // a short dropout is tolerated
  in.now_ns = t += 4 * kMs;
  EXPECT_EQ(g.update(in), GraspState::kFailed);
  EXPECT_STREQ(g.reason(), "target lost");
}

TEST(Grasp, FailsWhenTheTipsCloseOnNothing) {
  GraspMachine g(params());
  std::uint64_t t = 1000 * kMs;
  g.update(on_target(t, 0.015));
  g.update(on_target(t += 2 * kMs, 0.015));
  ASSERT_EQ(g.state(), GraspState::kClose);
  g.update(on_target(t += 2 * kMs, 0.008));
  EXPECT_EQ(g.update(on_target(t += 2 * kMs, 0.001)), GraspState::kFailed);
  EXPECT_STREQ(g.reason(), "closed on nothing");
}

TEST(Grasp, FailsWhenTheGrainSlipsDuringVerify) {
  GraspMachine g(params());
  std::uint64_t t = 1000 * kMs;
  g.update(on_target(t, 0.015));
  g.update(on_target(t += 2 * kMs, 0.015));
  g.update(on_target(t += 2 * kMs, 0.010));
  g.update(on_target(t += 2 * kMs, 0.010));
  ASSERT_EQ(g.state(), GraspState::kVerify);
  GraspInput slip = on_target(t += 2 * kMs, 0.010);
  slip.error_px = 12.0;
  EXPECT_EQ(g.update(slip), GraspState::kFailed);
  EXPECT_STREQ(g.reason(), "target slipped");
}

}  // namespace
}  // namespace tweezers::servo
