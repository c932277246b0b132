// The sim node on the lifecycle host with a real peer in the servo's place (DDS, the
// test's domain): in lockstep the trial starts on the servo's status, a frame waits for
// its command, an unanswered first frame comes again with its seq and stamp, a later one
// is a miss; in real time joint states stream between frames and a command applies at
// once. Covers the lockstep and real-time drivers, the tick publisher and the sequencer.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <thread>

#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/shutdown.hpp"
#include "runtime/trace_history.hpp"
#include "sim/node/sim_node.hpp"
#include "sim_node_fixture.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::sim {
namespace {

namespace rt = runtime;
using namespace std::chrono_literals;

// The servo's side of the sim's topics.
struct ServoPeer {
  ServoPeer(int domain, double camera_rate_hz)
      : log("sim-peer", common::LogLevel::kWarn),
        node({.name = "sim_peer",
              .domain_id = domain,
              .deadlines = {.camera_rate_hz = camera_rate_hz}},
             log),
        trials(
            node.make_writer<msgs::TrialControlPubSubType>(rt::topics::kTrial, rt::Role::kEvents)),
        status(node.make_writer<msgs::ServoStatusPubSubType>(
            rt::topics::kServoStatus, rt::Role::kStatus, {.depth = rt::kTrialHistoryDepth})),
        commands(node.make_writer<msgs::JointCommandPubSubType>(rt::topics::kJointCommand,
                                                                rt::Role::kCommand)),
        frames(node.make_reader<msgs::FramePubSubType>(rt::topics::kFrame, rt::Role::kFrames)),
        states(node.make_reader<msgs::JointStatePubSubType>(rt::topics::kJointState,
                                                            rt::Role::kState)) {}

  bool matched() {
    return trials.wait_for_matched(1, 10s) && status.wait_for_matched(1, 10s) &&
           commands.wait_for_matched(1, 10s) && frames.wait_for_matched(1, 10s) &&
           states.wait_for_matched(1, 10s);
  }
  void start(std::uint64_t trial, std::uint64_t seed) {
    trials.write(testing::trial_start(trial, "plane_slide", seed));
    msgs::ServoStatus s;
    s.trial_id(trial);
    status.write(s);
  }
  // The next frame within timeout, or none.
  bool next_frame(msgs::Frame& f, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (frames.take(f)) return true;
      frames.wait(10ms);
    }
    return false;
  }
  void answer(const model::RobotModel& robot, std::uint64_t frame_seq, std::uint64_t pub_ns) {
    msgs::JointCommand c;
    c.model_hash(robot.model_hash());
    c.count(static_cast<std::uint16_t>(robot.num_actuated()));
    c.mode(msgs::COMMAND_HOLD);
    c.grip_force(1.0);
    c.trace().frame_seq(frame_seq);
    c.trace().command_pub_ns(pub_ns);
    commands.write(c);
  }

  common::Logger log;
  rt::Node node;
  rt::Writer<msgs::TrialControlPubSubType> trials;
  rt::Writer<msgs::ServoStatusPubSubType> status;
  rt::Writer<msgs::JointCommandPubSubType> commands;
  rt::Reader<msgs::FramePubSubType> frames;
  rt::Reader<msgs::JointStatePubSubType> states;
};

// Runs the sim node in a thread until the test ends.
struct SimThread {
  SimThread(const SimConfig& config, int domain, double camera_rate_hz)
      : log("sim", common::LogLevel::kWarn), thread([this, config, domain, camera_rate_hz] {
          try {
            rt::NodeOptions options{.name = "sim", .domain_id = domain};
            options.deadlines.camera_rate_hz = camera_rate_hz;
            run_sim_node(config, options, log, shutdown);
          } catch (const std::exception& e) {
            ADD_FAILURE() << "the sim node failed: " << e.what();
          }
        }) {}
  ~SimThread() {
    shutdown.request();
    thread.join();
  }
  rt::ShutdownSignal shutdown;
  common::Logger log;
  std::thread thread;
};

TEST(SimNode, LockstepFramesWaitForTheirCommands) {
  testing::ShippedSim shipped;
  SimConfig config = shipped.config;
  config.lockstep = true;
  config.lockstep_timeout_ns = 100'000'000;
  const int domain = test::test_domain();
  // The peer first, so the sim stops before it goes.
  ServoPeer servo(domain, 0.0);
  SimThread sim(config, domain, 0.0);
  ASSERT_TRUE(servo.matched()) << "the sim's topics did not match";
  servo.start(1, 3);

  auto f = std::make_unique<msgs::Frame>();
  ASSERT_TRUE(servo.next_frame(*f, 10s)) << "no first frame after the servo's status";
  EXPECT_EQ(f->trial_id(), 1u);
  const std::uint64_t seq0 = f->trace().frame_seq();
  const std::uint64_t exposure0 = f->trace().exposure_ns();
  msgs::JointState js;
  ASSERT_TRUE(servo.states.take_latest(js)) << "the frame's joint state goes out before it";
  EXPECT_EQ(js.stamp_ns(), exposure0);

  // Unanswered: the first frame again, same seq and stamp.
  ASSERT_TRUE(servo.next_frame(*f, 5s));
  EXPECT_EQ(f->trace().frame_seq(), seq0);
  EXPECT_EQ(f->trace().exposure_ns(), exposure0);

  // Answered: the next frames, one period apart on the image clock.
  const auto period = static_cast<std::uint64_t>(
      std::llround(1e9 / load_named_scenario(config.scenario_dir, "plane_slide").fps));
  std::uint64_t seq = seq0;
  for (int i = 1; i <= 5; ++i) {
    servo.answer(shipped.robot, seq, 0);
    ASSERT_TRUE(servo.next_frame(*f, 5s)) << "no frame after the command of frame " << seq;
    // A copy of the frame just answered may still be in flight.
    if (f->trace().frame_seq() == seq) {
      ASSERT_TRUE(servo.next_frame(*f, 5s));
    }
    EXPECT_EQ(f->trace().frame_seq(), seq + 1);
    EXPECT_EQ(f->trace().exposure_ns(), exposure0 + static_cast<std::uint64_t>(i) * period);
    seq = f->trace().frame_seq();
  }
  ASSERT_TRUE(servo.states.take_latest(js));
  EXPECT_EQ(js.last_applied().frame_seq(), seq - 1) << "the state carries the last command";

  // A later frame unanswered is a miss: the world moves on without it.
  ASSERT_TRUE(servo.next_frame(*f, 5s));
  EXPECT_EQ(f->trace().frame_seq(), seq + 1);
  EXPECT_EQ(f->trace().exposure_ns(), exposure0 + 6 * period);
}

TEST(SimNode, RealTimeStreamsStatesBetweenFramesAndAppliesACommandAtOnce) {
  testing::ShippedSim shipped;
  SimConfig config = shipped.config;
  config.lockstep = false;
  const int domain = test::test_domain() + 1;
  // The peer first, so the sim stops before it goes.
  ServoPeer servo(domain, 500.0);
  SimThread sim(config, domain, 500.0);
  ASSERT_TRUE(servo.matched()) << "the sim's topics did not match";
  servo.start(1, 3);

  auto f = std::make_unique<msgs::Frame>();
  ASSERT_TRUE(servo.next_frame(*f, 10s)) << "no frame after the trial's start";
  EXPECT_EQ(f->trial_id(), 1u);
  msgs::JointState js;
  // A fresh command answering the frame is applied at once: the next states carry it.
  servo.answer(shipped.robot, f->trace().frame_seq(), common::monotonic_ns());
  const std::uint64_t answered = f->trace().frame_seq();
  const auto give_up = std::chrono::steady_clock::now() + 5s;
  bool carried = false;
  while (!carried && std::chrono::steady_clock::now() < give_up) {
    if (servo.states.take(js)) {
      carried = js.last_applied().frame_seq() == answered;
    } else {
      servo.states.wait(10ms);
    }
  }
  EXPECT_TRUE(carried) << "no joint state carried the command";
  // Over about 0.2 s: two joint states per frame at 500 fps (1 kHz), by their numbers
  // (a state reader keeps only the newest).
  while (servo.frames.take(*f)) {
  }
  ASSERT_TRUE(servo.states.wait(1s) && servo.states.take_latest(js));
  const std::uint64_t first_state = js.seq();
  const std::uint64_t first_frame = f->trace().frame_seq();
  std::uint64_t last_exposure = f->trace().exposure_ns();
  const auto end = std::chrono::steady_clock::now() + 200ms;
  while (std::chrono::steady_clock::now() < end) {
    while (servo.frames.take(*f)) {
      EXPECT_GT(f->trace().exposure_ns(), last_exposure);
      last_exposure = f->trace().exposure_ns();
    }
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_TRUE(servo.states.wait(1s) && servo.states.take_latest(js));
  const std::uint64_t frames = f->trace().frame_seq() - first_frame;
  const std::uint64_t states = js.seq() - first_state;
  ASSERT_GT(frames, 10u);
  EXPECT_GT(states, frames * 3 / 2);
  EXPECT_LT(states, frames * 5 / 2 + 5);
}

}  // namespace
}  // namespace tweezers::sim
