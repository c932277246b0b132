// A servo killed (SIGKILL) and restarted by tweezers-launch, with the hardware bridge and
// the controller emulator under the same launcher: the bridge holds once the old servo's
// commands stop, follows the restarted servo (a new incarnation whose seq starts at 1
// again) within 50 ms of receiving its first command, and the motor moves again within
// 50 ms of the new servo's first command to move; an e-stop then holds it. The test
// stands in for the camera and tracker (vision/features at 500 Hz, the target far from
// the tip, so the servo commands motion).
//
// Prints the three safety figures of the bridge (joint states are stamped by the bridge,
// commands by the servo, on one host's CLOCK_MONOTONIC):
//   last valid command -> hold, e-stop -> hold, new servo's first command -> motion.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "tests/pipeline/launch_log.hpp"
#include "tests/pipeline/pipeline_probe.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;
using tweezers::common::monotonic_ns;

namespace {

constexpr double kCameraHz = 500.0;
constexpr double kMoving = 1e-3;  // |qdot| [rad/s, m/s] that counts as motion

// A UDP port nobody holds now (the emulator binds it a moment later).
int free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = -1;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
    port = ntohs(a.sin_port);
  }
  ::close(fd);
  return port;
}

std::string write_launch_file(const std::string& dir, int port) {
  const std::string path = dir + "servo_restart_launch.yaml";
  const std::string p = std::to_string(port);
  std::ofstream(path) << "qos: " << source_path("config/qos/tweezers.xml") << "\n"
                      << "camera_rate_hz: 500\n"
                         "grace_period_s: 3\n"
                         "startup_s: 0.2\n"
                         "processes:\n"
                         "  - name: emulator\n"
                         "    executable: tweezers-hw-emulator\n"
                         "    config: "
                      << source_path("config/services/hw_emulator.yaml")
                      << "\n"
                         "    args: [--port, '"
                      << p
                      << "', --log-level, warn]\n"
                         "    dds: false\n"
                         "    required: true\n"
                         "  - name: hw-bridge\n"
                         "    executable: tweezers-hw-bridge\n"
                         "    config: "
                      << source_path("config/services/hw_bridge.yaml")
                      << "\n"
                         "    args: [--controller-port, '"
                      << p
                      << "', --log-level, info]\n"
                         "    required: true\n"
                         "  - name: servo\n"
                         "    executable: tweezers-servo\n"
                         "    config: "
                      << source_path("config/services/servo.yaml")
                      << "\n"
                         "    restart: on-failure\n"
                         "    max_restarts: 2\n"
                         "    restart_backoff_s: 0.2\n";
  return path;
}

bool moving(const msgs::JointState& s) {
  for (std::size_t i = 0; i < s.count() && i < s.qdot().size(); ++i) {
    if (std::abs(s.qdot()[i]) > kMoving) return true;
  }
  return false;
}

// vision/features at the camera rate from a thread: the tip far from the target.
// A trial starts every 150 ms, so the servo keeps commanding motion (it gives a grasp up
// 200 ms after the target's first sight).
class FeatureSource {
 public:
  explicit FeatureSource(tr::Node& node)
      : writer_(
            node.make_writer<msgs::FeaturesPubSubType>(tr::topics::kFeatures, tr::Role::kFeatures)),
        trials_(
            node.make_writer<msgs::TrialControlPubSubType>(tr::topics::kTrial, tr::Role::kEvents)),
        thread_([this] { run(); }) {}
  ~FeatureSource() {
    stop_ = true;
    thread_.join();
  }
  tr::Writer<msgs::FeaturesPubSubType>& writer() { return writer_; }

 private:
  void run() {
    msgs::Features f;
    f.target().valid(true);
    f.target().u(700.0);
    f.target().v(700.0);
    f.tip().valid(true);
    f.tip().u(345.0);
    f.tip().v(772.0);
    const auto period = static_cast<std::uint64_t>(1e9 / kCameraHz);
    std::uint64_t next = monotonic_ns();
    for (std::uint64_t seq = 1; !stop_; ++seq) {
      tweezers::common::sleep_until_ns(next);
      next += period;
      const std::uint64_t now = monotonic_ns();
      f.trace().frame_seq(seq);
      f.trace().exposure_ns(now);
      f.trace().frame_pub_ns(now);
      f.trace().features_pub_ns(now);
      writer_.write(f);
      if (seq % 75 == 1) {
        msgs::TrialControl start;
        start.trial_id(seq);
        start.command(msgs::TRIAL_START);
        start.scenario("plane_slide");
        start.stamp_ns(now);
        trials_.write(start);
      }
    }
  }
  tr::Writer<msgs::FeaturesPubSubType> writer_;
  tr::Writer<msgs::TrialControlPubSubType> trials_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Takes commands and states as they come, remembering what the test looks for.
struct Watch {
  tr::Reader<msgs::JointCommandPubSubType>& commands;
  tr::Reader<msgs::JointStatePubSubType>& states;
  std::uint64_t incarnation = 0;   // of the servo being followed
  std::uint64_t first_cmd_ns = 0;  // command_pub_ns of its first command
  std::uint64_t first_motion_cmd_ns = 0;
  std::uint64_t last_cmd_ns = 0;  // of its latest command
  std::uint64_t last_state_ns = 0;
  std::uint64_t first_applied_ns = 0;  // the bridge sent its first command on (applied_ns)
  bool last_moving = false;

  // Pumps until pred() or timeout; false on timeout.
  template <class Pred>
  bool until(Pred pred, std::chrono::milliseconds timeout) {
    const std::uint64_t end =
        monotonic_ns() + static_cast<std::uint64_t>(timeout.count()) * 1'000'000;
    msgs::JointCommand c;
    msgs::JointState s;
    while (monotonic_ns() < end) {
      while (commands.take(c)) {
        if (c.incarnation() != incarnation) {
          if (incarnation != 0 && first_cmd_ns != 0 && c.trace().command_pub_ns() < first_cmd_ns)
            continue;  // a late one of the old servo
          incarnation = c.incarnation();
          first_cmd_ns = c.trace().command_pub_ns();
          first_motion_cmd_ns = 0;
          first_applied_ns = 0;
        }
        last_cmd_ns = c.trace().command_pub_ns();
        if (first_motion_cmd_ns == 0 && c.mode() == msgs::COMMAND_VELOCITY) {
          first_motion_cmd_ns = last_cmd_ns;
        }
      }
      while (states.take(s)) {
        last_state_ns = s.stamp_ns();
        // last_applied: the trace of the command the bridge last sent on (holds included).
        if (first_applied_ns == 0 && first_cmd_ns != 0 &&
            s.last_applied().command_pub_ns() >= first_cmd_ns) {
          first_applied_ns = s.last_applied().applied_ns();
        }
        last_moving = moving(s);
        if (pred(s)) return true;
      }
      states.wait(2ms);
    }
    return false;
  }
};

double ms(std::uint64_t from, std::uint64_t to) {
  return (static_cast<double>(to) - static_cast<double>(from)) / 1e6;
}

// The bridge's CLOCK_MONOTONIC time (the clock commands are stamped on) of the first
// line of its log matching `what` ("writers matched", "first command of incarnation") after
// after_ns, waiting 2 s for the launcher to pass the line on; 0 if none came.
std::uint64_t bridge_logged_ns(const std::string& log_path, const std::string& what,
                               std::uint64_t after_ns) {
  const std::regex re("hand/joint_command: .*" + what + ".* t=([0-9.]+) s");
  for (int look = 0; look < 40; ++look, std::this_thread::sleep_for(50ms)) {
    std::ifstream in(log_path);
    std::smatch m;
    for (std::string line; std::getline(in, line);) {
      if (!std::regex_search(line, m, re)) continue;
      const auto t = static_cast<std::uint64_t>(std::stod(m[1]) * 1e9);
      if (t > after_ns) return t;
    }
  }
  return 0;
}

// The bridge's safety figures, printed and recorded (ms).
struct Figures {
  double to_hold, estop_to_hold, motion_cmd_to_motion, received_to_sent, match_to_sent,
      first_cmd_to_sent, first_cmd_to_motion;
};

void print_figures(const Figures& f) {
  std::printf(
      "safety figures: last valid command -> hold %.2f ms; e-stop -> hold %.2f ms; new servo's "
      "first motion command -> motion %.2f ms (its first command received by the bridge -> "
      "sent on %.2f ms; the bridge's match of it -> sent on %.2f ms; its first command -> "
      "sent on %.2f ms, -> motion %.2f ms, as it holds until it has joint states)\n",
      f.to_hold, f.estop_to_hold, f.motion_cmd_to_motion, f.received_to_sent, f.match_to_sent,
      f.first_cmd_to_sent, f.first_cmd_to_motion);
  using ::testing::Test;
  Test::RecordProperty("last_command_to_hold_ms", std::to_string(f.to_hold));
  Test::RecordProperty("estop_to_hold_ms", std::to_string(f.estop_to_hold));
  Test::RecordProperty("bridge_received_to_first_sent_ms", std::to_string(f.received_to_sent));
  Test::RecordProperty("bridge_match_to_first_sent_ms", std::to_string(f.match_to_sent));
  Test::RecordProperty("new_servo_motion_command_to_motion_ms",
                       std::to_string(f.motion_cmd_to_motion));
  Test::RecordProperty("new_servo_first_command_to_sent_ms", std::to_string(f.first_cmd_to_sent));
}

// The test's side of the cell: it watches commands and joint states, sends e-stops and
// stands in for the camera and the tracker.
struct TestSide {
  explicit TestSide(int domain)
      : node({.name = "servo-restart-test",
              .domain_id = domain,
              .qos_file = source_path("config/qos/tweezers.xml"),
              .deadlines = {.camera_rate_hz = kCameraHz}},
             log),
        commands(node.make_reader<msgs::JointCommandPubSubType>(
            tr::topics::kJointCommand, tr::Role::kCommand, {.deadline = 0ns, .depth = 4096})),
        states(node.make_reader<msgs::JointStatePubSubType>(
            tr::topics::kJointState, tr::Role::kState, {.deadline = 0ns, .depth = 4096})),
        estop(node.make_writer<msgs::EStopPubSubType>(tr::topics::kEStop, tr::Role::kEvents)),
        diag(node),
        features(node) {}

  // Every link up; then a re-arm with nothing latched, which does nothing but open the
  // reliable e-stop channel, so the e-stop measures the bridge, not the first sample's
  // discovery handshake.
  bool up() {
    EXPECT_TRUE(features.writer().wait_for_matched(1, 30s)) << "the servo did not come up";
    EXPECT_TRUE(commands.wait_for_matched(1, 30s));
    EXPECT_TRUE(states.wait_for_matched(1, 30s)) << "the bridge did not come up";
    EXPECT_TRUE(estop.wait_for_matched(1, 30s));
    msgs::EStop rearm;
    rearm.engage(false);
    rearm.source("test");
    rearm.stamp_ns(monotonic_ns());
    return !::testing::Test::HasFailure() && estop.write(rearm);
  }

  tweezers::common::Logger log{"test_servo_restart", tweezers::common::LogLevel::kWarn};
  tr::Node node;
  tr::Reader<msgs::JointCommandPubSubType> commands;
  tr::Reader<msgs::JointStatePubSubType> states;
  tr::Writer<msgs::EStopPubSubType> estop;
  DiagnosticsProbe diag;
  FeatureSource features;
};

// E-stop: the time until the bridge holds, whatever the servo keeps sending; and then no
// motion under the latched e-stop.
double estop_to_hold_ms(tr::Writer<msgs::EStopPubSubType>& estop, Watch& w) {
  msgs::EStop e;
  e.engage(true);
  e.seq(1);
  e.source("test");
  e.reason("servo restart test");
  const std::uint64_t estop_ns = monotonic_ns();
  e.stamp_ns(estop_ns);
  EXPECT_TRUE(estop.write(e));
  EXPECT_TRUE(w.until(
      [&](const msgs::JointState& s) { return s.stamp_ns() > estop_ns && !moving(s); }, 2s));
  const double hold_ms = ms(estop_ns, w.last_state_ns);
  EXPECT_FALSE(w.until([](const msgs::JointState& s) { return moving(s); }, 300ms))
      << "the motor moved under a latched e-stop";
  return hold_ms;
}

// The bridge saw one new incarnation and never ignored the new servo as out of order.
void expect_one_new_incarnation(DiagnosticsProbe& diag) {
  std::uint64_t incarnations = 0;
  for (int i = 0; i < 40 && incarnations == 0; ++i) {
    incarnations = diag.counter_or_zero("hw_bridge", "cmd_new_incarnation");
    std::this_thread::sleep_for(100ms);
  }
  EXPECT_EQ(incarnations, 1U);
  EXPECT_EQ(diag.counter_or_zero("hw_bridge", "cmd_ignored_out_of_order"), 0U);
}

}  // namespace

TEST(ServoRestart, MotorMovesAgainWithin50msOfTheNewServosFirstCommand) {
  const int domain = test_domain();
  const int port = free_udp_port();
  ASSERT_GT(port, 0);
  const std::string dir = ::testing::TempDir();
  LaunchLog launch({bin_path("tweezers-launch"), write_launch_file(dir, port), "--domain",
                    std::to_string(domain), "--exit-with-parent"},
                   dir + "servo_restart_launch.log");
  ASSERT_TRUE(launch.started());
  const pid_t first_servo = launch.pid_of("servo", 20s);
  ASSERT_GT(first_servo, 0) << "no servo in " << launch.path();
  const auto first_servo_seen = std::chrono::steady_clock::now();

  TestSide t(domain);
  ASSERT_TRUE(t.up());

  Watch w{t.commands, t.states};
  ASSERT_TRUE(
      w.until([&](const msgs::JointState& s) { return moving(s) && w.incarnation != 0; }, 20s))
      << "the first servo never moved the motor; log: " << launch.path();
  const std::uint64_t old_incarnation = w.incarnation;
  ASSERT_NE(old_incarnation, 0U) << "the servo's commands carry no incarnation";

  // The launcher takes a death within startup_s (0.2 s) for a failed start and stops the
  // cell; the servo can be moving the motor well within that, so the kill waits it out.
  // Watched meanwhile, so the figures below start from the last command before the kill.
  const auto killable = first_servo_seen + 400ms;
  w.until([&](const msgs::JointState&) { return std::chrono::steady_clock::now() >= killable; },
          2s);
  ASSERT_EQ(kill(first_servo, SIGKILL), 0);
  ASSERT_TRUE(w.until([](const msgs::JointState& s) { return !moving(s); }, 2s))
      << "the bridge did not hold after the servo died";
  const std::uint64_t old_last_cmd = w.last_cmd_ns;
  const double to_hold_ms = ms(old_last_cmd, w.last_state_ns);

  // The restarted servo: a new incarnation, followed from its first command.
  ASSERT_TRUE(w.until(
      [&](const msgs::JointState& s) {
        return w.incarnation != old_incarnation && w.first_motion_cmd_ns != 0 &&
               s.stamp_ns() > w.first_motion_cmd_ns && moving(s);
      },
      20s))
      << "the restarted servo never moved the motor; log: " << launch.path();
  ASSERT_GT(launch.pid_of("servo", 1s, 1), 0);
  // The new servo's first commands are holds until its joint-state reader matches the
  // bridge's writer (it has no joint state to act on). The bridge must follow the new
  // incarnation from the first of its commands it takes (logged, whatever the verdict):
  // one goes on within 50 ms of it. Before that first command lies DDS discovery, which
  // the bridge does not control: its reader matches the new writer (logged), but the
  // writer must also match the reader, and the servo must have started commanding, before
  // the bridge hears anything; on a loaded machine that took up to a few hundred ms more,
  // so the bound is not taken from the match, which is printed.
  ASSERT_NE(w.first_applied_ns, 0U) << "the bridge never sent on the new servo's commands";
  const std::uint64_t matched_ns = bridge_logged_ns(launch.path(), "writers matched", old_last_cmd);
  const std::uint64_t followed_ns =
      bridge_logged_ns(launch.path(), "first command of incarnation", old_last_cmd);
  ASSERT_NE(followed_ns, 0U) << "the bridge logged no new incarnation; log: " << launch.path();
  const double match_to_sent_ms = matched_ns ? ms(matched_ns, w.first_applied_ns) : -1.0;
  const double followed_to_sent_ms = ms(followed_ns, w.first_applied_ns);
  const double first_cmd_sent_ms = ms(w.first_cmd_ns, w.first_applied_ns);
  const double first_cmd_to_motion_ms = ms(w.first_cmd_ns, w.last_state_ns);
  const double motion_cmd_to_motion_ms = ms(w.first_motion_cmd_ns, w.last_state_ns);
  EXPECT_LE(followed_to_sent_ms, 50.0)
      << "the new servo's commands were not followed: its first received at " << followed_ns
      << ", first sent on at " << w.first_applied_ns;
  EXPECT_LE(motion_cmd_to_motion_ms, 50.0)
      << "first velocity command of the new servo at " << w.first_motion_cmd_ns;

  const double estop_hold_ms = estop_to_hold_ms(t.estop, w);
  expect_one_new_incarnation(t.diag);

  print_figures({to_hold_ms, estop_hold_ms, motion_cmd_to_motion_ms, followed_to_sent_ms,
                 match_to_sent_ms, first_cmd_sent_ms, first_cmd_to_motion_ms});
}
