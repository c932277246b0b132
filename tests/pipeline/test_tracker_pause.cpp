// Real-time pipeline: the tracker process is paused (SIGSTOP) for 50 ms during a trial.
// The monitor must count the missed vision/features deadlines, and the servo must
// command zero velocity while no features come, rather than keep the last velocity.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "common/clock.hpp"
#include "launch_log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "pipeline_probe.hpp"
#include "run_tool.hpp"
#include "runtime/node.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;
using tweezers::common::monotonic_ns;

TEST(Pipeline, PausedTrackerIsCountedAndTheServoHolds) {
  const int domain = test_domain();
  const std::string dir = ::testing::TempDir();
  const std::string monitor_out = dir + "pause_monitor.jsonl";
  std::remove(monitor_out.c_str());
  LaunchLog launch(realtime_pipeline_args(domain, monitor_out), dir + "pause_launch.log");
  ASSERT_TRUE(launch.started());
  const pid_t tracker = launch.pid_of("tracker", 20s);
  ASSERT_GT(tracker, 0) << "no tracker in the launch log";

  PipelineDriver driver("pause-test", domain);
  auto& trial = driver.trial;
  auto& commands = driver.commands;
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
