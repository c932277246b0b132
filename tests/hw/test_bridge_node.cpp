// tweezers-hw-bridge as a process between DDS and the emulator process: commands in,
// joint state out with the applied trace, estop latch, bad commands counted.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "common/clock.hpp"
#include "common/log.hpp"
#include "model/robot_model.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "tests/hw/emulator_process.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::hw::testing {
namespace {

constexpr std::size_t kWrist = 1;
using tweezers::test::test_domain;

class BridgeNodeTest : public ::testing::Test {
 protected:
  BridgeNodeTest()
      : bridge_({env_or_throw("TWEEZERS_BIN_DIR") + "/tweezers-hw-bridge", "--config",
                 env_or_throw("TWEEZERS_SOURCE_DIR") + "/config/services/hw_bridge.yaml",
                 "--controller-port", std::to_string(emu_.port()), "--domain",
                 std::to_string(test_domain()), "--camera-rate", "1000", "--log-level", "warn",
                 "--json"}),
        log_("test_hw_bridge_node", common::LogLevel::kWarn),
        node_({.name = "hw_test",
               .domain_id = test_domain(),
               .deadlines = {.camera_rate_hz = 1000.0}},
              log_),
        commands_(node_.make_writer<msgs::JointCommandPubSubType>(runtime::topics::kJointCommand,
                                                                  runtime::Role::kCommand)),
        estop_(node_.make_writer<msgs::EStopPubSubType>(runtime::topics::kEStop,
                                                        runtime::Role::kEvents)),
        states_(node_.make_reader<msgs::JointStatePubSubType>(runtime::topics::kJointState,
                                                              runtime::Role::kState)) {}

  ~BridgeNodeTest() override {
    bridge_.stop();
    emu_.stop();
    std::system("fastdds shm clean > /dev/null 2>&1");
  }

  // Publishes a velocity command every 2 ms (wrist at v) and keeps the newest state,
  // for ms milliseconds or until done() holds. Returns whether done() held: the timeouts
  // are generous because the machine is shared; nothing here asserts on speed.
  template <class Done>
  bool drive_until(Done done, double ms, double v, std::uint32_t hash = 0,
                   unsigned short count = 11) {
    if (hash == 0) hash = kHash;
    const std::uint64_t end = common::monotonic_ns() + static_cast<std::uint64_t>(ms * 1e6);
    while (common::monotonic_ns() < end) {
      if (done()) return true;
      msgs::JointCommand c;
      c.seq(++seq_);
      c.trace().frame_seq(seq_);
      c.trace().command_pub_ns(common::monotonic_ns());
      c.model_hash(hash);
      c.count(count);
      c.mode(msgs::COMMAND_VELOCITY);
      c.qdot_d()[kWrist] = v;
      c.grip_force(0.5);
      commands_.write(c);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      while (states_.take(state_)) ++states_seen_;
    }
    return done();
  }
  void drive(double ms, double v, std::uint32_t hash = 0, unsigned short count = 11) {
    drive_until([] { return false; }, ms, v, hash, count);
  }

  void send_estop(bool engage) {
    msgs::EStop e;
    e.engage(engage);
    e.seq(++seq_);
    e.stamp_ns(common::monotonic_ns());
    e.source("test");
    estop_.write(e);
  }

  std::string stop_bridge() {
    std::string out;
    bridge_.stop(&out);
    return out;
  }

  const std::uint32_t kHash = model::RobotModel::from_urdf_file(
                                  env_or_throw("TWEEZERS_SOURCE_DIR") + "/config/robot/hand.urdf")
                                  .model_hash();
  EmulatorProcess emu_;
  ChildProcess bridge_;
  common::Logger log_;
  runtime::Node node_;
  runtime::Writer<msgs::JointCommandPubSubType> commands_;
  runtime::Writer<msgs::EStopPubSubType> estop_;
  runtime::Reader<msgs::JointStatePubSubType> states_;
  msgs::JointState state_;
  std::uint64_t seq_ = 0;
  int states_seen_ = 0;
};

TEST_F(BridgeNodeTest, CommandsMoveTheJointAndStateCarriesTheAppliedTrace) {
  ASSERT_TRUE(commands_.wait_for_matched(1, std::chrono::seconds(10)));
  ASSERT_TRUE(states_.wait_for_matched(1, std::chrono::seconds(10)));
  // Until the joint has moved and states keep coming: how many states arrive while it
  // moves 0.05 rad depends on the machine's pace (2 in the sanitizer build), not the bridge.
  ASSERT_TRUE(
      drive_until([&] { return state_.q()[kWrist] > 0.05 && states_seen_ > 10; }, 5000, 1.0));
  EXPECT_GT(states_seen_, 10);
  EXPECT_EQ(state_.model_hash(), kHash);
  EXPECT_EQ(state_.count(), 11);
  EXPECT_NEAR(state_.qdot()[kWrist], 1.0, 1e-9);
  EXPECT_GT(state_.q()[kWrist], 0.05);
  const msgs::Trace& t = state_.last_applied();
  EXPECT_GT(t.frame_seq(), 0U);
  EXPECT_LE(t.frame_seq(), seq_);
  EXPECT_GE(t.applied_ns(), t.command_pub_ns());
  EXPECT_LT(t.applied_ns() - t.command_pub_ns(), 1'000'000'000U);
  EXPECT_GE(state_.stamp_ns(), t.applied_ns());
  const std::string out = stop_bridge();
  EXPECT_GT(EmulatorProcess::field(out, "cmd_accepted"), 10);
}

TEST_F(BridgeNodeTest, EstopHoldsUntilRearmed) {
  ASSERT_TRUE(estop_.wait_for_matched(1, std::chrono::seconds(10)));
  ASSERT_TRUE(states_.wait_for_matched(1, std::chrono::seconds(10)));
  ASSERT_TRUE(drive_until([&] { return state_.q()[kWrist] > 0.02; }, 5000, 1.0));
  send_estop(true);
  ASSERT_TRUE(drive_until([&] { return state_.qdot()[kWrist] == 0.0; }, 3000, 1.0));
  drive(20, 1.0);  // states already in flight
  const double held = state_.q()[kWrist];
  drive(200, 1.0);
  EXPECT_EQ(state_.q()[kWrist], held);
  EXPECT_EQ(state_.qdot()[kWrist], 0.0);
  send_estop(false);
  EXPECT_TRUE(drive_until([&] { return state_.q()[kWrist] > held + 0.05; }, 5000, 1.0));
  const std::string out = stop_bridge();
  EXPECT_EQ(EmulatorProcess::field(out, "estop_engaged"), 1);
  EXPECT_EQ(EmulatorProcess::field(out, "estop_rearmed"), 1);
  EXPECT_GT(EmulatorProcess::field(out, "cmd_ignored_estop"), 10);
}

TEST_F(BridgeNodeTest, CommandsForAnotherJointOrderAreRejected) {
  ASSERT_TRUE(commands_.wait_for_matched(1, std::chrono::seconds(10)));
  ASSERT_TRUE(states_.wait_for_matched(1, std::chrono::seconds(10)));
  drive(300, 1.0, kHash + 1);
  drive(300, 1.0, kHash, 10);
  drive(300, 1.0, kHash, 17);  // past MAX_JOINTS: dropped as malformed by the reader
  EXPECT_GT(states_seen_, 10);
  EXPECT_EQ(state_.q()[kWrist], 0.0);
  const std::string out = stop_bridge();
  EXPECT_GT(EmulatorProcess::field(out, "cmd_rejected_model_hash"), 0);
  EXPECT_GT(EmulatorProcess::field(out, "cmd_rejected_count"), 0);
  EXPECT_EQ(EmulatorProcess::field(out, "cmd_accepted"), 0);
}

}  // namespace
}  // namespace tweezers::hw::testing
