// The sim's trial sequencer (sim/node/trial_sequencer.hpp) on the shipped scenarios.
#include <gtest/gtest.h>

#include "common/log.hpp"
#include "sim/node/trial_sequencer.hpp"
#include "sim_node_fixture.hpp"

namespace tweezers::sim {
namespace {

TEST(TrialSequencer, AStartResetsTheWorldToItsSeedAndKeepsTheRenderer) {
  testing::ShippedSim sim;
  common::Logger log("sequencer-test", common::LogLevel::kOff);
  TrialSequencer trials(sim.config, sim.world, 800.0, log);
  EXPECT_EQ(trials.renderer(), nullptr);
  ASSERT_TRUE(trials.start(testing::trial_start(3, "plane_slide", 11), 40));
  EXPECT_EQ(trials.trial().id, 3u);
  EXPECT_EQ(trials.trial().seed, 11u);
  EXPECT_EQ(trials.trial().first_seq, 40u);
  EXPECT_EQ(trials.trial().frame_index, 0u);
  EXPECT_EQ(trials.scenario().name, "plane_slide");
  EXPECT_DOUBLE_EQ(trials.trial().fps, trials.scenario().fps) << "lockstep: the scenario's rate";
  EXPECT_DOUBLE_EQ(trials.frame_time(10), 10.0 / trials.scenario().fps);
  const sim_render::Renderer* first = trials.renderer();
  ASSERT_NE(first, nullptr);
  EXPECT_FALSE(trials.over());

  // The same seed again: the same world.
  const Eigen::Vector3d target = sim.world.truth().target_pos;
  sim.world.run_until(0.1);
  ASSERT_TRUE(trials.start(testing::trial_start(4, "plane_slide", 11), 90));
  EXPECT_EQ(sim.world.truth().target_pos, target);
  EXPECT_EQ(trials.renderer(), first) << "one renderer for the node's life";
}

TEST(TrialSequencer, AScenarioThatCannotLoadLeavesTheTrialAsItWas) {
  testing::ShippedSim sim;
  common::Logger log("sequencer-test", common::LogLevel::kOff);
  TrialSequencer trials(sim.config, sim.world, 800.0, log);
  ASSERT_TRUE(trials.start(testing::trial_start(1, "upward", 2), 0));
  EXPECT_FALSE(trials.start(testing::trial_start(2, "no_such_scenario", 2), 5));
  EXPECT_EQ(trials.trial().id, 1u);
  EXPECT_EQ(trials.scenario().name, "upward");
}

TEST(TrialSequencer, RealTimeRunsAtTheCameraRateAndATrialEndsAtItsHardStop) {
  testing::ShippedSim sim;
  sim.config.lockstep = false;
  common::Logger log("sequencer-test", common::LogLevel::kOff);
  TrialSequencer trials(sim.config, sim.world, 800.0, log);
  ASSERT_TRUE(trials.start(testing::trial_start(1, "downward", 4), 0));
  EXPECT_DOUBLE_EQ(trials.trial().fps, 800.0);
  // No servo: the hand holds and the judge may decide before the hard stop; at the latest
  // the hard stop ends the trial.
  sim.world.run_until(trials.scenario().duration_s);
  EXPECT_TRUE(trials.over());
}

}  // namespace
}  // namespace tweezers::sim
