#include <gtest/gtest.h>

#include <cmath>

#include "services/servo/gain.hpp"

namespace tweezers::servo {
namespace {

TEST(Eq10, FollowsTheFormulaAndClamps) {
  const Eq10Params p{.a = 0.01, .b = 4000.0, .k_min = 5.0, .k_max = 80.0};
  EXPECT_DOUBLE_EQ(eq10_gain(30.0, 4000.0, p), 30.0);
  EXPECT_DOUBLE_EQ(eq10_gain(30.0, 2500.0, p), 30.0 + 0.01 * 1500.0);
  EXPECT_DOUBLE_EQ(eq10_gain(30.0, 5000.0, p), 20.0);
  EXPECT_DOUBLE_EQ(eq10_gain(30.0, 0.0, p), 70.0);
  EXPECT_DOUBLE_EQ(eq10_gain(30.0, -1e6, p), 80.0);
  EXPECT_DOUBLE_EQ(eq10_gain(30.0, 1e6, p), 5.0);
}

TEST(ImageRateEstimator, MeasuresPixelsPerMetre) {
  ImageRateEstimator est({.min_motion = 1e-4, .smoothing = 1.0});
  EXPECT_FALSE(est.has_rate());
  est.update(100.0, 200.0, 0.0, 0.0, 0.0);
  est.update(100.1, 200.0, 0.00002, 0.0, 0.0);  // under min motion: ignored
  EXPECT_FALSE(est.has_rate());
  est.update(104.0, 203.0, 0.001, 0.0, 0.0);  // 5 px over 1 mm
  ASSERT_TRUE(est.has_rate());
  EXPECT_NEAR(est.rate(), 5000.0, 1e-6);
}

TEST(ImageRateEstimator, SmoothsASuddenChange) {
  ImageRateEstimator est({.min_motion = 1e-4, .smoothing = 0.5});
  est.update(0.0, 0.0, 0.0, 0.0, 0.0);
  est.update(4.0, 0.0, 0.001, 0.0, 0.0);  // 4000 px/m
  est.update(6.0, 0.0, 0.002, 0.0, 0.0);  // 2000 px/m sample
  EXPECT_NEAR(est.rate(), 3000.0, 1e-6);
}

TEST(DownwardGain, IsTheSmallestGainThatReachesToleranceInTime) {
  const DownwardGainParams p{.tolerance = 4.0, .time_left = 0.1, .k_min = 5.0, .k_max = 200.0};
  const double k = downward_gain(400.0, p);
  EXPECT_NEAR(k, std::log(100.0) / 0.1, 1e-9);
  EXPECT_NEAR(400.0 * std::exp(-k * 0.1), 4.0, 1e-9);
  EXPECT_DOUBLE_EQ(downward_gain(3.0, p), 5.0);
  EXPECT_DOUBLE_EQ(downward_gain(1e30, p), 200.0);
}

}  // namespace
}  // namespace tweezers::servo
