// The hot path's types must stay bounded and plain: Fast DDS 2.9 sends a type by
// data-sharing only when it is bounded, and lends samples only when it is plain.
// fastddsgen 2.3 decides both from the IDL (an enum member is enough to lose them), and
// losing them costs no error, only a copy, a serialisation and a transport thread per hop.
#include <gtest/gtest.h>

#include "msgs/tweezersPubSubTypes.h"

namespace msgs = tweezers::msgs;

template <class T>
void expect_bounded_and_plain(const char* name) {
  T type;
  EXPECT_TRUE(type.is_bounded()) << name << " is not bounded: it would not use data-sharing";
  EXPECT_TRUE(type.is_plain()) << name << " is not plain: it could not be loaned";
  EXPECT_FALSE(type.m_isGetKeyDefined) << name << " is keyed: data-sharing needs keyless types";
}

TEST(HotPathTypes, AreBoundedPlainAndKeyless) {
  expect_bounded_and_plain<msgs::FramePubSubType>("Frame");
  expect_bounded_and_plain<msgs::FeaturesPubSubType>("Features");
  expect_bounded_and_plain<msgs::JointStatePubSubType>("JointState");
  expect_bounded_and_plain<msgs::JointCommandPubSubType>("JointCommand");
}
