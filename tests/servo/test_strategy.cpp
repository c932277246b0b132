#include <gtest/gtest.h>

#include "services/servo/strategy.hpp"

namespace tweezers::servo {
namespace {

ImagePoint moving(double du, double dv) {
  return {true, 600.0, 500.0, du, dv};
}

StrategyParams detect() {
  return {
      .fixed = Strategy::kNone, .detect_frames = 3, .vertical_speed = 200.0, .phase2_speed = 300.0};
}

TEST(Strategy, DetectsTheCaseFromTheFirstFrames) {
  StrategyLogic up(detect()), down(detect()), plane(detect());
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(up.update(moving(0.0, -2000.0)), Strategy::kNone);
    down.update(moving(0.0, 1500.0));
    plane.update(moving(-800.0, 20.0));
  }
  EXPECT_EQ(up.update(moving(0.0, -2000.0)), Strategy::kUpward);
  EXPECT_EQ(down.update(moving(0.0, 1500.0)), Strategy::kDownward);
  EXPECT_EQ(plane.update(moving(-800.0, 20.0)), Strategy::kPlane);
  EXPECT_TRUE(down.servo_v());
  EXPECT_TRUE(plane.may_close());
}

TEST(Strategy, InvalidFramesDoNotCount) {
  StrategyLogic s(detect());
  for (int i = 0; i < 10; ++i) s.update(ImagePoint{});
  EXPECT_EQ(s.strategy(), Strategy::kNone);
  EXPECT_FALSE(s.may_close());
}

TEST(Strategy, UpwardSwitchesToPhaseTwoAtTheThresholdAndStays) {
  StrategyParams p = detect();
  p.fixed = Strategy::kUpward;
  StrategyLogic s(p);
  EXPECT_EQ(s.update(moving(0.0, -2000.0)), Strategy::kUpward);
  EXPECT_EQ(s.phase(), 1);
  EXPECT_FALSE(s.servo_v());
  EXPECT_FALSE(s.may_close());
  s.update(moving(0.0, -301.0));
  EXPECT_EQ(s.phase(), 1);
  s.update(moving(0.0, -299.0));
  EXPECT_EQ(s.phase(), 2);
  EXPECT_TRUE(s.servo_v());
  s.update(moving(0.0, 900.0));  // falling again after the apex: no switching back
  EXPECT_EQ(s.phase(), 2);
  s.reset();
  EXPECT_EQ(s.phase(), 1);
}

}  // namespace
}  // namespace tweezers::servo
