// The sim's ground truth into the runner's records and trajectories.
#include "services/trials/truth_frames.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tweezers::trials {
namespace {

TEST(TruthFrames, EveryDecidedOutcomeMapsAndRunningIsNoResult) {
  EXPECT_EQ(outcome_of(msgs::OUTCOME_GRASPED), Outcome::kGrasped);
  EXPECT_EQ(outcome_of(msgs::OUTCOME_FLIPPED), Outcome::kFlipped);
  EXPECT_EQ(outcome_of(msgs::OUTCOME_MISSED), Outcome::kMissed);
  EXPECT_EQ(outcome_of(msgs::OUTCOME_DROPPED), Outcome::kDropped);
  EXPECT_EQ(outcome_of(msgs::OUTCOME_TIMEOUT), Outcome::kTimeout);
  EXPECT_EQ(outcome_of(msgs::OUTCOME_LOST), Outcome::kLost);
  EXPECT_EQ(outcome_of(msgs::OUTCOME_RUNNING), Outcome::kNoResult);
}

TEST(TruthFrames, AGraspIsTimedFromTheTargetsFirstSight) {
  msgs::GroundTruth g;
  g.outcome(msgs::OUTCOME_GRASPED);
  g.first_visible_time(0.25);
  g.outcome_time(1.5);
  TrialRecord r;
  decide(r, g);
  EXPECT_EQ(r.outcome, Outcome::kGrasped);
  EXPECT_DOUBLE_EQ(r.time_to_grasp_s, 1.25);
  // Never seen, or not grasped: no time to grasp.
  g.first_visible_time(-1.0);
  TrialRecord unseen;
  decide(unseen, g);
  EXPECT_EQ(unseen.time_to_grasp_s, -1.0);
  g.outcome(msgs::OUTCOME_DROPPED);
  g.first_visible_time(0.25);
  TrialRecord dropped;
  decide(dropped, g);
  EXPECT_EQ(dropped.outcome, Outcome::kDropped);
  EXPECT_EQ(dropped.time_to_grasp_s, -1.0);
}

TEST(TruthFrames, AHiddenTargetHasNoImagePosition) {
  Trajectory t;
  msgs::GroundTruth g;
  g.sim_time(0.5);
  g.target_visible(false);
  g.target_u(100.0);
  g.tip_u(200.0);
  g.tip_on_table(true);
  g.target_pos().z(0.003);
  add_frame(t, g);
  g.target_visible(true);
  add_frame(t, g);
  ASSERT_EQ(t.t.size(), 2U);
  EXPECT_TRUE(std::isnan(t.target_u[0]));
  EXPECT_EQ(t.target_u[1], 100.0);
  EXPECT_EQ(t.tip_u[0], 200.0);
  EXPECT_EQ(t.visible, (std::vector<int>{0, 1}));
  EXPECT_EQ(t.on_table[0], 1);
  EXPECT_EQ(t.target_z[0], 0.003);
}

}  // namespace
}  // namespace tweezers::trials
