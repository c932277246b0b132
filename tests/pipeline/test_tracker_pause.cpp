// Real-time pipeline: the tracker process is paused (SIGSTOP) for 50 ms during a trial.
// The monitor must count the missed vision/features deadlines, and the servo must
// command zero velocity while no features come, rather than keep the last velocity.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "common/child_process.hpp"
#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "run_tool.hpp"
#include "services/runtime/node.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;
using tweezers::common::monotonic_ns;

namespace {

// tweezers-launch as a child whose output goes to a file we can read for PIDs.
class Launch {
 public:
  Launch(const std::vector<std::string>& args, const std::string& log) : log_(log) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    try {
      pid_ = tweezers::common::spawn_process(args, {.stdout_fd = fd, .stderr_fd = fd});
    } catch (const std::exception&) {
      pid_ = -1;
    }
    ::close(fd);
  }
  ~Launch() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int status = 0;
      waitpid(pid_, &status, 0);
    }
    std::system("fastdds shm clean >/dev/null 2>&1");
  }
  // The PID the launcher logged for a process ("started NAME (pid N)").
  pid_t pid_of(const std::string& name, std::chrono::seconds timeout) const {
    const std::regex re("started " + name + " \\(pid ([0-9]+)\\)");
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      std::ifstream in(log_);
      std::string line;
      std::smatch m;
      while (std::getline(in, line)) {
        if (std::regex_search(line, m, re)) return static_cast<pid_t>(std::stol(m[1]));
      }
      std::this_thread::sleep_for(100ms);
    }
    return -1;
  }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
  std::string log_;
};

}  // namespace

TEST(Pipeline, PausedTrackerIsCountedAndTheServoHolds) {
  const int domain = test_domain();
  const std::string dir = ::testing::TempDir();
  const std::string monitor_out = dir + "pause_monitor.jsonl";
  std::remove(monitor_out.c_str());
  Launch launch({bin("tweezers-launch"), source("config/launch/sim.yaml"), "--exit-with-parent",
                 "--domain", std::to_string(domain), "--qos", source("config/qos/tweezers.xml"),
                 "--set", "sim.arg=--realtime", "--set", "monitor.arg=--json-out", "--set",
                 "monitor.arg=" + monitor_out},
                dir + "pause_launch.log");
  ASSERT_TRUE(launch.started());
  const pid_t tracker = launch.pid_of("tracker", 20s);
  ASSERT_GT(tracker, 0) << "no tracker in the launch log";

  tweezers::common::Logger log("test");
  tr::Node node(
      {.name = "pause-test", .domain_id = domain, .qos_file = source("config/qos/tweezers.xml")},
      log);
  auto trial =
      node.make_writer<msgs::TrialControlPubSubType>(tr::topics::kTrial, tr::Role::kEvents);
  auto commands = node.make_reader<msgs::JointCommandPubSubType>(
      tr::topics::kJointCommand, tr::Role::kCommand, {.depth = 4096});
  ASSERT_TRUE(trial.wait_for_matched(2, 60s)) << "sim and servo did not come up";
  ASSERT_TRUE(commands.wait_for_matched(1, 30s));
  std::this_thread::sleep_for(500ms);

  msgs::TrialControl start;
  start.trial_id(42);
  start.command(msgs::TRIAL_START);
  start.scenario("plane_slide");
  start.seed(5);
  trial.write(start);

  // Once the servo is commanding (a loaded machine may take a moment to start the
  // trial), pause the tracker for 50 ms.
  msgs::JointCommand c;
  int before = 0;
  const std::uint64_t t_run = monotonic_ns() + 2'000'000'000ULL;
  while (monotonic_ns() < t_run && before < 10) {
    commands.wait(5ms);
    while (commands.take(c)) before += c.mode() == msgs::COMMAND_VELOCITY;
  }
  ASSERT_GE(before, 3) << "the servo sent no velocity commands before the pause";
  const std::uint64_t paused_at = monotonic_ns();
  ASSERT_EQ(kill(tracker, SIGSTOP), 0);
  bool held = false;
  int velocity_during = 0;
  while (monotonic_ns() - paused_at < 50'000'000ULL) {
    commands.wait(2ms);
    while (commands.take(c)) {
      // Commands derived from frames exposed before the pause may still arrive first.
      if (c.mode() == msgs::COMMAND_HOLD) {
        bool zero = true;
        for (std::size_t i = 0; i < c.count(); ++i) zero = zero && c.qdot_d()[i] == 0.0;
        held = held || zero;
      } else if (monotonic_ns() - paused_at > 20'000'000ULL) {
        ++velocity_during;
      }
    }
  }
  ASSERT_EQ(kill(tracker, SIGCONT), 0);
  EXPECT_TRUE(held) << "no zero-velocity command while the tracker was stopped";
  EXPECT_EQ(velocity_during, 0) << "velocity commands while no features came";

  // The monitor's next reports count the misses on vision/features.
  std::uint64_t misses = 0, gaps = 0;
  const std::uint64_t end = monotonic_ns() + 8'000'000'000ULL;
  while (monotonic_ns() < end && (misses == 0 || gaps == 0)) {
    std::this_thread::sleep_for(500ms);
    std::ifstream in(monitor_out);
    std::string line;
    while (std::getline(in, line)) {
      const auto j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded() || !j.contains("topics")) continue;
      for (const auto& t : j["topics"]) {
        if (t["topic"] != "vision/features") continue;
        misses = std::max<std::uint64_t>(misses, t["deadline_missed"].get<std::uint64_t>());
        gaps = std::max<std::uint64_t>(gaps, t["gap_missed"].get<std::uint64_t>());
      }
    }
  }
  EXPECT_GE(misses, 1u) << "monitor counted no DDS deadline miss on vision/features";
  EXPECT_GE(gaps, 1u) << "monitor counted no missed period from arrival gaps";
}
