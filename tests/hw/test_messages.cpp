// The node's DDS <-> plain-data mapping.
#include <gtest/gtest.h>

#include "hw/bridge/messages.hpp"

namespace tweezers::hw::bridge {
namespace {

TEST(Messages, JointCommandToInput) {
  msgs::JointCommand c;
  c.seq(42);
  c.trace().command_pub_ns(1234);
  c.trace().exposure_ns(1000);
  c.model_hash(0xABCD);
  c.count(3);
  c.mode(msgs::COMMAND_POSITION);
  c.q_d()[2] = 0.5;
  c.qdot_d()[1] = -1.5;
  c.q_d()[5] = 9.0;  // past count: not carried
  c.grip_force(2.5);
  c.close(true);
  safety::CommandInput in;
  in.q_d[7] = 3.0;  // stale scratch must be cleared
  to_command_input(c, in);
  EXPECT_EQ(in.seq, 42U);
  EXPECT_EQ(in.stamp_ns, 1234U);  // the age is the servo's publish time, not exposure
  EXPECT_EQ(in.model_hash, 0xABCDU);
  EXPECT_EQ(in.count, 3U);
  EXPECT_EQ(in.mode, 2);
  EXPECT_EQ(in.q_d[2], 0.5);
  EXPECT_EQ(in.qdot_d[1], -1.5);
  EXPECT_EQ(in.q_d[5], 0.0);
  EXPECT_EQ(in.q_d[7], 0.0);
  EXPECT_EQ(in.grip_force, 2.5);
  EXPECT_TRUE(in.close);
  c.count(40);  // a bad count reaches the supervisor unchanged, to be rejected there
  to_command_input(c, in);
  EXPECT_EQ(in.count, 40U);
  // The mode is an unsigned field: one past CommandMode, or one that would wrap into the
  // range as an int, becomes -1 for the supervisor to reject.
  for (const std::uint32_t bad : {3u, 0x80000001u, 0xFFFFFFFFu}) {
    c.mode(bad);
    to_command_input(c, in);
    EXPECT_EQ(in.mode, -1) << bad;
  }
}

TEST(Messages, StateToJointState) {
  protocol::StateDatagram s;
  s.count = 2;
  s.model_hash = 0x77;
  s.q = {0.1, 0.2};
  s.qdot = {1.0, 2.0};
  s.effort = {3.0, 4.0};
  s.grip_opening = 0.01;
  s.grip_force = 0.4;
  s.stamp_ns = 999;  // the controller's clock: not used
  msgs::Trace t;
  t.frame_seq(5);
  t.applied_ns(700);
  msgs::JointState out;
  to_joint_state(s, 8, 800, t, out);
  EXPECT_EQ(out.seq(), 8U);
  EXPECT_EQ(out.stamp_ns(), 800U);
  EXPECT_EQ(out.model_hash(), 0x77U);
  EXPECT_EQ(out.count(), 2);
  EXPECT_EQ(out.q()[1], 0.2);
  EXPECT_EQ(out.qdot()[0], 1.0);
  EXPECT_EQ(out.effort()[1], 4.0);
  EXPECT_EQ(out.grip_opening(), 0.01);
  EXPECT_EQ(out.grip_force(), 0.4);
  EXPECT_EQ(out.last_applied().frame_seq(), 5U);
  EXPECT_EQ(out.last_applied().applied_ns(), 700U);
}

}  // namespace
}  // namespace tweezers::hw::bridge
