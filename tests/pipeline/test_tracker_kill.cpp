// Real-time pipeline: the tracker process is killed (SIGKILL) mid-trial. The servo must
// hold (a zero-velocity command, no velocity command until features come again), every
// reader of vision/features (the monitor's, and this test's own) must see the tracker's
// liveliness lost within a few leases (0.5 s in config/qos/tweezers.xml, well before the
// 2 s participant lease would remove it anyway), and tweezers-launch must restart the
// tracker (restart: on-failure in config/launch/sim.yaml), after which features and
// velocity commands resume. Prints the recovery figures.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>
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

namespace {

// -1 for an event that did not happen.
double ms_since(std::uint64_t t0, std::uint64_t t) {
  return t == 0 ? -1.0 : static_cast<double>(t - t0) / 1e6;
}

using TrialWriter = tr::Writer<msgs::TrialControlPubSubType>;
using CommandReader = tr::Reader<msgs::JointCommandPubSubType>;
using FeaturesReader = tr::Reader<msgs::FeaturesPubSubType>;

// Trials are started back to back (a plane_slide trial lasts at most 0.8 s), so frames
// flow whenever the restarted tracker is ready for them.
struct TrialKeeper {
  TrialWriter& trial;
  std::uint64_t trial_id = 100;
  std::uint64_t trial_started = 0;

  void operator()(std::uint64_t now) {
    if (trial_started != 0 && now - trial_started < 700'000'000ULL) return;
    msgs::TrialControl start;
    start.trial_id(++trial_id);
    start.command(msgs::TRIAL_START);
    start.scenario("plane_slide");
    start.seed(trial_id);
    trial.write(start);
    trial_started = now;
  }
};

// Velocity commands taken while the trials run, until there are 10 and the tracker is
// past its startup (killable), or 10 s.
int velocity_before_kill(TrialKeeper& keep_trials_running, CommandReader& commands,
                         FeaturesReader& features, std::uint64_t tracker_killable) {
  msgs::JointCommand c;
  msgs::Features f;
  int before = 0;
  const std::uint64_t t_run = monotonic_ns() + 10'000'000'000ULL;
  while (monotonic_ns() < t_run && (before < 10 || monotonic_ns() < tracker_killable)) {
    keep_trials_running(monotonic_ns());
    commands.wait(5ms);
    while (commands.take(c)) before += c.mode() == msgs::COMMAND_VELOCITY;
    while (features.take(f)) {
    }
  }
  return before;
}

// What the test saw after the kill (a time of 0, a pid of -1: it did not happen).
struct Recovery {
  bool held = false;
  int velocity_while_dead = 0;
  std::uint64_t t_lost = 0, t_restarted = 0, t_features = 0, t_velocity = 0;
  pid_t restarted = -1;
};

// A command taken after the kill at t_kill: a zero hold, a velocity command while no
// tracker ran, or the first one after the restarted tracker's features.
void note_command(const msgs::JointCommand& c, std::uint64_t t_kill, Recovery& r) {
  if (c.mode() == msgs::COMMAND_HOLD) {
    bool zero = true;
    for (std::size_t i = 0; i < c.count(); ++i) zero = zero && c.qdot_d()[i] == 0.0;
    r.held = r.held || zero;
  } else if (c.mode() == msgs::COMMAND_VELOCITY) {
    if (r.t_features != 0) {
      if (r.t_velocity == 0) r.t_velocity = monotonic_ns();
    } else if (c.trace().command_pub_ns() > t_kill + 20'000'000ULL &&
               c.trace().features_pub_ns() <= t_kill) {
      // By the command's own stamps (the servo's clock is this process's time base), not
      // by when this test took it: a starved test takes commands written before the kill
      // late, and older frames' commands may still be in flight. Features written after
      // the kill are the restarted tracker's, which the servo may see before this test's
      // reader matches that tracker: answering them is no command without a tracker.
      ++r.velocity_while_dead;
    }
  }
}

Recovery watch_recovery(LaunchLog& launch, TrialKeeper& keep_trials_running,
                        CommandReader& commands, FeaturesReader& features, std::uint64_t t_kill,
                        std::uint64_t lost_before) {
  Recovery r;
  msgs::JointCommand c;
  msgs::Features f;
  const std::uint64_t t_give_up = t_kill + 40'000'000'000ULL;
  // Until the pipeline resumed and the loss of the old writer was seen (a quick restart
  // can resume it within the lease).
  while (monotonic_ns() < t_give_up &&
         (r.t_velocity == 0 || (r.t_lost == 0 && monotonic_ns() - t_kill < 5'000'000'000ULL))) {
    const std::uint64_t now = monotonic_ns();
    keep_trials_running(now);
    commands.wait(2ms);
    if (r.t_lost == 0 && features.health().liveliness_lost.load() > lost_before) r.t_lost = now;
    if (r.restarted < 0) {
      const auto pids = launch.pids_of("tracker");
      if (pids.size() >= 2) {
        r.restarted = pids[1];
        r.t_restarted = monotonic_ns();
      }
    }
    // Features taken before the restart are the killed tracker's last, in flight.
    while (features.take(f)) {
      if (r.restarted > 0 && r.t_features == 0) r.t_features = monotonic_ns();
    }
    while (commands.take(c)) note_command(c, t_kill, r);
  }
  return r;
}

// The stamp of the monitor's first report of liveliness lost on vision/features; 0 if
// none came within 5 s.
std::uint64_t wait_monitor_loss(const std::string& monitor_out) {
  std::uint64_t t_monitor = 0;
  const std::uint64_t t_report = monotonic_ns() + 5'000'000'000ULL;
  while (monotonic_ns() < t_report && t_monitor == 0) {
    std::this_thread::sleep_for(200ms);
    t_monitor = monitor_first_stamp(monitor_out, "vision/features", "liveliness_lost", 1);
  }
  return t_monitor;
}

}  // namespace

TEST(Pipeline, KilledTrackerIsReportedRestartedAndTheServoHolds) {
  const int domain = test_domain();
  const std::string dir = ::testing::TempDir();
  const std::string monitor_out = dir + "kill_monitor.jsonl";
  std::remove(monitor_out.c_str());
  LaunchLog launch(realtime_pipeline_args(domain, monitor_out), dir + "kill_launch.log");
  ASSERT_TRUE(launch.started());
  const pid_t tracker = launch.pid_of("tracker", 20s);
  ASSERT_GT(tracker, 0) << "no tracker in " << launch.path();
  // The launcher takes a process that dies within startup_s (1 s in sim.yaml) of its
  // start for one that failed to start and stops everything: the kill must come later,
  // and a SCHED_FIFO pipeline can reach it well within that second.
  const std::uint64_t tracker_killable = monotonic_ns() + 1'500'000'000ULL;

  PipelineDriver driver("kill-test", domain);
  tr::Node& node = driver.node;
  TrialWriter& trial = driver.trial;
  CommandReader& commands = driver.commands;
  // No requested deadline: this reader only watches, whatever rate the pipeline runs at;
  // it tracks the tracker's liveliness, as the monitor's readers do.
  auto features = node.make_reader<msgs::FeaturesPubSubType>(
      tr::topics::kFeatures, tr::Role::kFeatures,
      {.deadline = 0ns, .depth = 64, .track_liveliness = true});
  DiagnosticsProbe diag(node);
  ASSERT_TRUE(trial.wait_for_matched(2, 60s)) << "sim and servo did not come up";
  ASSERT_TRUE(commands.wait_for_matched(1, 30s));
  ASSERT_TRUE(features.wait_for_matched(1, 30s)) << "no tracker matched vision/features";
  std::this_thread::sleep_for(500ms);

  TrialKeeper keep_trials_running{trial};
  const int before =
      velocity_before_kill(keep_trials_running, commands, features, tracker_killable);
  ASSERT_GE(before, 10) << "the servo sent no velocity commands before the kill";
  const std::uint64_t lost_before = features.health().liveliness_lost.load();

  const std::uint64_t t_kill = monotonic_ns();
  ASSERT_EQ(kill(tracker, SIGKILL), 0);
  const auto [held, velocity_while_dead, t_lost, t_restarted, t_features, t_velocity, restarted] =
      watch_recovery(launch, keep_trials_running, commands, features, t_kill, lost_before);
  std::printf(
      "kill -> liveliness lost (test reader) %.0f ms, -> tracker restarted %.0f ms, -> first "
      "features %.0f ms, -> first velocity command %.0f ms\n",
      ms_since(t_kill, t_lost), ms_since(t_kill, t_restarted), ms_since(t_kill, t_features),
      ms_since(t_kill, t_velocity));
  EXPECT_TRUE(held) << "no zero-velocity command after the tracker was killed";
  EXPECT_EQ(velocity_while_dead, 0) << "velocity commands while no tracker ran";
  ASSERT_GT(restarted, 0) << "tweezers-launch did not restart the tracker";
  EXPECT_NE(restarted, tracker);
  ASSERT_NE(t_lost, 0u) << "this test's features reader saw no liveliness lost";
  // The lease is 0.5 s; the bound is generous, but below the 2 s participant lease,
  // which is all that would tell if vision/features' liveliness were automatic
  // (config/qos/tweezers.xml).
  EXPECT_LT(ms_since(t_kill, t_lost), 1500.0);
  ASSERT_NE(t_features, 0u) << "no features from the restarted tracker";
  ASSERT_NE(t_velocity, 0u) << "the servo did not resume after the restart";
  EXPECT_LT(ms_since(t_kill, t_velocity), 30000.0);

  // The monitor's 1 s reports carry the liveliness loss on vision/features.
  const std::uint64_t t_monitor = wait_monitor_loss(monitor_out);
  ASSERT_NE(t_monitor, 0u) << "the monitor reported no liveliness lost on vision/features";
  EXPECT_GT(t_monitor, t_kill);
  EXPECT_EQ(launch.count_lines("restart 1 of"), 1) << "only the killed tracker restarts";

  // The sim applied nothing it should not have.
  std::this_thread::sleep_for(1200ms);  // one more diagnostics report
  EXPECT_EQ(diag.counter_or_zero("sim", "sim.commands_rejected"), 0u);
  std::printf(
      "kill -> monitor report of liveliness lost %.0f ms; servo features_missing %llu, sim "
      "commands_stale %llu\n",
      ms_since(t_kill, t_monitor),
      static_cast<unsigned long long>(diag.counter_or_zero("servo", "features_missing")),
      static_cast<unsigned long long>(diag.counter_or_zero("sim", "sim.commands_stale")));
  RecordProperty("recovery_to_velocity_ms", static_cast<int>(ms_since(t_kill, t_velocity)));
}
