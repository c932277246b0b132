// EntityOverrides reach the DDS entity's QoS.
#include <gtest/gtest.h>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "tests/support/test_env.hpp"

namespace rt = tweezers::runtime;
namespace msgs = tweezers::msgs;

TEST(EntityOverrides, ReaderWithoutLivelinessTrackingRequestsAnInfiniteLease) {
  tweezers::common::Logger log("overrides-test");
  rt::Node node({.name = "overrides", .domain_id = tweezers::test::test_domain()}, log);
  auto tracked = node.make_reader<msgs::JointStatePubSubType>(
      rt::topics::kJointState, rt::Role::kState, {.track_liveliness = true});
  auto untracked = node.make_reader<msgs::GroundTruthPubSubType>(
      rt::topics::kGroundTruth, rt::Role::kStatus, {.track_liveliness = false});
  EXPECT_NE(tracked.native()->get_qos().liveliness().lease_duration,
            eprosima::fastrtps::c_TimeInfinite);
  EXPECT_EQ(untracked.native()->get_qos().liveliness().lease_duration,
            eprosima::fastrtps::c_TimeInfinite);
  // The rest of the role's profile is kept.
  EXPECT_EQ(untracked.native()->get_qos().reliability().kind,
            eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS);
}
