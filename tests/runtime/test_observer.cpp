#include <gtest/gtest.h>

#include "runtime/observer.hpp"

namespace rt = tweezers::runtime;
namespace topics = tweezers::runtime::topics;

TEST(ObserverOverrides, FramesByDataSharingTheRestByTheTransport) {
  EXPECT_FALSE(rt::observer_overrides(topics::kFrame, rt::Role::kFrames, false, true).data_sharing);
  const auto state = rt::observer_overrides(topics::kJointState, rt::Role::kState, false, true);
  ASSERT_TRUE(state.data_sharing);
  EXPECT_FALSE(*state.data_sharing);
}

TEST(ObserverOverrides, BestEffortOnReliableRolesUnlessEverySampleIsWanted) {
  const auto command =
      rt::observer_overrides(topics::kJointCommand, rt::Role::kCommand, false, true);
  ASSERT_TRUE(command.reliable);
  EXPECT_FALSE(*command.reliable);
  EXPECT_FALSE(rt::observer_overrides(topics::kGroundTruth, rt::Role::kStatus, true, true).reliable)
      << "every_sample keeps the role's reliability";
  EXPECT_FALSE(rt::observer_overrides(topics::kTrial, rt::Role::kEvents, false, true).reliable)
      << "events stay as their profile says";
}

TEST(ObserverOverrides, LivelinessTrackingAsAsked) {
  EXPECT_EQ(
      rt::observer_overrides(topics::kFeatures, rt::Role::kFeatures, false, false).track_liveliness,
      std::optional<bool>(false));
  EXPECT_EQ(
      rt::observer_overrides(topics::kFeatures, rt::Role::kFeatures, false, true).track_liveliness,
      std::optional<bool>(true));
}
