// tweezers-hw-bridge as a process, fed velocity commands over DDS, while the emulator
// process stops answering (--silent-after: it still receives, and still moves for the
// commands it gets, but sends no state). The bridge must report the fault on
// system/diagnostics (lifecycle 3 = fault, controller_silent) and hold: the commands the
// controller receives from then on are holds and sparse probes, not motion, however
// many velocity commands keep coming over DDS.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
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
// Replies before the emulator goes silent: at the bridge's 1 kHz, ~5 s, which leaves a
// loaded machine time to match the DDS endpoints and move the joint first.
constexpr int kRepliesBeforeSilence = 5000;

// Commands the wrist to move, one velocity command every 2 ms, keeping the newest joint
// state and the bridge's latest diagnostics counters.
struct Driver {
  runtime::Writer<msgs::JointCommandPubSubType>& commands;
  runtime::Reader<msgs::JointStatePubSubType>& states;
  runtime::Reader<msgs::DiagnosticsPubSubType>& diagnostics;
  std::uint32_t model_hash = 0;
  std::map<std::string, std::uint64_t> bridge_counters;
  msgs::JointState state;
  std::uint64_t seq = 0;

  // Drives until done() or ms have passed; done()'s last answer.
  template <class Done>
  bool drive_until(Done done, double ms) {
    const std::uint64_t end = common::monotonic_ns() + static_cast<std::uint64_t>(ms * 1e6);
    while (common::monotonic_ns() < end) {
      if (done()) return true;
      msgs::JointCommand c;
      c.seq(++seq);
      c.trace().frame_seq(seq);
      c.trace().command_pub_ns(common::monotonic_ns());
      c.model_hash(model_hash);
      c.count(11);
      c.mode(msgs::COMMAND_VELOCITY);
      c.qdot_d()[kWrist] = 0.2;
      c.grip_force(0.5);
      commands.write(c);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      while (states.take(state)) {
      }
      msgs::Diagnostics d;
      while (diagnostics.take(d)) {
        if (std::string(d.node().c_str()) != "hw_bridge") continue;
        for (const auto& k : d.counters()) bridge_counters[k.name().c_str()] = k.value();
      }
    }
    return done();
  }
};

TEST(BridgeNode, SilentControllerIsReportedAndMotionIsHeld) {
  const int domain = tweezers::test::test_domain();
  EmulatorProcess emu({"--silent-after", std::to_string(kRepliesBeforeSilence)});
  ChildProcess bridge({env_or_throw("TWEEZERS_BIN_DIR") + "/tweezers-hw-bridge", "--config",
                       env_or_throw("TWEEZERS_SOURCE_DIR") + "/config/services/hw_bridge.yaml",
                       "--controller-port", std::to_string(emu.port()), "--domain",
                       std::to_string(domain), "--camera-rate", "1000", "--log-level", "warn",
                       "--json"});
  common::Logger log("test_hw_silent", common::LogLevel::kWarn);
  runtime::Node node(
      {.name = "hw_silent_test", .domain_id = domain, .deadlines = {.camera_rate_hz = 1000.0}},
      log);
  auto commands = node.make_writer<msgs::JointCommandPubSubType>(runtime::topics::kJointCommand,
                                                                 runtime::Role::kCommand);
  auto states = node.make_reader<msgs::JointStatePubSubType>(runtime::topics::kJointState,
                                                             runtime::Role::kState);
  auto diagnostics = node.make_reader<msgs::DiagnosticsPubSubType>(
      runtime::topics::kDiagnostics, runtime::Role::kDiagnostics, {.depth = 16});
  const std::uint32_t hash = model::RobotModel::from_urdf_file(env_or_throw("TWEEZERS_SOURCE_DIR") +
                                                               "/config/robot/hand.urdf")
                                 .model_hash();
  ASSERT_TRUE(commands.wait_for_matched(1, std::chrono::seconds(20)));
  ASSERT_TRUE(states.wait_for_matched(1, std::chrono::seconds(20)));

  Driver driver{commands, states, diagnostics, hash};
  const msgs::JointState& state = driver.state;
  auto& bridge_counters = driver.bridge_counters;
  const auto drive_until = [&driver](auto done, double ms) { return driver.drive_until(done, ms); };

  ASSERT_TRUE(drive_until([&] { return state.q()[kWrist] > 0.01; }, 4000))
      << "the joint did not move before the controller went silent";
  const std::uint64_t t_moving = common::monotonic_ns();
  // Diagnostics come once a second: fault is lifecycle 3.
  ASSERT_TRUE(drive_until([&] { return bridge_counters["lifecycle"] == 3; }, 20000))
      << "the bridge reported no fault on system/diagnostics";
  const std::uint64_t t_reported = common::monotonic_ns();
  // At least once: on a loaded machine a reply can also be 20 ms late before the real
  // silence, which the bridge rightly reports as one more.
  EXPECT_GE(bridge_counters["controller_silent"], 1u);
  // Keep commanding motion for a while: the bridge must not pass it on.
  drive_until([] { return false; }, 800);

  std::string bridge_out;
  bridge.stop(&bridge_out);
  const std::string emu_out = emu.stop();
  EXPECT_GE(EmulatorProcess::field(bridge_out, "controller_silent"), 1);
  const long long silenced = EmulatorProcess::field(emu_out, "silenced");
  const long long silent_motion = EmulatorProcess::field(emu_out, "silent_motion");
  const long long window_us = EmulatorProcess::field(emu_out, "silent_motion_window_us");
  ASSERT_GT(silenced, 0) << "the emulator never went silent";
  // Detection takes reply_timeout_ms (20 ms in hw_bridge.yaml) of 1 kHz commands; a late
  // loop on a loaded machine stretches it, hence the margin. After it, only holds.
  EXPECT_LT(window_us, 300'000) << "motion commands reached the silent controller for "
                                << window_us / 1000 << " ms";
  EXPECT_LT(silent_motion, 300);
  // At least 0.8 s of silence at 1 kHz would be 800 datagrams: probes with backoff instead.
  EXPECT_LT(silenced - silent_motion, 100);
  std::printf(
      "controller silent: motion commands after silence %lld (for %.1f ms), datagrams to the "
      "silent controller %lld; fault on diagnostics %.0f ms after the joint moved\n",
      silent_motion, static_cast<double>(window_us) / 1e3, silenced,
      static_cast<double>(t_reported - t_moving) / 1e6);
  std::system("fastdds shm clean > /dev/null 2>&1");
}

}  // namespace
}  // namespace tweezers::hw::testing
