// The trial runner against a stand-in for the sim on a DDS domain of the test's own: it
// answers each trial start with ground-truth frames and an outcome, and publishes
// diagnostics. The runner must follow its own trial only, time the grasp, give up on a
// trial that is never decided, and read the nodes' counters and deadline misses.
#include "services/trials/runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "common/log.hpp"
#include "runtime/trace_history.hpp"
#include "services/trials/scenario_run.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::trials {
namespace {

namespace tr = runtime;
using namespace std::chrono_literals;

// Stands in for the sim: per trial start, `frames` running frames (and one of another
// trial, which the runner must ignore), then the outcome; or nothing when mute.
class SimStandIn {
 public:
  SimStandIn(tr::Node& node, int frames, msgs::TrialOutcome outcome)
      : node_(node),
        truth_(node.make_writer<msgs::GroundTruthPubSubType>(
            tr::topics::kGroundTruth, tr::Role::kStatus, {.depth = tr::kTrialHistoryDepth})),
        trials_(
            node.make_reader<msgs::TrialControlPubSubType>(tr::topics::kTrial, tr::Role::kEvents)),
        frames_(frames),
        outcome_(outcome),
        thread_([this] { run(); }) {
    node.start_diagnostics(nullptr, std::chrono::hours(1));  // published when the test says
  }
  ~SimStandIn() {
    stop_ = true;
    thread_.join();
  }
  // Both of the runner's endpoints on the stand-in's topics are matched.
  bool matched() const {
    return truth_.wait_for_matched(1, 10s) && trials_.wait_for_matched(1, 10s);
  }
  std::atomic<bool> mute{false};

 private:
  void run() {
    msgs::TrialControl c;
    while (!stop_) {
      if (!trials_.wait(20ms)) continue;
      while (trials_.take(c)) {
        if (c.command() == msgs::TRIAL_START && !mute) answer(c.trial_id());
      }
    }
  }
  void answer(std::uint64_t trial_id) {
    msgs::GroundTruth g;
    g.first_visible_time(0.1);
    g.outcome(msgs::OUTCOME_RUNNING);
    g.trial_id(trial_id + 1000);  // another trial's frame
    truth_.write(g);
    g.trial_id(trial_id);
    for (int i = 0; i < frames_; ++i) {
      g.frame_seq(static_cast<std::uint64_t>(i + 1));
      g.sim_time(0.002 * i);
      g.target_visible(i > 0);
      truth_.write(g);
    }
    g.outcome(outcome_);
    g.outcome_time(0.4);
    truth_.write(g);
    node_.counter("sim.frames_published").add(static_cast<std::uint64_t>(frames_ + 1));
  }
  tr::Node& node_;
  tr::Writer<msgs::GroundTruthPubSubType> truth_;
  tr::Reader<msgs::TrialControlPubSubType> trials_;
  int frames_;
  msgs::TrialOutcome outcome_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class RunnerTest : public ::testing::Test {
 protected:
  RunnerTest()
      : log_("runner-test", common::LogLevel::kWarn),
        sim_node_({.name = "sim", .domain_id = test::test_domain()}, log_),
        runner_node_({.name = "trials", .domain_id = test::test_domain()}, log_) {
    o_.out_dir = dir_.str();
    o_.trial_timeout_s = 10.0;
    o_.ready_timeout_s = 0.5;
  }
  common::Logger log_;
  test::TempDir dir_{"runner"};
  tr::Node sim_node_;
  tr::Node runner_node_;
  Options o_;
  tr::ShutdownSignal shutdown_;
};

TEST_F(RunnerTest, FollowsItsOwnTrialToTheOutcome) {
  SimStandIn sim(sim_node_, 50, msgs::OUTCOME_GRASPED);
  Runner runner(o_, runner_node_, shutdown_);
  ASSERT_TRUE(sim.matched());
  Trajectory t;
  const TrialRecord r = runner.run_trial("upward", 41, 9, &t, nullptr);
  EXPECT_EQ(r.outcome, Outcome::kGrasped);
  EXPECT_EQ(r.trial_id, 41U);
  EXPECT_EQ(r.seed, 9U);
  EXPECT_EQ(r.frames, 51U) << "the other trial's frame was counted";
  EXPECT_DOUBLE_EQ(r.time_to_grasp_s, 0.3);
  EXPECT_EQ(t.t.size(), 51U);
  EXPECT_GT(r.started_ns, 0U);
}

TEST_F(RunnerTest, ATrialNeverDecidedIsNoResultAfterTheTimeout) {
  SimStandIn sim(sim_node_, 5, msgs::OUTCOME_GRASPED);
  sim.mute = true;
  o_.trial_timeout_s = 0.3;
  Runner runner(o_, runner_node_, shutdown_);
  ASSERT_TRUE(sim.matched());
  const TrialRecord r = runner.run_trial("upward", 1, 1, nullptr, nullptr);
  EXPECT_EQ(r.outcome, Outcome::kNoResult);
  EXPECT_EQ(r.frames, 0U);
  EXPECT_GE(r.wall_s, 0.3);
}

TEST_F(RunnerTest, ReadsTheNodesCountersFromTheirDiagnostics) {
  SimStandIn sim(sim_node_, 10, msgs::OUTCOME_MISSED);
  Runner runner(o_, runner_node_, shutdown_);
  ASSERT_TRUE(sim.matched());
  EXPECT_EQ(runner.run_trial("downward", 5, 3, nullptr, nullptr).outcome, Outcome::kMissed);
  // The stand-in's node reports its counter; the runner sums it over the nodes.
  std::uint64_t frames = 0;
  for (int i = 0; i < 100 && frames == 0; ++i) {
    sim_node_.publish_diagnostics();
    std::this_thread::sleep_for(50ms);
    frames = runner.counter_total("sim.frames_published");
  }
  EXPECT_EQ(frames, 11U);
}

TEST_F(RunnerTest, APipelineThatNeverReportsIsNotReadyAndSaysWhy) {
  Runner runner(o_, runner_node_, shutdown_);
  try {
    runner.wait_ready(nullptr);
    FAIL() << "ready without a pipeline";
  } catch (const NotReady& e) {
    EXPECT_NE(std::string(e.what()).find("tracker has not reported its endpoints"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(RunnerTest, ScenariosRunTheirTrialsWithDerivedSeedsAndSummaries) {
  SimStandIn sim(sim_node_, 20, msgs::OUTCOME_GRASPED);
  o_.scenarios = {"plane_slide", "upward"};
  o_.trials = 2;
  o_.seed = 4;
  Runner runner(o_, runner_node_, shutdown_);
  ASSERT_TRUE(sim.matched());
  const RunResults r = run_scenarios(o_, runner, nullptr, nullptr, shutdown_);
  EXPECT_EQ(r.done, 4U);
  EXPECT_EQ(r.grasped, 4U);
  EXPECT_TRUE(r.all_decided);
  ASSERT_EQ(r.records.size(), 2U);
  ASSERT_EQ(r.summaries.size(), 2U);
  EXPECT_EQ(r.summaries[1].scenario, "upward");
  EXPECT_EQ(r.summaries[1].grasped, 2U);
  ASSERT_EQ(r.records[1].second.size(), 2U);
  EXPECT_EQ(r.records[1].second[1].seed, trial_seed(4, 1, 1));
  EXPECT_NE(r.records[0].second[0].trial_id, r.records[0].second[1].trial_id);
  ASSERT_EQ(r.shown.size(), 2U);
  EXPECT_EQ(r.shown[0].second.t.size(), 21U) << "each scenario's first trial is shown";
}

}  // namespace
}  // namespace tweezers::trials
