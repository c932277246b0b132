// Real-time pipeline under packet loss: the tracker and the servo send through Fast DDS's
// fault-injecting UDP transport, which drops 10% of their DATA messages
// ($TWEEZERS_FAULT_DROP_PERCENT, runtime/fault_transport.hpp): lost features
// (best effort) and lost commands (reliable, repaired late or superseded). Trials must
// all complete with an outcome, no process may crash, the losses must be counted, and no
// stale command may be applied (checked here from the applied trace each joint state
// carries, independently of the sim's own count). Prints the figures.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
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

namespace {

constexpr int kTrials = 6;
// config/services/sim.yaml's realtime_command_max_age_ms.
constexpr std::uint64_t kMaxCommandAgeNs = 50'000'000;

// Every command the sim applied, as the joint state reports it (last_applied).
struct AppliedWatch {
  std::atomic<int> applied{0};
  std::atomic<int> too_old{0};    // applied more than the max age after it was written
  std::atomic<int> backwards{0};  // applied after a command for a later frame
  std::atomic<std::uint64_t> worst_age_ns{0};
  // Most frames between the frames two successive applied commands answer: how long the
  // sim went on with an older command.
  std::atomic<std::uint64_t> longest_gap_frames{0};

  // Takes the joint states until done, judging each newly applied command once.
  void watch(tr::Reader<msgs::JointStatePubSubType>& states, const std::atomic<bool>& done) {
    msgs::JointState s;
    while (!done.load()) {
      states.wait(5ms);
      while (states.take(s)) add(s.last_applied());
    }
  }

  void add(const msgs::Trace& a) {
    if (a.applied_ns() == 0 || a.applied_ns() == last_applied_ns_) return;
    // Frame seqs grow across trials (the sim numbers frames once per run).
    if (a.frame_seq() < last_seq_) ++backwards;
    // In frames, not time: no frames flow between trials.
    if (last_seq_ != 0 && a.frame_seq() > last_seq_ &&
        a.frame_seq() - last_seq_ > longest_gap_frames.load()) {
      longest_gap_frames.store(a.frame_seq() - last_seq_);
    }
    last_seq_ = a.frame_seq();
    last_applied_ns_ = a.applied_ns();
    ++applied;
    const std::uint64_t age =
        a.applied_ns() > a.command_pub_ns() ? a.applied_ns() - a.command_pub_ns() : 0;
    if (age > kMaxCommandAgeNs) ++too_old;
    if (age > worst_age_ns.load()) worst_age_ns.store(age);
  }

 private:
  std::uint64_t last_seq_ = 0, last_applied_ns_ = 0;  // the watching thread's own
};

// The figures for bench/README.md.
void print_figures(const nlohmann::json& s, const AppliedWatch& watch, DiagnosticsProbe& diag,
                   const std::string& monitor_out, std::uint64_t monitor_lost) {
  const auto& outcomes = s["outcomes"];
  std::printf(
      "10%% drop on tracker+servo: %d trials, grasped %d, outcomes %s; monitor: features lost "
      "%llu, features deadline misses %llu, gap misses %llu, command deadline misses %llu; "
      "servo features_missing %llu, stale_features %llu; sim commands_stale (not applied) "
      "%llu, rejected %llu; applied %d, worst applied age %.1f ms, most frames between "
      "applied commands %llu, stale applied %d\n",
      s["trials"].get<int>(), s["grasped"].get<int>(), outcomes.dump().c_str(),
      static_cast<unsigned long long>(monitor_lost),
      static_cast<unsigned long long>(
          monitor_topic_max(monitor_out, "vision/features", "deadline_missed")),
      static_cast<unsigned long long>(
          monitor_topic_max(monitor_out, "vision/features", "gap_missed")),
      static_cast<unsigned long long>(
          monitor_topic_max(monitor_out, "hand/joint_command", "deadline_missed")),
      static_cast<unsigned long long>(diag.counter_or_zero("servo", "features_missing")),
      static_cast<unsigned long long>(diag.counter_or_zero("servo", "stale_features")),
      static_cast<unsigned long long>(diag.counter_or_zero("sim", "sim.commands_stale")),
      static_cast<unsigned long long>(diag.counter_or_zero("sim", "sim.commands_rejected")),
      watch.applied.load(), static_cast<double>(watch.worst_age_ns.load()) / 1e6,
      static_cast<unsigned long long>(watch.longest_gap_frames.load()),
      watch.too_old.load() + watch.backwards.load());
}

}  // namespace

TEST(Pipeline, TenPercentDataLossIsCountedAndNoStaleCommandIsApplied) {
  const int domain = test_domain();
  const std::string dir = ::testing::TempDir();
  const std::string monitor_out = dir + "drop_monitor.jsonl";
  std::remove(monitor_out.c_str());
  LaunchLog launch(realtime_pipeline_args(domain, monitor_out,
                                          {"--set", "tracker.env.TWEEZERS_FAULT_DROP_PERCENT=10",
                                           "--set", "servo.env.TWEEZERS_FAULT_DROP_PERCENT=10"}),
                   dir + "drop_launch.log");
  ASSERT_TRUE(launch.started());
  ASSERT_GT(launch.pid_of("servo", 20s), 0) << "no servo in " << launch.path();

  tweezers::common::Logger log("test");
  tr::Node node({.name = "drop-test",
                 .domain_id = domain,
                 .qos_file = source_path("config/qos/tweezers.xml")},
                log);
  DiagnosticsProbe diag(node);
  auto states = node.make_reader<msgs::JointStatePubSubType>(
      tr::topics::kJointState, tr::Role::kState, {.deadline = 0ns, .depth = 256});
  ASSERT_TRUE(states.wait_for_matched(1, 60s)) << "the sim did not come up";

  AppliedWatch watch;
  std::atomic<bool> done{false};
  std::thread watcher([&] { watch.watch(states, done); });

  const std::string cmd = bin_path("tweezers-trials") + " --attach --realtime --json --scenario " +
                          "plane_slide --trials " + std::to_string(kTrials) +
                          " --seed 3 --trial-timeout 20 --domain " + std::to_string(domain) +
                          " --out " + dir + "drop_trials --qos " +
                          source_path("config/qos/tweezers.xml");
  const ToolResult r = run_tool(cmd);
  std::this_thread::sleep_for(1500ms);  // one more diagnostics report from every node
  done.store(true);
  watcher.join();

  EXPECT_EQ(r.exit_code, 0) << cmd;
  const auto report = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << "tweezers-trials printed no JSON report:\n" << r.out;
  ASSERT_EQ(report["scenarios"].size(), 1u);
  const auto& s = report["scenarios"][0];
  EXPECT_EQ(s["trials"].get<int>(), kTrials);
  EXPECT_EQ(s["outcomes"]["no_result"].get<int>(), 0) << s.dump();

  // It was a fault-injection run, and nothing crashed under it.
  EXPECT_EQ(launch.count_lines("FAULT INJECTION RUN"), 2) << launch.path();
  EXPECT_EQ(launch.pids_of("tracker").size(), 1u) << "the tracker restarted";
  EXPECT_EQ(launch.pids_of("servo").size(), 1u) << "the servo restarted";
  EXPECT_EQ(launch.pids_of("sim").size(), 1u);

  // Losses are counted: features by every reader (best effort, sequence gaps), and the
  // monitor sees them too.
  const std::uint64_t monitor_lost =
      monitor_topic_max(monitor_out, "vision/features", "samples_lost");
  EXPECT_GE(monitor_lost, 1u) << "the monitor counted no lost features";

  // No stale command applied; nothing malformed either.
  EXPECT_GT(watch.applied.load(), 50);
  EXPECT_EQ(watch.too_old.load(), 0) << "commands applied more than 50 ms after written";
  EXPECT_EQ(watch.backwards.load(), 0) << "a command for an older frame applied after a newer";
  EXPECT_EQ(diag.counter_or_zero("sim", "sim.commands_rejected"), 0u);

  print_figures(s, watch, diag, monitor_out, monitor_lost);
}
