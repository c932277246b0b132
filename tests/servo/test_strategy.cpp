#include <gtest/gtest.h>

#include "services/servo/strategy.hpp"

namespace tweezers::servo {
namespace {

// A grain moving at (du, dv) px/s, one 2 ms frame per call; `reported` is the tracker's
// velocity (the strategy reads the positions, so it may be wrong).
class Track {
 public:
  ImagePoint next(double du, double dv, double reported_du, double reported_dv) {
    u_ += du * 0.002;
    v_ += dv * 0.002;
    ns_ += 2'000'000;
    return {true, u_, v_, reported_du, reported_dv};
  }
  ImagePoint next(double du, double dv) { return next(du, dv, du, dv); }
  std::uint64_t ns() const { return ns_; }

 private:
  double u_ = 600.0, v_ = 500.0;
  std::uint64_t ns_ = 1'000'000'000;
};

StrategyParams detect() {
  return {
      .fixed = Strategy::kNone, .detect_frames = 3, .vertical_speed = 200.0, .phase2_speed = 300.0};
}

// A grain released from rest in view: slow in its first frames, like one sliding on the
// table, but far above the table's row, so it is about to fall (the downward case).
TEST(Strategy, ASlowGrainClearOfTheTableIsFalling) {
  StrategyParams p = detect();
  p.air_row_px = 800.0;  // the tracks start at v = 500: above it
  StrategyLogic air(p);
  Track t;
  Strategy s = Strategy::kNone;
  for (int i = 0; i < 3; ++i) s = air.update(t.next(-10.0, 60.0), t.ns());
  EXPECT_EQ(s, Strategy::kDownward);
  // The same slow grain on the table's row (below the air row) slides: plane.
  p.air_row_px = 400.0;
  StrategyLogic table(p);
  Track t2;
  for (int i = 0; i < 3; ++i) s = table.update(t2.next(-10.0, 60.0), t2.ns());
  EXPECT_EQ(s, Strategy::kPlane);
  // Fast ones are decided by their speed wherever they are.
  p.air_row_px = 800.0;
  StrategyLogic up(p);
  Track t3;
  for (int i = 0; i < 3; ++i) s = up.update(t3.next(0.0, -2000.0), t3.ns());
  EXPECT_EQ(s, Strategy::kUpward);
}

TEST(Strategy, DetectsTheCaseFromTheFirstFrames) {
  StrategyLogic up(detect()), down(detect()), plane(detect());
  Track tu, td, tp;
  for (int i = 0; i < 2; ++i) {
    const ImagePoint a = tu.next(0.0, -2000.0);
    EXPECT_EQ(up.update(a, tu.ns()), Strategy::kNone);
    const ImagePoint b = td.next(0.0, 1500.0);
    down.update(b, td.ns());
    const ImagePoint c = tp.next(-800.0, 20.0);
    plane.update(c, tp.ns());
  }
  const ImagePoint a = tu.next(0.0, -2000.0);
  EXPECT_EQ(up.update(a, tu.ns()), Strategy::kUpward);
  const ImagePoint b = td.next(0.0, 1500.0);
  EXPECT_EQ(down.update(b, td.ns()), Strategy::kDownward);
  const ImagePoint c = tp.next(-800.0, 20.0);
  EXPECT_EQ(plane.update(c, tp.ns()), Strategy::kPlane);
  EXPECT_TRUE(down.servo_v());
  EXPECT_TRUE(plane.may_close());
}

TEST(Strategy, ReadsTheMotionFromPositionsNotTheFiltersVelocity) {
  // Seen in a trial: the tracker's filter restarting while the grain entered the view
  // reported dv 0, 0, -1100 for a grain rising at ~5500 px/s.
  StrategyLogic s(detect());
  Track t;
  const double reported[3] = {0.0, 0.0, -1100.0};
  Strategy got = Strategy::kNone;
  for (double r : reported) {
    const ImagePoint p = t.next(0.0, -5500.0, 0.0, r);
    got = s.update(p, t.ns());
  }
  EXPECT_EQ(got, Strategy::kUpward);
}

TEST(Strategy, InvalidFramesDoNotCount) {
  StrategyLogic s(detect());
  for (int i = 0; i < 10; ++i) s.update(ImagePoint{}, 1'000'000'000u + 2'000'000u * i);
  EXPECT_EQ(s.strategy(), Strategy::kNone);
  EXPECT_FALSE(s.may_close());
}

TEST(Strategy, UpwardSwitchesToPhaseTwoAtTheThresholdAndStays) {
  StrategyParams p = detect();
  p.fixed = Strategy::kUpward;
  StrategyLogic s(p);
  Track t;
  ImagePoint q = t.next(0.0, -2000.0);
  EXPECT_EQ(s.update(q, t.ns()), Strategy::kUpward);
  EXPECT_EQ(s.phase(), 1);
  EXPECT_FALSE(s.servo_v());
  EXPECT_FALSE(s.may_close());
  // The speed is measured over detect_frames frames: it must stay under the threshold
  // for that long.
  for (int i = 0; i < 4; ++i) {
    q = t.next(0.0, -301.0, 0.0, 0.0);  // the filter's 0 does not switch it
    s.update(q, t.ns());
  }
  EXPECT_EQ(s.phase(), 1);
  for (int i = 0; i < 3; ++i) {
    q = t.next(0.0, -299.0);
    s.update(q, t.ns());
  }
  EXPECT_EQ(s.phase(), 2);
  EXPECT_TRUE(s.servo_v());
  for (int i = 0; i < 5; ++i) {
    q = t.next(0.0, 900.0);  // falling again after the apex: no switching back
    s.update(q, t.ns());
  }
  EXPECT_EQ(s.phase(), 2);
  s.reset();
  EXPECT_EQ(s.phase(), 1);
}

}  // namespace
}  // namespace tweezers::servo
