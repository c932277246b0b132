// Table I row by row and on its boundaries, and Eqs. 1-2.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model/contact.hpp"

namespace tweezers::model {
namespace {

// Binary-exact values, so the boundaries are hit exactly: F_t/mu_ts = 0.5, M_n/mu_rs = 2.
constexpr double kMuTs = 0.5;
constexpr double kMuRs = 0.25;  // [m]
constexpr double kFt = 0.25;
constexpr double kMn = 0.5;

ContactState at(double fn, double ft = kFt, double mn = kMn) {
  return classify_contact(ft, fn, mn, kMuTs, kMuRs);
}

TEST(TableI, SoftFingerWhenTheGripExceedsBothLimits) {
  EXPECT_EQ(at(3.0), ContactState::kSoftFinger);
}

TEST(TableI, PointWhenTheGripHoldsTheForceButNotTheMoment) {
  EXPECT_EQ(at(1.0), ContactState::kPoint);
}

TEST(TableI, SlidingWhenTheGripDoesNotHoldTheForce) {
  EXPECT_EQ(at(0.25), ContactState::kSliding);
  // Even with no moment at all.
  EXPECT_EQ(at(0.25, kFt, 0.0), ContactState::kSliding);
}

TEST(TableI, BoundarySoftFingerToPoint) {
  EXPECT_EQ(at(std::nextafter(2.0, 3.0)), ContactState::kSoftFinger);
  EXPECT_EQ(at(2.0), ContactState::kSliding);  // "otherwise": neither strict inequality holds
  EXPECT_EQ(at(std::nextafter(2.0, 0.0)), ContactState::kPoint);
}

TEST(TableI, BoundaryPointToSliding) {
  EXPECT_EQ(at(std::nextafter(0.5, 1.0)), ContactState::kPoint);
  EXPECT_EQ(at(0.5), ContactState::kSliding);
  EXPECT_EQ(at(std::nextafter(0.5, 0.0)), ContactState::kSliding);
}

TEST(TableI, WhenTheMomentLimitIsBelowTheForceLimitThereIsNoPointContact) {
  // M_n / mu_rs = 0.2 < F_t / mu_ts = 0.5: soft-finger above 0.5, sliding below.
  EXPECT_EQ(at(0.6, kFt, 0.05), ContactState::kSoftFinger);
  EXPECT_EQ(at(0.3, kFt, 0.05), ContactState::kSliding);
}

TEST(TableI, SignsOfForceAndMomentDoNotMatter) {
  EXPECT_EQ(at(1.0, -kFt, -kMn), ContactState::kPoint);
}

TEST(TableI, ARigidFingerHoldsNoMoment) {
  // mu_rs = 0: any moment turns the tool; with no moment it stays put.
  EXPECT_EQ(classify_contact(0.1, 1.0, 1e-6, kMuTs, 0.0), ContactState::kPoint);
  EXPECT_EQ(classify_contact(0.1, 1.0, 0.0, kMuTs, 0.0), ContactState::kSoftFinger);
}

TEST(TableI, NonFiniteInputIsSliding) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(classify_contact(nan, 1.0, 0.0, kMuTs, kMuRs), ContactState::kSliding);
  EXPECT_EQ(classify_contact(0.1, nan, 0.0, kMuTs, kMuRs), ContactState::kSliding);
  EXPECT_EQ(classify_contact(0.1, 1.0, 0.0, nan, kMuRs), ContactState::kSliding);
}

TEST(TableI, Names) {
  EXPECT_EQ(to_string(ContactState::kSoftFinger), "soft_finger");
  EXPECT_EQ(to_string(ContactState::kPoint), "point");
  EXPECT_EQ(to_string(ContactState::kSliding), "sliding");
}

TEST(Eq1, StickingFrictionEqualsTheLoadSlidingFrictionIsDynamic) {
  EXPECT_DOUBLE_EQ(friction_force(0.3, 1.0, 0.5, 0.4), 0.3);
  EXPECT_DOUBLE_EQ(friction_force(0.6, 1.0, 0.5, 0.4), 0.4);
  EXPECT_DOUBLE_EQ(friction_force(0.5, 1.0, 0.5, 0.4), 0.4);  // at the limit it slides
}

TEST(Eq2, StickingMomentEqualsTheLoadTurningMomentIsDynamic) {
  EXPECT_DOUBLE_EQ(friction_moment(0.001, 1.0, 0.002, 0.0015), 0.001);
  EXPECT_DOUBLE_EQ(friction_moment(0.003, 1.0, 0.002, 0.0015), 0.0015);
}

}  // namespace
}  // namespace tweezers::model
