// The sim node's message conversions (sim/node/messages.hpp) on the shipped robot.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/node/messages.hpp"
#include "sim_node_fixture.hpp"

namespace tweezers::sim {
namespace {

msgs::JointCommand fitting_command(const model::RobotModel& robot) {
  msgs::JointCommand c;
  c.model_hash(robot.model_hash());
  c.count(static_cast<std::uint16_t>(robot.num_actuated()));
  for (int i = 0; i < robot.num_actuated(); ++i) {
    c.qdot_d()[static_cast<std::size_t>(i)] = 0.01 * (i + 1);
    c.q_d()[static_cast<std::size_t>(i)] = -0.02 * (i + 1);
  }
  c.mode(msgs::COMMAND_VELOCITY);
  c.grip_force(1.5);
  c.close(true);
  return c;
}

HandCommand empty_hand(const model::RobotModel& robot) {
  HandCommand h;
  h.qdot_d = Eigen::VectorXd::Zero(robot.num_actuated());
  h.q_d = Eigen::VectorXd::Zero(robot.num_actuated());
  return h;
}

TEST(SimMessages, AFittingCommandBecomesTheHandCommand) {
  const model::RobotModel robot = testing::load_robot();
  HandCommand h = empty_hand(robot);
  ASSERT_TRUE(to_hand_command(fitting_command(robot), robot, h));
  EXPECT_EQ(h.mode, CommandMode::kVelocity);
  EXPECT_DOUBLE_EQ(h.grip_force, 1.5);
  EXPECT_TRUE(h.close);
  EXPECT_DOUBLE_EQ(h.qdot_d[1], 0.02);
  EXPECT_DOUBLE_EQ(h.q_d[2], -0.06);
  msgs::JointCommand p = fitting_command(robot);
  p.mode(msgs::COMMAND_POSITION);
  ASSERT_TRUE(to_hand_command(p, robot, h));
  EXPECT_EQ(h.mode, CommandMode::kPosition);
}

TEST(SimMessages, ACommandThatDoesNotFitIsRefused) {
  const model::RobotModel robot = testing::load_robot();
  HandCommand h = empty_hand(robot);
  msgs::JointCommand c = fitting_command(robot);
  c.model_hash(robot.model_hash() + 1);
  EXPECT_FALSE(to_hand_command(c, robot, h)) << "another robot's model hash";
  c = fitting_command(robot);
  c.count(static_cast<std::uint16_t>(robot.num_actuated() - 1));
  EXPECT_FALSE(to_hand_command(c, robot, h)) << "another joint count";
  c = fitting_command(robot);
  c.qdot_d()[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(to_hand_command(c, robot, h)) << "a NaN velocity";
  c = fitting_command(robot);
  c.grip_force(-1.0);
  EXPECT_FALSE(to_hand_command(c, robot, h)) << "a negative grip force";
  c = fitting_command(robot);
  c.mode(msgs::COMMAND_POSITION + 1);
  EXPECT_FALSE(to_hand_command(c, robot, h)) << "an unknown mode";
}

TEST(SimMessages, TheJointStateAndTheGroundTruthAreTheWorlds) {
  testing::ShippedSim sim;
  const Scenario s = load_named_scenario(sim.config.scenario_dir, "plane_slide");
  sim.world.reset(s, 5);
  sim.world.run_until(0.05);
  msgs::JointState js;
  fill_joint_state(sim.world, sim.robot, js);
  EXPECT_EQ(js.model_hash(), sim.robot.model_hash());
  ASSERT_EQ(js.count(), sim.robot.num_actuated());
  for (int i = 0; i < sim.robot.num_actuated(); ++i) {
    EXPECT_DOUBLE_EQ(js.q()[static_cast<std::size_t>(i)], sim.world.q()[i]);
  }
  EXPECT_DOUBLE_EQ(js.grip_opening(), sim.world.truth().tip_gap);

  msgs::GroundTruth g;
  fill_ground_truth(sim.world.truth(), 9, 5, 33, std::nullopt, g);
  EXPECT_EQ(g.trial_id(), 9u);
  EXPECT_EQ(g.seed(), 5u);
  EXPECT_EQ(g.frame_seq(), 33u);
  EXPECT_DOUBLE_EQ(g.sim_time(), sim.world.truth().t);
  EXPECT_DOUBLE_EQ(g.target_pos().z(), sim.world.truth().target_pos.z());
  EXPECT_EQ(g.outcome(), msgs::OUTCOME_RUNNING);
  fill_ground_truth(sim.world.truth(), 9, 5, 33, msgs::OUTCOME_TIMEOUT, g);
  EXPECT_EQ(g.outcome(), msgs::OUTCOME_TIMEOUT);
  EXPECT_DOUBLE_EQ(g.outcome_time(), sim.world.truth().t) << "the last word is dated now";
}

TEST(SimMessages, EveryOutcomeAndContactHasItsMessageValue) {
  EXPECT_EQ(to_msg(Outcome::kGrasped), msgs::OUTCOME_GRASPED);
  EXPECT_EQ(to_msg(Outcome::kFlipped), msgs::OUTCOME_FLIPPED);
  EXPECT_EQ(to_msg(Outcome::kMissed), msgs::OUTCOME_MISSED);
  EXPECT_EQ(to_msg(Outcome::kDropped), msgs::OUTCOME_DROPPED);
  EXPECT_EQ(to_msg(Outcome::kTimeout), msgs::OUTCOME_TIMEOUT);
  EXPECT_EQ(to_msg(Outcome::kLost), msgs::OUTCOME_LOST);
  EXPECT_EQ(to_msg(model::ContactState::kSoftFinger), msgs::CONTACT_SOFT_FINGER);
  EXPECT_EQ(to_msg(model::ContactState::kPoint), msgs::CONTACT_POINT);
  EXPECT_EQ(to_msg(model::ContactState::kSliding), msgs::CONTACT_SLIDING);
}

}  // namespace
}  // namespace tweezers::sim
