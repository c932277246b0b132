// tweezers-servo as a process on its own DDS domain: a trial start is answered at once
// by a status carrying the trial id, and each features message gets one joint command
// that carries the features' trace, command_pub_ns and the model's hash.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "common/clock.hpp"
#include "common/log.hpp"
#include "model/robot_model.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/role.hpp"
#include "tests/support/test_env.hpp"

extern char** environ;

namespace tweezers::servo {
namespace {

namespace rt = tweezers::runtime;
using namespace std::chrono_literals;

class Process {
 public:
  explicit Process(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~Process() { stop(); }
  bool running() const { return pid_ > 0; }
  int stop() {
    if (pid_ <= 0) return -1;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
};

template <class Reader, class T>
bool take_within(Reader& r, T& out, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (r.wait(20ms) && r.take(out)) return true;
  }
  return false;
}

// The servo's status for trial_id, within 20 statuses (false: none came).
template <class Reader>
bool status_of_trial(Reader& statuses, std::uint64_t trial_id, msgs::ServoStatus& st) {
  for (int i = 0; i < 20; ++i) {
    if (!take_within(statuses, st, 500ms)) return false;
    if (st.trial_id() == trial_id) return true;
  }
  return false;
}

// A joint state of the robot at home, the grip open.
msgs::JointState joint_state_of(const model::RobotModel& robot) {
  msgs::JointState js;
  js.model_hash(robot.model_hash());
  js.count(static_cast<std::uint16_t>(robot.num_actuated()));
  js.grip_opening(0.015);
  return js;
}

// Features with the target and the tip both seen, apart in the image.
msgs::Features target_and_tip() {
  msgs::Features f;
  f.target().valid(true);
  f.target().u(700.0);
  f.target().v(700.0);
  f.tip().valid(true);
  f.tip().u(345.0);
  f.tip().v(772.0);
  return f;
}

// Writes js, then f as frame 1000: whether the servo answers that frame with a hold.
template <class JointWriter, class FeaturesWriter, class CommandReader>
bool holds_on(JointWriter& joints, FeaturesWriter& features, CommandReader& commands,
              msgs::JointState& js, msgs::Features& f, msgs::JointCommand& cmd) {
  js.stamp_ns(common::monotonic_ns());
  joints.write(js);
  std::this_thread::sleep_for(5ms);
  f.trace().frame_seq(1000);
  f.trace().exposure_ns(common::monotonic_ns());
  features.write(f);
  bool held = false;
  for (int i = 0; i < 10 && !held; ++i) {
    if (!take_within(commands, cmd, 500ms)) break;
    held = cmd.trace().frame_seq() == 1000 && cmd.mode() == msgs::COMMAND_HOLD;
  }
  return held;
}

TEST(ServoNode, ResetsOnTrialStartAndCommandsPerFeatures) {
  const std::string bin = test::bin_path("tweezers-servo");
  const std::string src = test::source_dir();
  const std::string domain = std::to_string(test::test_domain());
  const auto robot = model::RobotModel::from_urdf_file(src + "/config/robot/hand.urdf");

  Process servo({bin, "--config", src + "/config/services/servo.yaml", "--domain", domain,
                 "--camera-rate", "0", "--log-level", "warn"});
  ASSERT_TRUE(servo.running());

  common::Logger log("test_servo_node", common::LogLevel::kWarn);
  rt::NodeOptions o;
  o.name = "test_servo_node";
  o.domain_id = std::stoi(domain);
  o.deadlines.camera_rate_hz = 0.0;
  rt::Node node(o, log);
  auto trials =
      node.make_writer<msgs::TrialControlPubSubType>(rt::topics::kTrial, rt::Role::kEvents);
  auto features =
      node.make_writer<msgs::FeaturesPubSubType>(rt::topics::kFeatures, rt::Role::kFeatures);
  auto joints =
      node.make_writer<msgs::JointStatePubSubType>(rt::topics::kJointState, rt::Role::kState);
  auto commands =
      node.make_reader<msgs::JointCommandPubSubType>(rt::topics::kJointCommand, rt::Role::kCommand);
  auto statuses =
      node.make_reader<msgs::ServoStatusPubSubType>(rt::topics::kServoStatus, rt::Role::kStatus);
  ASSERT_TRUE(trials.wait_for_matched(1, 10s));
  ASSERT_TRUE(features.wait_for_matched(1, 10s));
  ASSERT_TRUE(joints.wait_for_matched(1, 10s));
  ASSERT_TRUE(commands.wait_for_matched(1, 10s));
  ASSERT_TRUE(statuses.wait_for_matched(1, 10s));

  msgs::TrialControl start;
  start.trial_id(7);
  start.command(msgs::TRIAL_START);
  start.scenario("plane_slide");
  ASSERT_TRUE(trials.write(start));
  msgs::ServoStatus st;
  ASSERT_TRUE(status_of_trial(statuses, 7, st));
  EXPECT_EQ(st.grasp(), msgs::GRASP_WAIT);

  msgs::JointState js = joint_state_of(robot);
  msgs::Features f = target_and_tip();
  msgs::JointCommand cmd;
  bool velocity = false;
  for (std::uint64_t seq = 1; seq <= 30 && !velocity; ++seq) {
    const std::uint64_t now = common::monotonic_ns();
    js.seq(seq);
    js.stamp_ns(now);
    ASSERT_TRUE(joints.write(js));
    std::this_thread::sleep_for(1ms);
    f.trace().frame_seq(seq);
    f.trace().exposure_ns(common::monotonic_ns());
    f.trace().features_pub_ns(common::monotonic_ns());
    ASSERT_TRUE(features.write(f));
    if (!take_within(commands, cmd, 1000ms)) continue;
    EXPECT_EQ(cmd.model_hash(), robot.model_hash());
    EXPECT_EQ(cmd.count(), robot.num_actuated());
    EXPECT_GT(cmd.trace().command_pub_ns(), 0u);
    EXPECT_GE(cmd.trace().command_pub_ns(), cmd.trace().features_pub_ns());
    velocity = cmd.mode() == msgs::COMMAND_VELOCITY;
    if (velocity) {
      EXPECT_LE(cmd.trace().frame_seq(), seq);
    }
  }
  EXPECT_TRUE(velocity) << "the servo never acted on fresh features";
  EXPECT_GT(cmd.grip_force(), 0.0);

  // A joint state from another robot (wrong model hash) is refused: hold.
  js.model_hash(robot.model_hash() ^ 1u);
  EXPECT_TRUE(holds_on(joints, features, commands, js, f, cmd));
  EXPECT_EQ(servo.stop(), 0);
  EXPECT_EQ(std::system("fastdds shm clean > /dev/null 2>&1"), 0);
}

}  // namespace
}  // namespace tweezers::servo
