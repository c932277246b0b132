#include "services/servo/grip_accel.hpp"

#include <gtest/gtest.h>

#include "loop_fixture.hpp"
#include "model/tool_params.hpp"

namespace tweezers::servo {
namespace {

using testing::World;

struct Rig {
  World w = World::load();
  model::KinematicsWorkspace ws{w.robot};
  model::LinkIndex tool = w.robot.link_index(w.config.tool_link);
  model::ToolInertia inertia = model::tool_inertia(w.robot, w.config.tool_link);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(w.robot.num_actuated());
  model::PassiveState passive{0.0, w.grip.spring.max_opening()};
  double dt = 0.002;
  double force = 6.0;
};

// The moment about the grip axis a velocity change causes, by the same Newton-Euler
// model, for the check.
double moment_of(Rig& s, const Eigen::VectorXd& dq) {
  const Eigen::Isometry3d a = model::link_pose(s.w.robot, s.ws, s.q, s.passive, s.tool);
  const Eigen::VectorXd q2 = s.q + 1e-6 * dq;
  const Eigen::Isometry3d b = model::link_pose(s.w.robot, s.ws, q2, s.passive, s.tool);
  const Eigen::Vector3d acc = (b.translation() - a.translation()) / (1e-6 * s.dt);
  const double pa = std::atan2(-a.linear()(2, 0), a.linear()(0, 0));
  const double pb = std::atan2(-b.linear()(2, 0), b.linear()(0, 0));
  const double alpha = (pb - pa) / (1e-6 * s.dt);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  return model::passive_joint_load(s.inertia, a, a.linear().col(1), acc, alpha,
                                   Eigen::Vector3d(0, 0, -9.81), zero, a.translation())
      .signed_moment;
}

TEST(GripAccel, ScalesAHardWristStepToTheHeldMoment) {
  Rig s;
  GripAccelLimiter lim(s.w.robot, s.tool, s.inertia, s.w.grip, 0.8);
  const auto wrist = s.w.robot.find_actuated("wrist_pitch");
  ASSERT_TRUE(wrist);
  Eigen::VectorXd prev = Eigen::VectorXd::Zero(s.q.size());
  Eigen::VectorXd next = prev;
  next(*wrist) = 2.8;  // 1400 rad/s^2 over one frame: far beyond what the grip holds
  const double beta = lim.scale(s.ws, s.q, s.passive, prev, next, s.dt, s.force);
  ASSERT_GT(beta, 0.0);
  ASSERT_LT(beta, 0.2);
  const double held = model::analyze_grip(s.w.grip, s.force, model::ToolLoad{}).max_moment;
  EXPECT_NEAR(std::abs(moment_of(s, beta * next)), 0.8 * held, 1e-3 * held);
}

TEST(GripAccel, LeavesAGentleChangeAlone) {
  Rig s;
  GripAccelLimiter lim(s.w.robot, s.tool, s.inertia, s.w.grip, 0.8);
  const auto slider = s.w.robot.find_actuated("slider");
  ASSERT_TRUE(slider);
  Eigen::VectorXd prev = Eigen::VectorXd::Zero(s.q.size());
  Eigen::VectorXd next = prev;
  next(*slider) = 0.002;  // 1 m/s^2
  EXPECT_DOUBLE_EQ(lim.scale(s.ws, s.q, s.passive, prev, next, s.dt, s.force), 1.0);
}

TEST(GripAccel, AFirmerGripAllowsMore) {
  Rig s;
  GripAccelLimiter lim(s.w.robot, s.tool, s.inertia, s.w.grip, 0.8);
  const auto slider = s.w.robot.find_actuated("slider");
  Eigen::VectorXd prev = Eigen::VectorXd::Zero(s.q.size());
  Eigen::VectorXd next = prev;
  next(*slider) = 0.2;  // 100 m/s^2
  const double soft = lim.scale(s.ws, s.q, s.passive, prev, next, s.dt, 4.0);
  const double firm = lim.scale(s.ws, s.q, s.passive, prev, next, s.dt, 6.5);
  EXPECT_LT(soft, 1.0);
  EXPECT_GT(firm, soft);
}

}  // namespace
}  // namespace tweezers::servo
