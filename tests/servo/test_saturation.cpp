#include <gtest/gtest.h>

#include "services/servo/saturation.hpp"

namespace tweezers::servo {
namespace {

TEST(Saturation, ScalesTheWholeVectorToKeepDirection) {
  JointVec qdot(3), prev = JointVec::Zero(3), speed(3), accel(3);
  qdot << 4.0, -1.0, 0.5;
  speed << 2.0, 10.0, 10.0;
  accel = JointVec::Constant(3, 1e9);
  const JointVec wanted = qdot;
  const SaturationReport r = saturate(qdot, prev, speed, accel, 0.002);
  EXPECT_NEAR(r.velocity_scale, 0.5, 1e-12);
  EXPECT_NEAR(qdot(0), 2.0, 1e-12);
  // Parallel to what was asked: the cross terms vanish.
  EXPECT_NEAR(qdot(1) * wanted(0) - qdot(0) * wanted(1), 0.0, 1e-12);
  EXPECT_NEAR(qdot(2) * wanted(0) - qdot(0) * wanted(2), 0.0, 1e-12);
}

TEST(Saturation, LimitsAccelerationAlongTheChange) {
  JointVec qdot(2), prev(2), speed = JointVec::Constant(2, 100.0), accel(2);
  qdot << 10.0, 5.0;
  prev << 0.0, 0.0;
  accel << 1000.0, 1000.0;
  const SaturationReport r = saturate(qdot, prev, speed, accel, 0.002);  // 2 rad/s per step
  EXPECT_TRUE(r.saturated());
  EXPECT_NEAR(r.accel_scale, 0.2, 1e-12);
  EXPECT_NEAR(qdot(0), 2.0, 1e-12);
  EXPECT_NEAR(qdot(1), 1.0, 1e-12);  // still 2:1
}

TEST(Saturation, LeavesAnInLimitCommandAlone) {
  JointVec qdot(2), prev(2), speed = JointVec::Constant(2, 10.0),
                             accel = JointVec::Constant(2, 1e4);
  qdot << 1.0, -2.0;
  prev << 0.9, -1.9;
  const JointVec wanted = qdot;
  const SaturationReport r = saturate(qdot, prev, speed, accel, 0.002);
  EXPECT_FALSE(r.saturated());
  EXPECT_EQ(qdot, wanted);
}

}  // namespace
}  // namespace tweezers::servo
