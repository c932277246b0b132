#include <gtest/gtest.h>

#include "services/servo/freshness.hpp"

namespace tweezers::servo {
namespace {

TEST(Freshness, RefusesRepeatedOldAndFutureFrames) {
  Freshness f({.max_feature_age_ns = 5'000'000, .max_joint_age_ns = 3'000'000});
  const std::uint64_t now = 1'000'000'000;
  FeaturesIn feat;
  feat.frame_seq = 10;
  feat.exposure_ns = now - 1'000'000;
  JointStateIn js;
  js.stamp_ns = now - 500'000;
  EXPECT_EQ(f.check(feat, js, now), StepResult::kOk);
  EXPECT_EQ(f.check(feat, js, now), StepResult::kStaleFeatures);  // same seq
  feat.frame_seq = 9;
  EXPECT_EQ(f.check(feat, js, now), StepResult::kStaleFeatures);  // older seq
  feat.frame_seq = 11;
  feat.exposure_ns = now - 6'000'000;
  EXPECT_EQ(f.check(feat, js, now), StepResult::kStaleFeatures);  // too old
  feat.exposure_ns = now + 1;
  EXPECT_EQ(f.check(feat, js, now), StepResult::kStaleFeatures);  // from the future
  feat.exposure_ns = now - 1'000'000;
  js.stamp_ns = now - 4'000'000;
  EXPECT_EQ(f.check(feat, js, now), StepResult::kStaleJointState);
  js.stamp_ns = now;
  EXPECT_EQ(f.check(feat, js, now), StepResult::kOk);
}

}  // namespace
}  // namespace tweezers::servo
